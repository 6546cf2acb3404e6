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
  const std::size_t N = x_.size();
  const Cells cl = build_cells();
  const V3 g = gravity_force();
  const int nt = threads_;
  recs_.resize(static_cast<std::size_t>(nt));
  part_.resize(static_cast<std::size_t>(nt));
  first_.resize(static_cast<std::size_t>(nt));
  own_begin_.resize(N + 1);
  own_count_.resize(N);
  in_start_.resize(N + 1);
  fill_.resize(N);
  std::vector<int> block_first(static_cast<std::size_t>(nt) + 1);
  for (int b = 0; b <= nt; ++b) block_first[std::size_t(b)] = int(N * std::size_t(b) / std::size_t(nt));
  auto& recs = recs_;
  auto& part = part_;
  auto& own_begin = own_begin_;
  auto& own_count = own_count_;
  auto& in_start = in_start_;
  auto& incoming = incoming_;
#pragma omp parallel num_threads(nt)
  {
    const int b = omp_get_thread_num();
    const std::size_t i0 = std::size_t(block_first[std::size_t(b)]), i1 = std::size_t(block_first[std::size_t(b) + 1]);
    // Work on thread-local vectors (their buffers taken from the shared slots and given back
    // below): push_back on the shared slots would write vector headers that share a cache line
    // between threads (false sharing: measured, it cost all of the 2-thread speedup).
    std::vector<Rec> mine;
    std::vector<Spring> springs;
    mine.swap(recs[std::size_t(b)]);
    springs.swap(part[std::size_t(b)]);
    mine.clear();
    springs.clear();
    V3 f, t;
    Spring s;
    // Phase 1: each contact once, by its owner, in the reference's order (walls, then the pairs
    // j > i in increasing cell index); springs stored by the owner.
    std::vector<std::size_t>& first = first_[std::size_t(b)];
    first.resize(i1 - i0 + 1);
    for (std::size_t i = i0; i < i1; ++i) {
      first[i - i0] = mine.size();
      const std::size_t s0 = springs.size();
      for (int w = 0; w < 6; ++w)
        if (wall_contact(i, w, f, t, s)) {
          mine.push_back({-w - 1, f, t});
          springs.push_back(s);
        }
      int nb[27];
      const int nn = neighbour_cells(cl, x_[i], nb);
      for (int k = 0; k < nn; ++k)
        for (int q = cl.start[nb[k]]; q < cl.start[nb[k] + 1]; ++q) {
          const std::size_t j = std::size_t(cl.items[q]);
          if (j <= i || !pair_contact(i, j, f, t, s)) continue;
          mine.push_back({int(j), f, t});
          springs.push_back(s);
        }
      std::sort(springs.begin() + std::ptrdiff_t(s0), springs.end(),
                [](const Spring& x, const Spring& y) { return x.key < y.key; });
    }
    first[i1 - i0] = mine.size();
    for (std::size_t i = i0; i < i1; ++i) {  // mine is complete: pointers stay valid (swap keeps the buffer)
      own_begin[i] = mine.data() + first[i - i0];
      own_count[i] = first[i - i0 + 1] - first[i - i0];
    }
    recs[std::size_t(b)].swap(mine);
    part[std::size_t(b)].swap(springs);
#pragma omp barrier
#pragma omp single
    {
      // Transpose: the pairs (p, i), p < i, per i in increasing p (a stable counting sort of
      // the owners' records, which come in increasing p).
      std::fill(in_start.begin(), in_start.end(), 0);
      for (const auto& r : recs)
        for (const Rec& c : r)
          if (c.j >= 0) ++in_start[std::size_t(c.j) + 1];
      for (std::size_t i = 0; i < N; ++i) in_start[i + 1] += in_start[i];
      incoming.resize(in_start[N]);
      std::copy(in_start.begin(), in_start.end() - 1, fill_.begin());
      for (const auto& r : recs)
        for (const Rec& c : r)
          if (c.j >= 0) incoming[fill_[std::size_t(c.j)]++] = &c;
    }
    // Phase 2: each particle sums its terms in the reference's order: gravity, the pairs (p, i)
    // in increasing p (+f), its walls (+f) and its pairs (i, j) (-f), torques alike.
    for (std::size_t i = i0; i < i1; ++i) {
      V3 Fi = g, Ti{};
      for (std::size_t k = in_start[i]; k < in_start[i + 1]; ++k)
        for (int a = 0; a < 3; ++a) {
          Fi[a] += incoming[k]->f[a];
          Ti[a] += incoming[k]->t[a];
        }
      for (std::size_t k = 0; k < own_count[i]; ++k) {
        const Rec& c = own_begin[i][k];
        for (int a = 0; a < 3; ++a) {
          if (c.j < 0) Fi[a] += c.f[a];
          else Fi[a] -= c.f[a];
          Ti[a] += c.t[a];
        }
      }
      F[i] = Fi;
      T[i] = Ti;
    }
  }
  // Blocks are contiguous and increasing in i, and keys increase with i: concatenating the
  // threads' springs in thread order gives them sorted by key.
  std::size_t total = 0;
  for (const auto& q : part) total += q.size();
  next.clear();
  next.reserve(total);
  for (const auto& q : part) next.insert(next.end(), q.begin(), q.end());
}

}  // namespace granrad::dem
