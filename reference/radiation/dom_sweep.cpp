#include "reference/radiation/dom_sweep.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <sstream>
#include <unsupported/Eigen/IterativeSolvers>
#include <utility>

#include "reference/core/error.hpp"
#include "reference/radiation/dom_formulas.hpp"

// The matrix-free operator y = (I - A) v of the boundary system (dom_sweep.hpp) for Eigen's
// GMRES, through Eigen's documented matrix-free interface: an EigenBase type with the traits of
// a sparse matrix and a product implementation that calls back into the solver.
namespace granrad::dom_gmres {
class BoundaryOperator;
}
namespace Eigen::internal {
template <>
struct traits<granrad::dom_gmres::BoundaryOperator> : public traits<Eigen::SparseMatrix<double>> {};
}  // namespace Eigen::internal

namespace granrad::dom_gmres {

class BoundaryOperator : public Eigen::EigenBase<BoundaryOperator> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };
  using Apply = std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>;

  BoundaryOperator(Eigen::Index n, Apply apply) : n_(n), apply_(std::move(apply)) {}
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  template <class Rhs>
  Eigen::Product<BoundaryOperator, Rhs, Eigen::AliasFreeProduct> operator*(const Eigen::MatrixBase<Rhs>& v) const {
    return Eigen::Product<BoundaryOperator, Rhs, Eigen::AliasFreeProduct>(*this, v.derived());
  }
  // y = (I - A) v; a zero v (GMRES's product with its zero initial guess) costs no sweep.
  void apply(const Eigen::VectorXd& v, Eigen::VectorXd& y) const {
    if (v.isZero(0.0)) {
      y.setZero(v.size());
      return;
    }
    apply_(v, y);
  }

 private:
  Eigen::Index n_;
  Apply apply_;
};

}  // namespace granrad::dom_gmres

namespace Eigen::internal {
template <class Rhs>
struct generic_product_impl<granrad::dom_gmres::BoundaryOperator, Rhs, SparseShape, DenseShape, GemvProduct>
    : generic_product_impl_base<granrad::dom_gmres::BoundaryOperator, Rhs,
                                generic_product_impl<granrad::dom_gmres::BoundaryOperator, Rhs>> {
  template <class Dest>
  static void scaleAndAddTo(Dest& dst, const granrad::dom_gmres::BoundaryOperator& op, const Rhs& rhs,
                            const double& alpha) {
    const Eigen::VectorXd v = rhs;
    Eigen::VectorXd y(v.size());
    op.apply(v, y);
    dst += alpha * y;
  }
};
}  // namespace Eigen::internal

