// The DOM's boundary solvers on the OpenMP kernel: the GMRES driver (DomSweep::solve) is shared
// code and the kernel only overrides the batch of an iteration, so reference and openmp give the
// same iterations, G and wall fluxes, to tol::kernel_vs_reference (1e-12 relative; its reason in
// verification/support/tolerances.hpp), at 1 and 2 threads, for both boundary solvers, on the
// same seeded random sources (absorption and emission per cell) and on scenes with reflecting
// walls, a wall patch and symmetry planes. Each model solves twice (fresh, then warm-started
// from its own state with new sources, as in the time loop).
#include <catch2/catch.hpp>
#include <random>

#include "reference/radiation/dom_sweep.hpp"
#include "verification/support/box_scene.hpp"
#include "verification/support/compare.hpp"
#include "verification/support/run.hpp"
#include "verification/support/tolerances.hpp"

using namespace granrad;
using namespace granrad::testing;

namespace {

struct Sources {
  std::vector<double> a, E;  // [1/m], [W/m^3] per cell
};

// Seeded random sources: a in [0, 20] 1/m, E = 4 a sigma T^4 with T in [300, 1500] K.
Sources random_sources(std::size_t n, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> ua(0.0, 20.0), uT(300.0, 1500.0);
  Sources s;
  for (std::size_t c = 0; c < n; ++c) {
    const double a = ua(g), T = uT(g);
    s.a.push_back(a);
    s.E.push_back(4 * a * sigma_sb * T * T * T * T);
  }
  return s;
}

Scene scene_named(const std::string& name, DomBoundarySolver b) {
  DomOptions d = name == "irregular-sn4" ? sn(4, 1e-10) : fvdom(4, 3, 2, 1e-10);
  d.boundary_solver = b;
  if (name == "slab") {
    // Symmetry side planes on a narrow slab: the symmetry unknowns dominate the boundary state.
    auto s = slab_scene(1.0, 30, 0.7, 800, wall(1200, 0.6), wall(400, 0.3), d);
    s.domain.hi = {0.2, 0.2, 1.0};
    s.faces[0] = uniform_faces(0, 0.2, 1);
    s.faces[1] = uniform_faces(0, 0.2, 1);
    return s;
  }
  return irregular_box(d);  // a symmetry plane, grey walls, a patch
}

}  // namespace

TEST_CASE("openmp DOM kernel equals the reference with either boundary solver", "[equivalence][gmres]") {
  const std::string name = GENERATE("irregular-fvdom", "irregular-sn4", "slab");
  const auto b = GENERATE(DomBoundarySolver::gmres, DomBoundarySolver::fixed_point);
  const int threads = GENERATE(1, 2);
  INFO(name << ", " << to_string(b) << ", " << threads << " thread(s)");
  auto ref = assemble_on(scene_named(name, b), "reference");
  auto omp = assemble_on(scene_named(name, b), "openmp", threads);
  for (unsigned seed : {11u, 12u}) {
    const auto src = random_sources(ref->mesh.cells(), seed);
    const auto sr = ref->radiation->solve(src.a, src.E);
    const auto so = omp->radiation->solve(src.a, src.E);
    INFO("seed " << seed << ": " << sr.iterations << " iterations");
    CHECK(so.iterations == sr.iterations);
    CHECK(so.residual == Approx(sr.residual).epsilon(1e-9));
    const auto& R = *ref->radiation;
    const auto& K = *omp->radiation;
    CHECK(max_rel_diff(K.G(), R.G()) <= tol::kernel_vs_reference);
    for (int side = 0; side < n_sides; ++side) {
      CHECK(max_rel_diff(K.q_in(side), R.q_in(side)) <= tol::kernel_vs_reference);
      CHECK(max_rel_diff(K.q_out(side), R.q_out(side)) <= tol::kernel_vs_reference);
    }
  }
}
