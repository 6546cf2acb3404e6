// The DOM's two boundary solvers (radiation.boundary_solver, reference/radiation/dom_sweep.hpp):
// GMRES on the linear boundary system (the default) and the plain fixed-point iteration.
//
// - A reflecting grey slab (tau_L = 0.7, hot medium, walls of emissivity 0.6 and 0.3) against
//   the exact discrete-angle net-radiation solution, with both solvers; GMRES in at most 20
//   iterations and the same answer as the fixed point.
// - A narrow slab whose side symmetry planes dominate the iteration: same answer, far fewer
//   iterations (the case GMRES helps least; docs/radiation_models.md).
// - Symmetry: a half box with a symmetry plane gives the full mirrored box's field.
// - Black walls and no symmetry plane: one iteration, exact.
// - Too few iterations: a SolverError naming the keys.
// - The scene key: default, both values, and a bad value rejected.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "reference/core/error.hpp"
#include "reference/radiation/dom_sweep.hpp"
#include "reference/scene/scene.hpp"
#include "verification/support/compare.hpp"
#include "verification/support/run.hpp"
#include "verification/support/scene_text.hpp"
#include "verification/support/scenes.hpp"
#include "verification/support/tolerances.hpp"

using namespace granrad;
using namespace granrad::testing;

namespace {

constexpr double Eb_medium = 1000.0, Eb1 = 2.0e4, Eb2 = 500.0;  // [W/m^2]
constexpr double eps1 = 0.6, eps2 = 0.3, tauL = 0.7;

DomOptions with_solver(DomOptions d, DomBoundarySolver b) {
  d.boundary_solver = b;
  return d;
}

// The reflecting slab: L = 1 m, nz cells, lateral extent W (slab_scene uses 100 L).
Scene reflecting_slab(int nz, DomBoundarySolver b, double W_over_L = 100.0) {
  auto s = slab_scene(1.0, nz, tauL, temperature_for(Eb_medium), wall(temperature_for(Eb1), eps1),
                      wall(temperature_for(Eb2), eps2), with_solver(fvdom(4, 3), b));
  s.domain.hi = {W_over_L, W_over_L, 1.0};
  s.faces[0] = uniform_faces(0, W_over_L, 1);
  s.faces[1] = uniform_faces(0, W_over_L, 1);
  return s;
}

// Net-radiation solution of the discrete-angle slab (exact along each direction, the limit of
// the step scheme under mesh refinement): a wall's irradiation is t J_other + (1 - t) E_b,m
// with the quadrature's diffuse transmissivity t = sum_{D_z > 0} D_z exp(-tau_L / mu_d) / pi
// (mu_d = D_z / w_d; the fvdom half-range sum of D_z is exactly pi). Returns q_net of the
// zmin wall, H - J [W/m^2].
double discrete_qnet1(const Quadrature& Q) {
  double t = 0;
  for (const auto& d : Q.directions())
    if (d.D[2] > 0) t += d.D[2] * std::exp(-tauL / (d.D[2] / d.w)) / pi;
  const double r1 = 1 - eps1, r2 = 1 - eps2, m = (1 - t) * Eb_medium;
  // J1 = eps1 Eb1 + r1 (t J2 + m), J2 = eps2 Eb2 + r2 (t J1 + m)
  const double J1 = (eps1 * Eb1 + r1 * m + r1 * t * (eps2 * Eb2 + r2 * m)) / (1 - r1 * r2 * t * t);
  const double J2 = eps2 * Eb2 + r2 * (t * J1 + m);
  return t * J2 + m - J1;
}

}  // namespace