namespace granrad {

namespace {
Quadrature make_quadrature(const DomOptions& s) {
  if (s.quadrature == DomQuadrature::levelsymmetric) return Quadrature::level_symmetric(s.sn_order);
  return Quadrature::fvdom(s.n_theta, s.n_phi, s.polar_axis);
}
// Component of D along the side's outward normal (out of the domain).
double outward(const Direction& q, int side) {
  const double c = q.D[side_axis(side)];
  return side_is_max(side) ? c : -c;
}
}  // namespace

DomSweep::DomSweep(const RadiationSetup& setup, const DomOptions& options)
    : RadiationModel(*setup.mesh), ncell_(setup.mesh->cells()), mesh_(*setup.mesh), bnd_(*setup.boundaries),
      spec_(options), progress_(setup.progress), quad_(make_quadrature(options)) {
  I_.assign(ndir() * ncell_, 0.0);
  G_old_.assign(ncell_, 0.0);
  for (int i = 0; i < mesh_.n(0); ++i) dx_.push_back(mesh_.width(0, i));
  for (int j = 0; j < mesh_.n(1); ++j) dy_.push_back(mesh_.width(1, j));
  for (int k = 0; k < mesh_.n(2); ++k) dz_.push_back(mesh_.width(2, k));
  zero_.assign(ncell_, 0.0);
  needs_iteration_ = false;
  for (int side = 0; side < n_sides; ++side) {
    const auto& s = bnd_.sides[side];
    for (std::size_t d = 0; d < ndir(); ++d) {
      const double c = outward(quad_[d], side);
      if (c < 0) {
        entering_[side].push_back(d);
        hemisphere_[side] += -c;
      } else if (c > 0) {
        leaving_[side].push_back(d);
      }
    }
    const std::size_t nf = mesh_.side_faces(side);
    I_bnd_[side].assign(ndir() * nf, 0.0);
    if (s.kind == BoundaryKind::symmetry) {
      needs_iteration_ = true;
    } else {
      I_wall_[side].assign(nf, 0.0);
      for (std::size_t f = 0; f < nf; ++f) {
        if (s.eps[f] < 1.0) needs_iteration_ = true;
        // Start from the wall's own emission (Eq. 20 with q_in = 0).
        I_wall_[side][f] = dom::wall_intensity(dom::wall_q_out(0.0, s.eps[f], s.T[f]), hemisphere_[side]);
      }
    }
  }
}

std::string DomSweep::description() const { return "dom, step scheme, " + quad_.name(); }

void DomSweep::fill_boundary(int side, std::size_t e) {
  const auto ab = Mesh::side_axes(side);
  const int na = mesh_.n(ab[0]), nb = mesh_.n(ab[1]);
  const std::size_t nf = std::size_t(na) * nb;
  const std::size_t d = entering_[side][e];
  // Symmetry planes: the entering intensities are part of the state, set by step 4.
  if (bnd_.sides[side].kind == BoundaryKind::symmetry) return;
  double* out = I_bnd_[side].data() + d * nf;
  for (std::size_t f = 0; f < nf; ++f) out[f] = I_wall_[side][f];
}

void DomSweep::fill_boundary_intensities() {
  for (int side = 0; side < n_sides; ++side)
    for (std::size_t e = 0; e < entering_[side].size(); ++e) fill_boundary(side, e);
}

void DomSweep::sweep_direction(std::size_t d, const double* a, const double* E) {
  const Direction& q = quad_[d];
  const int nx = mesh_.n(0), ny = mesh_.n(1), nz = mesh_.n(2);
  const std::size_t sx = 1, sy = std::size_t(nx), sz = std::size_t(nx) * ny;
  double* I = I_.data() + d * ncell_;
  const double ax = std::abs(q.D[0]), ay = std::abs(q.D[1]), az = std::abs(q.D[2]);
  const bool px = q.D[0] >= 0, py = q.D[1] >= 0, pz = q.D[2] >= 0;
  // Entering intensities come from the upwind side of each axis.
  const double* bx = I_bnd_[px ? 0 : 1].data() + d * mesh_.side_faces(0);  // indexed j + ny k
  const double* by = I_bnd_[py ? 2 : 3].data() + d * mesh_.side_faces(2);  // indexed i + nx k
  const double* bz = I_bnd_[pz ? 4 : 5].data() + d * mesh_.side_faces(4);  // indexed i + nx j
  for (int kk = 0; kk < nz; ++kk) {
    const int k = pz ? kk : nz - 1 - kk;
    for (int jj = 0; jj < ny; ++jj) {
      const int j = py ? jj : ny - 1 - jj;
      for (int ii = 0; ii < nx; ++ii) {
        const int i = px ? ii : nx - 1 - ii;
        const std::size_t c = i * sx + j * sy + k * sz;
        const double Ix = ii == 0 ? bx[j + std::size_t(ny) * k] : (px ? I[c - sx] : I[c + sx]);
        const double Iy = jj == 0 ? by[i + std::size_t(nx) * k] : (py ? I[c - sy] : I[c + sy]);
        const double Iz = kk == 0 ? bz[i + std::size_t(nx) * j] : (pz ? I[c - sz] : I[c + sz]);
        const double V = dx_[i] * dy_[j] * dz_[k];
        I[c] = dom::step_intensity(ax * (dy_[j] * dz_[k]), ay * (dx_[i] * dz_[k]), az * (dx_[i] * dy_[j]), Ix, Iy, Iz,
                                   a[c], E[c], q.w, V);
      }
    }
  }
}

void DomSweep::iteration(const double* a, const double* E) {
  fill_boundary_intensities();
  sweep_all(a, E);
  accumulate_G();
  update_walls();
}

void DomSweep::sweep_all(const double* a, const double* E) {
  for (std::size_t d = 0; d < ndir(); ++d) sweep_direction(d, a, E);
}

double DomSweep::G_of_cell(std::size_t c) const {
  double g = 0.0;
  for (std::size_t d = 0; d < ndir(); ++d) g += quad_[d].w * I_[d * ncell_ + c];
  return g;
}

void DomSweep::accumulate_G() {
  for (std::size_t c = 0; c < ncell_; ++c) G_[c] = G_of_cell(c);
}

void DomSweep::update_wall_row(int side, int ib) {
  const auto ab = Mesh::side_axes(side);
  const int na = mesh_.n(ab[0]);
  const std::size_t nf = mesh_.side_faces(side);
  const auto& s = bnd_.sides[side];
  for (int ia = 0; ia < na; ++ia) {
    const std::size_t f = ia + std::size_t(na) * ib;
    const std::size_t c = mesh_.boundary_cell(side, ia, ib);
    // Eq. 19: q_in = sum over directions hitting the wall of I (D . n).
    double qin = 0.0;
    for (std::size_t d : leaving_[side]) qin += outward(quad_[d], side) * I_[d * ncell_ + c];
    q_in_[side][f] = qin;
    if (s.kind == BoundaryKind::symmetry) {
      q_out_[side][f] = qin;  // specular: all of it goes back
      // Specular reflection: what enters along d left along its mirror image.
      for (std::size_t d : entering_[side])
        I_bnd_[side][d * nf + f] = I_[quad_.mirror(d, side_axis(side)) * ncell_ + c];
    } else {
      const double T = homogeneous_ ? 0.0 : s.T[f];
      q_out_[side][f] = dom::wall_q_out(qin, s.eps[f], T);                         // Eq. 20
      I_wall_[side][f] = dom::wall_intensity(q_out_[side][f], hemisphere_[side]);  // Eq. 21
    }
  }
}

void DomSweep::update_walls() {
  for (int side = 0; side < n_sides; ++side)
    for (int ib = 0; ib < mesh_.n(Mesh::side_axes(side)[1]); ++ib) update_wall_row(side, ib);
}

std::size_t DomSweep::state_size() const {
  std::size_t n = 0;
  for (int side = 0; side < n_sides; ++side) {
    const std::size_t nf = mesh_.side_faces(side);
    n += bnd_.sides[side].kind == BoundaryKind::symmetry ? entering_[side].size() * nf : nf;
  }
  return n;
}

void DomSweep::read_state(double* x) const {
  for (int side = 0; side < n_sides; ++side) {
    const std::size_t nf = mesh_.side_faces(side);
    if (bnd_.sides[side].kind != BoundaryKind::symmetry) {
      x = std::copy(I_wall_[side].begin(), I_wall_[side].end(), x);
      continue;
    }
    for (std::size_t d : entering_[side]) {
      const auto from = I_bnd_[side].begin() + std::ptrdiff_t(d * nf);
      x = std::copy(from, from + std::ptrdiff_t(nf), x);
    }
  }
}

void DomSweep::write_state(const double* x) {
  for (int side = 0; side < n_sides; ++side) {
    const std::size_t nf = mesh_.side_faces(side);
    if (bnd_.sides[side].kind != BoundaryKind::symmetry) {
      std::copy(x, x + nf, I_wall_[side].begin());
      x += nf;
      continue;
    }
    for (std::size_t d : entering_[side]) {
      std::copy(x, x + nf, I_bnd_[side].begin() + std::ptrdiff_t(d * nf));
      x += nf;
    }
  }
}

double DomSweep::checked_G_max(int it) const {
  double gmax = 0.0;
  for (std::size_t c = 0; c < ncell_; ++c) {
    if (!std::isfinite(G_[c]))
      throw SolverError("dom", "G is not finite in cell " + std::to_string(c) + " at iteration " + std::to_string(it));
    gmax = std::max(gmax, std::abs(G_[c]));
  }
  return gmax;
}

void DomSweep::fail_to_converge(const RadiationStats& st) const {
  std::ostringstream m;
  if (spec_.boundary_solver == DomBoundarySolver::fixed_point)
    m << "no convergence (radiation.boundary_solver = \"fixed_point\"): relative change of G " << st.residual;
  else
    m << "no convergence (radiation.boundary_solver = \"gmres\"): bound on the relative change of G "
      << st.residual;
  m << " after " << st.iterations << " iterations (tolerance " << spec_.tolerance
    << "); raise radiation.max_iterations or the tolerance";
  throw SolverError("dom", m.str());
}

void DomSweep::solve_fixed_point(const double* a, const double* E, RadiationStats& st) {
  for (int it = 1; it <= spec_.max_iterations; ++it) {
    G_old_ = G_;
    iteration(a, E);
    const double gmax = checked_G_max(it);
    double dmax = 0.0;
    for (std::size_t c = 0; c < ncell_; ++c) dmax = std::max(dmax, std::abs(G_[c] - G_old_[c]));
    st.iterations = it;
    st.residual = gmax > 0 ? dmax / gmax : 0.0;
    if (progress_) progress_(it, st.residual);
    if (st.residual <= spec_.tolerance) {
      st.converged = true;
      return;
    }
  }
}

void DomSweep::solve_gmres(const double* a, const double* E, RadiationStats& st) {
  const auto n = Eigen::Index(state_size());
  // Krylov basis length per GMRES call (a call that reaches it ends the cycle; the next cycle
  // restarts from the true residual). Measured on a narrow slab whose symmetry planes dominate
  // (docs/radiation_models.md): 177, 156 and 86 iterations with 10, 30 and 100 (86 with 300
  // too: no restart happens). The basis holds restart + 1 state vectors, kept within the
  // memory of the intensity field or 128 MiB, whichever is larger, and at least 10.
  const double room = std::max(double(ndir()) * double(ncell_), double(1 << 24));
  const int restart = int(std::clamp(room / double(n) - 1.0, 10.0, 100.0));
  Eigen::VectorXd x(n), Tx(n), r(n);
  int it = 0;
  dom_gmres::BoundaryOperator op(n, [&](const Eigen::VectorXd& v, Eigen::VectorXd& y) {
    // y = v - A v: one iteration without sources maps the state v to A v.
    write_state(v.data());
    homogeneous_ = true;
    iteration(a, zero_.data());
    homogeneous_ = false;
    read_state(y.data());
    y = v - y;
    ++it;
  });
  read_state(x.data());
  for (;;) {
    iteration(a, E);  // the field of state x; the state is now T(x)
    ++it;
    const double gmax = checked_G_max(it);
    read_state(Tx.data());
    r = Tx - x;
    st.iterations = it;
    // No G can change by more than 4 pi max|r| in one more iteration (dom_sweep.hpp).
    const double target = spec_.tolerance * gmax / (4.0 * pi);
    st.residual = gmax > 0 ? r.lpNorm<Eigen::Infinity>() / (gmax / (4.0 * pi)) : 0.0;
    if (progress_) progress_(it, st.residual);
    if (st.residual <= spec_.tolerance) {
      st.converged = true;
      return;
    }
    const int budget = std::min(restart, spec_.max_iterations - it - 1);  // one iteration kept for the field
    if (budget < 1) return;
    Eigen::GMRES<dom_gmres::BoundaryOperator, Eigen::IdentityPreconditioner> gmres;
    gmres.set_restart(budget);
    gmres.setMaxIterations(budget);
    // The 2-norm bounds the max-norm, so this residual meets the target; the true residual is
    // checked by the next iteration whatever GMRES's own estimate says.
    gmres.setTolerance(std::min(1.0, target / r.norm()));
    gmres.compute(op);
    const Eigen::VectorXd d = gmres.solve(r);
    x += d;
    write_state(x.data());
  }
}

RadiationStats DomSweep::solve(const std::vector<double>& a, const std::vector<double>& E) {
  const auto t0 = std::chrono::steady_clock::now();
  if (a.size() != ncell_ || E.size() != ncell_) throw SolverError("dom", "source fields do not match the mesh");
  RadiationStats st;
  st.directions = ndir();
  st.converged = false;
  if (!needs_iteration_) {
    // A = 0: a single sweep is the exact discrete solution.
    iteration(a.data(), E.data());
    checked_G_max(1);
    st.iterations = 1;
    st.residual = 0.0;
    st.converged = true;
    if (progress_) progress_(1, 0.0);
  } else if (spec_.boundary_solver == DomBoundarySolver::fixed_point) {
    solve_fixed_point(a.data(), E.data(), st);
  } else {
    solve_gmres(a.data(), E.data(), st);
  }
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!st.converged) fail_to_converge(st);
  return st;
}

}  // namespace granrad
