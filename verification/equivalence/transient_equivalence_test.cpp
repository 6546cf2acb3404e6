// Reference and kernels stay equal through a whole time loop (issue 3, item 7): the same
// moving, recycling bed with radiation and convection on the reference backend and on the
// OpenMP backend (DOM sweep and shell kernels) with 1 and 2 threads gives the same particle
// temperatures and the same G, to 1e-12 relative (by construction bitwise: same formulas,
// same summation order), and is deterministic at 2 threads.
#include <catch2/catch.hpp>

#include "reference/driver/transient.hpp"
#include "verification/support/particle_scenes.hpp"
#include "verification/support/run.hpp"

using namespace granrad;
using namespace granrad::testing;

namespace {
struct Outcome {
  std::vector<double> T, G, x;
  TransientResult tr;
};
Outcome run_bed(const std::string& backend, int threads) {
  register_kernels();
  if (threads > 0) set_kernel_threads(threads);
  Scene s = moving_bed(150, 0.5, 30.0, true);
  s.backend = backend;
  auto p = assemble(s);
  Outcome o;
  o.tr = run_transient(*p);
  o.T = p->particles[0].T;
  o.x = p->particles[0].x;
  o.G = p->radiation->G();
  return o;
}
double max_rel(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double d = 0, s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    s = std::max(s, std::abs(a[i]));
  }
  return d / s;
}
}  // namespace

TEST_CASE("transient moving bed: openmp equals reference", "[equivalence][transient]") {
  const Outcome ref = run_bed("reference", 0);
  // The bed did something: it recycled and heated.
  CHECK(ref.tr.outlet_count > 0);
  CHECK(ref.tr.last_window_mean_T > 310);
  const int threads = GENERATE(1, 2);
  INFO(threads << " thread(s)");
  const Outcome omp = run_bed("openmp", threads);
  CHECK(max_rel(ref.T, omp.T) <= 1e-12);
  CHECK(max_rel(ref.G, omp.G) <= 1e-12);
  CHECK(ref.x == omp.x);
  CHECK(omp.tr.outlet_mean_T == Approx(ref.tr.outlet_mean_T).epsilon(1e-12));
}

TEST_CASE("transient moving bed: openmp is deterministic at 2 threads", "[equivalence][transient]") {
  const Outcome a = run_bed("openmp", 2), b = run_bed("openmp", 2);
  CHECK(a.T == b.T);
  CHECK(a.G == b.G);
}
