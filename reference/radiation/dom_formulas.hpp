#pragma once
// The arithmetic of the Discrete Ordinates Method, once, for the reference solver and the
// kernels alike (kernels change loops and threading, never these formulas).
//
// Model: grey, non-scattering RTE of Eq. 14, s . grad(I) = -a I + E/(4 pi), in finite-volume
// form (Eq. 15, read per cell volume V):
//   sum over faces f of I_f (D . A_f) = (-a I_P + E/(4 pi)) w V,
// with D the direction's integrated vector and w its solid angle (quadrature.hpp). Step
// (first-order upwind) scheme: I_f is the cell's own I_P on its outflow faces and the upwind
// neighbour's (or the boundary's) intensity on its inflow faces. On a Cartesian cell the
// inflow and outflow faces of an axis have the same area, so with c_x = |D_x| A_x etc.
//   I_P = (c_x I_x,up + c_y I_y,up + c_z I_z,up + E w V/(4 pi)) / (c_x + c_y + c_z + a w V).
// Valid for any a >= 0, E >= 0; the result is non-negative, and the scheme is unconditionally
// stable (positive coefficients). Units: I [W/(m^2 sr)], a [1/m], E [W/m^3], A [m^2], V [m^3].
#include "reference/core/constants.hpp"

namespace granrad::dom {

// Eq. 15, step scheme.
inline double step_intensity(double cx, double cy, double cz, double Ix, double Iy, double Iz, double a, double E,
                             double w, double V) {
  return (cx * Ix + cy * Iy + cz * Iz + E * w * V / (4.0 * pi)) / (cx + cy + cz + a * w * V);
}

// Eq. 20: radiosity of a grey diffuse wall [W/m^2] from its incident flux q_in (Eq. 19).
inline double wall_q_out(double q_in, double eps, double T) {
  return (1.0 - eps) * q_in + eps * sigma_sb * T * T * T * T;
}

// Eq. 21: the isotropic intensity leaving a diffuse wall, I_0 = q_out / pi. `hemisphere` is
// the quadrature's sum of |D . n| over the directions entering the domain: pi exactly for the
// fvdom sets (bands split on the coordinate planes), and its discrete value for S_N sets, so
// that the wall always emits exactly q_out (energy-consistent; docs/model.md).
inline double wall_intensity(double q_out, double hemisphere) { return q_out / hemisphere; }

}  // namespace granrad::dom
