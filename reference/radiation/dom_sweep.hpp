#pragma once
// Reference Discrete Ordinates solver (Eqs. 11, 14, 15, 19-21): one plain upwind sweep per
// direction over the Cartesian mesh (step scheme, dom_formulas.hpp), grey diffuse walls and
// symmetry planes (specular reflection), solving for the boundary intensities that are
// consistent with the field they produce.
//
// One iteration (= one sweep of all directions; Jacobi, so directions are independent):
//   1. boundary intensities for every entering direction: walls I_0 = q_out/pi (Eq. 21);
//      symmetry planes keep the entering intensities set in step 4;
//   2. sweep every direction (the hot batch, sweep_all);
//   3. G = sum_d w_d I_d (Eq. 11, accumulate_G);
//   4. q_in per wall face (Eq. 19), q_out (Eq. 20) and I_0; on symmetry planes the entering
//      intensity of every direction from the leaving intensity of its mirror image.
// The boundary state x is what step 1 reads: per wall face its I_0 [W/(m^2 sr)], per symmetry
// face and entering direction the mirrored intensity. For fixed a, E and wall temperatures
// the DOM is linear, so one iteration is an affine map x -> T(x) = A x + b and the discrete
// solution is the fixed point x = T(x), i.e. (I - A) x = b. Two ways to reach it
// (radiation.boundary_solver, dom_options.hpp):
// - fixed_point: x <- T(x) until the relative change of G between iterations is at most the
//   tolerance. The error contracts by the spectral radius of A per iteration, which is close
//   to 1 for reflecting walls facing each other through a thin medium and for symmetry planes
//   that a cell's rays cross many times (a slab one cell wide, 0.1 of its thickness, between
//   symmetry side planes: 296 iterations to 1e-12).
// - gmres (default): Eigen's GMRES (unsupported IterativeSolvers, no preconditioner) on
//   (I - A) d = r, r = T(x) - x, matrix-free: each product A v is one iteration with the
//   sources switched off (E = 0, no wall emission), so one sweep. A cycle is one iteration
//   for r, at most `restart` GMRES products, and one iteration at x + d that gives the field
//   and the next residual. It stops when 4 pi max|r| / max G <= tolerance: since the step
//   scheme without sources makes every intensity a weighted mean (weights <= 1) of its upwind
//   values, one more iteration could change no G by more than 4 pi max|r| (the direction
//   weights sum to 4 pi), so this bounds the quantity the fixed point measures. A direct solve
//   would need one sweep per unknown to build A (one per wall face, for symmetry planes one per
//   face and entering direction: 294 on the De Beer meshes, 3800 on the default one), where
//   GMRES needs 3-86 sweeps per solve on the scenes measured (docs/radiation_models.md).
// Without reflecting boundaries (all walls black, no symmetry) one iteration is exact (A = 0).
// Iterations counted and limited (max_iterations) are sweeps of all directions in both modes;
// gmres reports progress after each iteration that gives a field (not after its products).
// Storage: I per direction and cell, contiguous, allocated once at construction; gmres adds
// its Krylov basis, (restart + 1) vectors of the boundary unknowns.
#include <vector>

#include "reference/radiation/dom_options.hpp"
#include "reference/radiation/quadrature.hpp"
#include "reference/radiation/radiation_model.hpp"

namespace granrad {

class DomSweep : public RadiationModel {
 public:
  DomSweep(const RadiationSetup& setup, const DomOptions& options);
  std::string description() const override;
  double tolerance() const override { return spec_.tolerance; }
  RadiationStats solve(const std::vector<double>& a, const std::vector<double>& E) override;

  const Quadrature& quadrature() const { return quad_; }
  // Intensity of direction d in cell c [W/(m^2 sr)].
  double intensity(std::size_t d, std::size_t c) const { return I_[d * ncell_ + c]; }

 protected:
  // Steps 1-4 of one iteration, in order; kernels run them in one threaded region.
  virtual void iteration(const double* a, const double* E);
  // The hot batch: sweep all directions (Eq. 15) with the boundary intensities of step 1.
  virtual void sweep_all(const double* a, const double* E);
  // Eq. 11 over all cells.
  virtual void accumulate_G();
  // Boundary work of an iteration (steps 1 and 4), per side; kernels may thread them.
  virtual void fill_boundary_intensities();
  virtual void update_walls();
  // One direction's sweep; the kernels call this same function.
  void sweep_direction(std::size_t d, const double* a, const double* E);
  // Eq. 11 for one cell, summing directions in index order.
  double G_of_cell(std::size_t c) const;
  // Step 1 for one side and one entering direction (index into entering(side)).
  void fill_boundary(int side, std::size_t entering_index);
  // Step 4 for one row ib of faces of a side (walls: Eqs. 19-21; symmetry: the mirrored
  // entering intensities).
  void update_wall_row(int side, int ib);
  const std::vector<std::size_t>& entering(int side) const { return entering_[side]; }
  const Mesh& mesh() const { return mesh_; }
  // The direction weights w_d [sr], for kernels summing G in blocks.
  const Quadrature& quad() const { return quad_; }
  const double* intensities() const { return I_.data(); }
  double* intensities(std::size_t d) { return I_.data() + d * ncell_; }
  // Entering intensities of direction d on a side (faces indexed as in mesh.hpp).
  const double* entering_intensity(int side, std::size_t d) const {
    return I_bnd_[side].data() + d * mesh_.side_faces(side);
  }
  const std::vector<double>& widths(int axis) const { return axis == 0 ? dx_ : axis == 1 ? dy_ : dz_; }

  std::size_t ndir() const { return quad_.size(); }
  std::size_t ncell_;

 private:
  // The boundary state x (see the header): size, and copies between it and the solver's arrays.
  std::size_t state_size() const;
  void read_state(double* x) const;
  void write_state(const double* x);
  // The two ways of solving; both leave the field of the last iteration and return the stats
  // with iterations and residual filled.
  void solve_fixed_point(const double* a, const double* E, RadiationStats& st);
  void solve_gmres(const double* a, const double* E, RadiationStats& st);
  // Checks the field of iteration `it` for finite values; returns max |G| [W/m^2].
  double checked_G_max(int it) const;
  [[noreturn]] void fail_to_converge(const RadiationStats& st) const;

  const Mesh& mesh_;
  const RadiationBoundaries& bnd_;
  DomOptions spec_;
  std::function<void(int, double)> progress_;
  Quadrature quad_;
  bool needs_iteration_;
  // While true, step 4 leaves out the walls' emission (the linear part A of the map T).
  bool homogeneous_ = false;
  std::vector<double> zero_;   // [W/m^3] E = 0 per cell, for the products A v
  std::vector<double> I_;      // [W/(m^2 sr)] direction-major: I_[d * ncell + c]
  std::vector<double> G_old_;  // [W/m^2]
  std::vector<double> dx_, dy_, dz_;  // cell widths [m]
  // Per side: entering/leaving directions, the hemisphere sum of |D . n| over entering
  // directions [sr], the wall's leaving intensity per face, and the entering intensity for
  // every direction and face: I_bnd_[side][d * nfaces + f].
  std::array<std::vector<std::size_t>, n_sides> entering_, leaving_;
  std::array<double, n_sides> hemisphere_{};
  std::array<std::vector<double>, n_sides> I_wall_, I_bnd_;
};

}  // namespace granrad
