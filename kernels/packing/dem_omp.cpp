#include "kernels/packing/dem_omp.hpp"

#include <algorithm>
#include <omp.h>

#include "reference/core/error.hpp"

namespace granrad::dem {

DemSystemOmp::DemSystemOmp(const PackSpec& spec, int threads)
    : DemSystem(spec), threads_(threads > 0 ? threads : omp_get_max_threads()) {}

DemSystemOmp::DemSystemOmp(const DemSystem& state, int threads)
    : DemSystem(state), threads_(threads > 0 ? threads : omp_get_max_threads()) {}

void DemSystemOmp::compute_forces(std::vector<V3>& F, std::vector<V3>& T, std::vector<Spring>& next) {
  const long long N = (long long)x_.size();
  const Cells cl = build_cells();
  const V3 g = gravity_force();
  std::vector<std::vector<Spring>> part(static_cast<std::size_t>(threads_));
#pragma omp parallel num_threads(threads_)
  {
    std::vector<Spring>& mine = part[std::size_t(omp_get_thread_num())];
    mine.reserve(springs_.size() / std::size_t(threads_) + 16);
    std::vector<int> lower;  // neighbours p < i in contact candidates, sorted
    V3 f, t;
    Spring s;
#pragma omp for schedule(static)
    for (long long ii = 0; ii < N; ++ii) {
      const std::size_t i = std::size_t(ii);
      V3 Fi = g, Ti{};
      int nb[27];
      const int nn = neighbour_cells(cl, x_[i], nb);
      // Pairs (p, i), p < i, in increasing p: the force on the "j" side of pair_contact(p, i).
      lower.clear();
      for (int k = 0; k < nn; ++k)
        for (int q = cl.start[nb[k]]; q < cl.start[nb[k] + 1]; ++q)
          if (std::size_t(cl.items[q]) < i) lower.push_back(cl.items[q]);
      std::sort(lower.begin(), lower.end());
      for (int p : lower)
        if (pair_contact(std::size_t(p), i, f, t, s))
          for (int b = 0; b < 3; ++b) {
            Fi[b] += f[b];
            Ti[b] += t[b];
          }
      const std::size_t first = mine.size();
      for (int w = 0; w < 6; ++w)
        if (wall_contact(i, w, f, t, s)) {
          for (int b = 0; b < 3; ++b) {
            Fi[b] += f[b];
            Ti[b] += t[b];
          }
          mine.push_back(s);
        }
      // Pairs (i, j), j > i, in the reference's cell order; i stores their springs.
      for (int k = 0; k < nn; ++k)
        for (int q = cl.start[nb[k]]; q < cl.start[nb[k] + 1]; ++q) {
          const std::size_t j = std::size_t(cl.items[q]);
          if (j <= i || !pair_contact(i, j, f, t, s)) continue;
          for (int b = 0; b < 3; ++b) {
            Fi[b] -= f[b];
            Ti[b] += t[b];
          }
          mine.push_back(s);
        }
      std::sort(mine.begin() + std::ptrdiff_t(first), mine.end(),
                [](const Spring& a, const Spring& b) { return a.key < b.key; });
      F[i] = Fi;
      T[i] = Ti;
    }
  }
  // Threads hold contiguous, increasing blocks of i, and keys increase with i: concatenating in
  // thread order gives the springs sorted by key.
  std::size_t total = 0;
  for (const auto& p : part) total += p.size();
  next.clear();
  next.reserve(total);
  for (const auto& p : part) next.insert(next.end(), p.begin(), p.end());
}

// The backend-dispatching settle() of programs linked with the kernels (it overrides the weak
// reference-only one in reference/packing/dem.cpp; see dem.hpp).
Bed settle(const PackSpec& spec) {
  if (spec.backend == "openmp") {
    DemSystemOmp sys(spec, spec.threads);
    return settle(spec, sys);
  }
  if (spec.backend != "reference")
    throw InputError(spec.source, "settle.backend", "unknown backend \"" + spec.backend + "\"");
  DemSystem sys(spec);
  return settle(spec, sys);
}

}  // namespace granrad::dem