TEST_CASE("reflecting slab: GMRES and the fixed point against the exact discrete-angle solution", "[dom][gmres]") {
  // Mesh error of the step scheme is first order (verification/cases/slab_test.cpp). Measured
  // here (both solvers alike, to the digits printed) relative errors of q_net at zmin for
  // nz = 100, 200, 400: 5.34e-4, 2.67e-4, 1.33e-4; required: nz = 400 below 1.5x the measured
  // value, and halving from 200 to 400 (order in [0.9, 1.1]).
  const auto fp200 = run(reflecting_slab(200, DomBoundarySolver::fixed_point));
  const auto gm200 = run(reflecting_slab(200, DomBoundarySolver::gmres));
  const auto fp = run(reflecting_slab(400, DomBoundarySolver::fixed_point));
  const auto gm = run(reflecting_slab(400, DomBoundarySolver::gmres));
  const double exact = discrete_qnet1(dynamic_cast<const DomSweep&>(*gm.problem->radiation).quadrature());
  auto err = [&](const Solved& s) { return std::abs(s.result.walls[4].q_net - exact) / std::abs(exact); };
  INFO("q_net1 exact " << exact << "; fixed point " << fp.result.walls[4].q_net << " in "
                       << fp.result.radiation.iterations << " iterations, gmres " << gm.result.walls[4].q_net << " in "
                       << gm.result.radiation.iterations);
  INFO("errors nz 200: " << err(fp200) << ", " << err(gm200) << "; nz 400: " << err(fp) << ", " << err(gm));
  for (const Solved* s : {&fp, &gm}) CHECK(err(*s) < 1.5 * 1.33e-4);
  CHECK(observed_order(err(gm200), err(gm)) == Approx(1.0).margin(0.1));
  // The same discrete solution: each solver leaves at most ~tol (1e-12) of the relative
  // change of G (the fixed point's remaining error is tol rho / (1 - rho), rho ~ 0.2 here from
  // 17 iterations to 1e-12); measured max difference of G 4.9e-14 (relative to max G), of the
  // wall fluxes 1.1e-13; required 1e-11, a margin of 10 on tol.
  CHECK(max_rel_diff(gm.problem->radiation->G(), fp.problem->radiation->G()) < 1e-11);
  for (int side : {4, 5}) {
    CHECK(max_rel_diff(gm.problem->radiation->q_in(side), fp.problem->radiation->q_in(side)) < 1e-11);
    CHECK(max_rel_diff(gm.problem->radiation->q_out(side), fp.problem->radiation->q_out(side)) < 1e-11);
  }
  // Iterations are sweeps of all directions in both modes. Measured: fixed point 17, GMRES 9
  // (one sweep for the residual, 7 products, one sweep for the field).
  CHECK(gm.result.radiation.iterations <= 20);
  CHECK(gm.result.radiation.iterations < fp.result.radiation.iterations);
  CHECK(gm.result.radiation.residual <= tol::dom_converged);
  // The energy balance closes for the GMRES field as for the fixed point's (measured -1.8e-14
  // and -7.7e-14 of the emitted power; 1e-9 as in verification/cases/slab_test.cpp).
  CHECK(std::abs(gm.result.energy.relative) < 1e-9);
}

TEST_CASE("narrow slab dominated by its symmetry planes: same answer, fewer iterations", "[dom][gmres]") {
  // W = 0.1 L: the lateral faces' share of each cell's inflow is large, and a ray crosses the
  // lateral cell once per iteration, so the fixed point contracts slowly (measured 296
  // iterations at nz = 100; GMRES 84: the spectrum of A spreads along the directions; no
  // restart happens with the basis of 100). The converged field does not depend on W (the
  // lateral terms cancel by symmetry), so the wide slab's field is the reference.
  const auto fp = run(reflecting_slab(100, DomBoundarySolver::fixed_point, 0.1));
  const auto gm = run(reflecting_slab(100, DomBoundarySolver::gmres, 0.1));
  const auto wide = run(reflecting_slab(100, DomBoundarySolver::gmres));
  INFO("iterations: fixed point " << fp.result.radiation.iterations << ", gmres " << gm.result.radiation.iterations);
  CHECK(gm.result.radiation.iterations * 2 < fp.result.radiation.iterations);
  // Fixed point: rho ~ 0.91 here (293 iterations to 1e-12), remaining error tol rho/(1-rho)
  // ~ 1e-11 of max G; measured: GMRES - fixed point 1.03e-11, GMRES - wide slab 4.2e-15 (G) and
  // 1.8e-15 (q_in); required 1e-10.
  CHECK(max_rel_diff(gm.problem->radiation->G(), fp.problem->radiation->G()) < 1e-10);
  CHECK(max_rel_diff(gm.problem->radiation->G(), wide.problem->radiation->G()) < 1e-10);
  CHECK(max_rel_diff(gm.problem->radiation->q_in(4), wide.problem->radiation->q_in(4)) < 1e-10);
}

namespace {

// A box [0, 2] x [0, 1] x [0, 1] m, grey walls, a medium with a hot and a dense region placed
// symmetrically about x = 1; or its half x <= 1 with a symmetry plane at x = 1.
Scene mirrored_box(bool half, DomBoundarySolver b) {
  Scene s;
  s.source = half ? "half box" : "full box";
  s.domain.lo = {0, 0, 0};
  s.domain.hi = {half ? 1.0 : 2.0, 1.0, 1.0};
  s.faces = {uniform_faces(0, s.domain.hi[0], half ? 5 : 10), uniform_faces(0, 1, 4), uniform_faces(0, 1, 3)};
  s.boundaries[0] = wall(400, 0.5);
  s.boundaries[1] = half ? symmetry() : wall(400, 0.5);
  s.boundaries[2] = wall(900, 0.7);
  s.boundaries[3] = wall(300, 0.4);
  s.boundaries[4] = wall(600, 0.8);
  s.boundaries[5] = wall(350, 0.3);
  s.medium.absorption = 0.3;
  s.medium.temperature = 500;
  for (double x0 : {0.2, 1.6}) s.medium.regions.push_back({{{x0, 0.25, 0.0}, {x0 + 0.2, 0.75, 0.7}}, 4.0, 1200});
  use_dom(s) = with_solver(fvdom(4, 3, 1), b);
  return s;
}

}  // namespace

