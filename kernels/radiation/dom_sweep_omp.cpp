#include "kernels/radiation/dom_sweep_omp.hpp"

#include <omp.h>

namespace granrad {

std::string DomSweepOmp::description() const {
  return DomSweep::description() + ", openmp (" + std::to_string(omp_get_max_threads()) + " threads)";
}

void DomSweepOmp::sweep_all(const double* a, const double* E) {
  const long n = long(ndir());
#pragma omp parallel for schedule(static)
  for (long d = 0; d < n; ++d) sweep_direction(std::size_t(d), a, E);
}

void DomSweepOmp::accumulate_G() {
  const long n = long(ncell_);
#pragma omp parallel for schedule(static)
  for (long c = 0; c < n; ++c) G_[c] = G_of_cell(std::size_t(c));
}

}  // namespace granrad
