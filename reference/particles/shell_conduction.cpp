#include "reference/particles/shell_conduction.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "reference/particles/shell_formulas.hpp"

namespace granrad {

ShellConduction::ShellConduction(const Material& material, int n_shell, TimeScheme scheme)
    : material_(material), n_shell_(n_shell),
      theta_(scheme == TimeScheme::crank_nicolson ? 0.5 : 1.0) {
  if (n_shell < 1) throw std::invalid_argument("ShellConduction: n_shell must be >= 1, got " + std::to_string(n_shell));
  if (!(material.density > 0) || !std::isfinite(material.density))
    throw std::invalid_argument("ShellConduction: particle density must be positive and finite");
  if (!(material.heat_capacity > 0) || !std::isfinite(material.heat_capacity))
    throw std::invalid_argument("ShellConduction: particle heat capacity must be positive and finite");
  if (material.conductivity.coeffs.empty())
    throw std::invalid_argument("ShellConduction: the conductivity polynomial needs at least one coefficient");
  for (double c : material.conductivity.coeffs)
    if (!std::isfinite(c)) throw std::invalid_argument("ShellConduction: conductivity coefficients must be finite");
  if (scheme != TimeScheme::backward_euler && scheme != TimeScheme::crank_nicolson)
    throw std::invalid_argument("ShellConduction: unknown time scheme");
  scratch_.assign(shell::scratch_size(n_shell_), 0.0);
}

void ShellConduction::check_step(double dt) const {
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument("ShellConduction::step: dt must be positive and finite");
}

void ShellConduction::step(double dt, std::size_t n, const double* R, const double* Q0, const double* H, double* T,
                           double* Qeff) {
  check_step(dt);
  const double rho_c = material_.density * material_.heat_capacity;
  const std::size_t ns = std::size_t(n_shell_);
  for (std::size_t p = 0; p < n; ++p)
    Qeff[p] = shell::step_particle(n_shell_, theta_, rho_c, material_.conductivity, dt, R[p], Q0[p], H[p],
                                   T + p * ns, scratch_.data());
}

double ShellConduction::enthalpy(double R, const double* T) const {
  const double dr = R / n_shell_;
  const double rho_c = material_.density * material_.heat_capacity;
  double h = 0.0;
  for (int i = 0; i < n_shell_; ++i) h += rho_c * shell::shell_volume(i, dr) * T[i];
  return h;
}

double ShellConduction::surface_temperature(double R, const double* T, double Qeff) const {
  const double dr = R / n_shell_;
  const double Tp = T[n_shell_ - 1];
  return Tp + Qeff / shell::surface_conductance(n_shell_, dr, material_.conductivity(Tp));
}

}  // namespace granrad
