#include "kernels/particles/shell_conduction_omp.hpp"

#include <omp.h>

#include "reference/particles/shell_formulas.hpp"

namespace granrad {

ShellConductionOmp::ShellConductionOmp(const Material& material, int n_shell, TimeScheme scheme)
    : ShellConduction(material, n_shell, scheme), stride_((shell::scratch_size(n_shell) + 7) / 8 * 8 + 8) {
  reserve_threads(omp_get_max_threads());
}

void ShellConductionOmp::reserve_threads(int threads) {
  const std::size_t need = std::size_t(threads) * stride_;
  if (thread_scratch_.size() < need) thread_scratch_.assign(need, 0.0);
}

void ShellConductionOmp::step(double dt, std::size_t n, const double* R, const double* Q0, const double* H,
                              double* T, double* Qeff) {
  check_step(dt);
  reserve_threads(omp_get_max_threads());
  const double rho_c = material_.density * material_.heat_capacity;
  const double theta = theta_;
  const int ns = n_shell_;
  const Conductivity& k = material_.conductivity;
  double* const scratch = thread_scratch_.data();
  const std::size_t stride = stride_;
  const long np = long(n);
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    double* s = scratch + std::size_t(omp_get_thread_num()) * stride;
    Qeff[p] = shell::step_particle(ns, theta, rho_c, k, dt, R[p], Q0[p], H[p], T + std::size_t(p) * std::size_t(ns), s);
  }
}

}  // namespace granrad
