#include "kernels/radiation/dom_sweep_omp.hpp"

#include <algorithm>
#include <omp.h>

namespace granrad {

std::string DomSweepOmp::description() const {
  return DomSweep::description() + ", openmp (" + std::to_string(omp_get_max_threads()) + " threads)";
}

void DomSweepOmp::iteration(const double* a, const double* E) {
#pragma omp parallel
  {
    fill_boundary_intensities();
    sweep_all(a, E);
    accumulate_G();
    update_walls();
  }
}

// The loops below are orphaned work-sharing constructs: they bind to the region opened by
// iteration() (and run serially if called outside one).
void DomSweepOmp::sweep_all(const double* a, const double* E) {
  const long n = long(ndir());
#pragma omp for schedule(static)
  for (long d = 0; d < n; ++d) sweep_direction(std::size_t(d), a, E);
}

void DomSweepOmp::accumulate_G() {
  // Blocks of 2048 cells (16 KiB of G) stay in L1 while the directions stream past.
  constexpr long block = 2048;
  const long n = long(ncell_), nblocks = (n + block - 1) / block;
  const std::size_t nd = ndir();
  const double* I = intensities();
#pragma omp for schedule(static)
  for (long b = 0; b < nblocks; ++b) {
    const std::size_t c0 = std::size_t(b * block), c1 = std::size_t(std::min(n, (b + 1) * block));
    for (std::size_t c = c0; c < c1; ++c) G_[c] = 0.0;
    for (std::size_t d = 0; d < nd; ++d) {
      const double w = quad()[d].w;
      const double* Id = I + d * ncell_;
      for (std::size_t c = c0; c < c1; ++c) G_[c] += w * Id[c];  // same order per cell as G_of_cell
    }
  }
}

void DomSweepOmp::fill_boundary_intensities() {
  // Flatten (side, entering direction) so that both threads get work.
  std::size_t total = 0;
  std::size_t start[n_sides + 1];
  for (int s = 0; s < n_sides; ++s) {
    start[s] = total;
    total += entering(s).size();
  }
  start[n_sides] = total;
#pragma omp for schedule(static)
  for (long k = 0; k < long(total); ++k) {
    int s = 0;
    while (std::size_t(k) >= start[s + 1]) ++s;
    fill_boundary(s, std::size_t(k) - start[s]);
  }
}

void DomSweepOmp::update_walls() {
  std::size_t total = 0;
  std::size_t start[n_sides + 1];
  for (int s = 0; s < n_sides; ++s) {
    start[s] = total;
    total += std::size_t(mesh().n(Mesh::side_axes(s)[1]));
  }
  start[n_sides] = total;
#pragma omp for schedule(static)
  for (long k = 0; k < long(total); ++k) {
    int s = 0;
    while (std::size_t(k) >= start[s + 1]) ++s;
    update_wall_row(s, int(std::size_t(k) - start[s]));
  }
}

}  // namespace granrad
