#pragma once
// Gas-particle convection, Eqs. 7-10 of the paper, for a gas state prescribed per cell.
//   Eq. 7: Q_conv = A_p htc (T_g - T_p), A_p = 4 pi R^2
//   Eq. 8: Nu = 2 + 0.6 Re^(1/2) Pr^(1/3)          (Ranz & Marshall 1952)
//   Eq. 9: htc = 0.5 Nu k_g / R                    (= Nu k_g / d)
//   Eq. 10: Nu <- (1 + 1.5 (1 - phi)) Nu           (Gnielinski's packed-bed factor f_a)
// Re = rho_g d |u_rel| / mu_g, Pr = c_p,g mu_g / k_g. Which velocity enters Re is not stated
// in the paper; granrad offers (convection.velocity):
//   "interstitial" (default): u_rel = u_s/phi - u_p, the gas velocity between the particles
//     relative to the particle. Gnielinski's correlation, from which Eq. 10 comes, is
//     written with Re_psi = u_s d/(psi nu), i.e. the interstitial velocity (VDI Heat Atlas,
//     chapter G9), so the factor of Eq. 10 is consistent with it.
//   "superficial": u_rel = u_s - u_p (the empty-tube velocity; smaller Re in a dense bed).
// Valid: laminar Re (the paper's flows), 0 < phi <= 1.
// Units: W, m, K, W/(m^2 K), m/s, Pa s, kg/m^3, J/(kg K).
#include <array>
#include <cmath>

namespace granrad::convection {

inline double reynolds(double rho_g, double d, double u_rel, double mu_g) { return rho_g * d * u_rel / mu_g; }
inline double prandtl(double cp_g, double mu_g, double k_g) { return cp_g * mu_g / k_g; }
// Eq. 8
inline double ranz_marshall_nu(double Re, double Pr) { return 2.0 + 0.6 * std::sqrt(Re) * std::cbrt(Pr); }
// Eq. 10
inline double packing_factor(double phi) { return 1.0 + 1.5 * (1.0 - phi); }
// Eq. 9
inline double htc(double Nu, double k_g, double R) { return 0.5 * Nu * k_g / R; }

// |u_rel| for the chosen reading; u_s superficial gas velocity, u_p particle velocity.
inline double slip(const std::array<double, 3>& u_s, const std::array<double, 3>& u_p, double phi, bool interstitial) {
  double s = 0;
  for (int a = 0; a < 3; ++a) {
    const double d = (interstitial ? u_s[a] / phi : u_s[a]) - u_p[a];
    s += d * d;
  }
  return std::sqrt(s);
}

}  // namespace granrad::convection