TEST_CASE("a symmetry plane gives the mirrored full domain's field", "[dom][gmres][symmetry]") {
  // The discrete equations of the full box restricted to x <= 1 are those of the half box (the
  // mesh and the quadrature are mirror-symmetric), so the two fields agree to the solvers'
  // tolerance: measured 7.1e-14 (GMRES) and 5.0e-13 (fixed point) for G (relative to max G,
  // both mirror cells) and for the xmin wall's q_in; required 1e-10, the converged tolerance
  // 1e-12 times 100 for the fixed point's remaining error. (Iterations measured: GMRES 14 full,
  // 17 half; fixed point 26 and 31.)
  const auto b = GENERATE(DomBoundarySolver::gmres, DomBoundarySolver::fixed_point);
  INFO(to_string(b));
  const auto full = run(mirrored_box(false, b));
  const auto half = run(mirrored_box(true, b));
  const Mesh& mf = full.problem->mesh;
  const Mesh& mh = half.problem->mesh;
  const auto& Gf = full.problem->radiation->G();
  const auto& Gh = half.problem->radiation->G();
  double gmax = 0, dmax = 0;
  for (int k = 0; k < mh.n(2); ++k)
    for (int j = 0; j < mh.n(1); ++j)
      for (int i = 0; i < mh.n(0); ++i) {
        const double g = Gh[mh.index(i, j, k)];
        const double gl = Gf[mf.index(i, j, k)], gr = Gf[mf.index(mf.n(0) - 1 - i, j, k)];
        gmax = std::max(gmax, std::abs(g));
        dmax = std::max({dmax, std::abs(g - gl), std::abs(g - gr)});
      }
  CHECK(dmax / gmax < 1e-10);
  // The xmin wall of the half box is the full box's xmin wall.
  CHECK(max_rel_diff(half.problem->radiation->q_in(0), full.problem->radiation->q_in(0)) < 1e-10);
  INFO("iterations: full " << full.result.radiation.iterations << ", half " << half.result.radiation.iterations);
  CHECK(half.result.radiation.converged);
}

TEST_CASE("black walls without symmetry planes: one iteration", "[dom][gmres]") {
  // A = 0: the single sweep is the exact discrete solution in both modes, the same sweep.
  Scene s = mirrored_box(false, DomBoundarySolver::gmres);
  for (auto& b : s.boundaries) b.emissivity = 1.0;
  const auto gm = run(s);
  use_dom(s).boundary_solver = DomBoundarySolver::fixed_point;
  const auto fp = run(s);
  CHECK(gm.result.radiation.iterations == 1);
  CHECK(fp.result.radiation.iterations == 1);
  CHECK(gm.problem->radiation->G() == fp.problem->radiation->G());  // bitwise: the same single sweep
}

TEST_CASE("too few iterations: a SolverError naming the keys", "[dom][gmres]") {
  // The narrow slab needs ~84 (GMRES) and ~293 (fixed point) iterations; 5 cannot do.
  const auto b = GENERATE(DomBoundarySolver::gmres, DomBoundarySolver::fixed_point);
  Scene s = reflecting_slab(50, b, 0.1);
  use_dom(s).max_iterations = 5;
  try {
    run(s);
    FAIL("converged in 5 iterations");
  } catch (const SolverError& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.find("radiation.max_iterations") != std::string::npos);
    CHECK(msg.find("radiation.boundary_solver = \"" + to_string(b) + "\"") != std::string::npos);
    CHECK(msg.find("after 5 iterations") != std::string::npos);
  }
}

TEST_CASE("radiation.boundary_solver: default gmres, fixed_point selectable, bad values rejected", "[dom][scene]") {
  auto t = walled_box("", "[1.0, 1.0, 1.0]", "[2, 2, 2]", "300.0");
  CHECK(dom_options(parse_scene_text(t.str(), "s.toml")).boundary_solver == DomBoundarySolver::gmres);
  t.set("radiation", "boundary_solver", "\"fixed_point\"");
  CHECK(dom_options(parse_scene_text(t.str(), "s.toml")).boundary_solver == DomBoundarySolver::fixed_point);
  t.set("radiation", "boundary_solver", "\"gmres\"");
  CHECK(dom_options(parse_scene_text(t.str(), "s.toml")).boundary_solver == DomBoundarySolver::gmres);
  t.set("radiation", "boundary_solver", "\"jacobi\"");
  expect_scene_error(t, "radiation.boundary_solver", {"jacobi", "gmres", "fixed_point"});
}
