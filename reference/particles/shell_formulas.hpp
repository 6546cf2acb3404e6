#pragma once
// The arithmetic of the particle shell conduction (shell_conduction.hpp), once, for the
// reference and the kernels alike (kernels change loops and threading, never these formulas).
//
// Geometry in units of dr = R/N: node i at x_i = i + 1/2, interfaces at i and i + 1.
//   V_i = 4 pi/3 ((i+1)^3 - i^3) dr^3 = 4 pi/3 (3 i^2 + 3 i + 1) dr^3   (integer bracket: exact)
//   1/C_i = (1/r_i - 1/r_{i+1/2})/(4 pi k_i) + (1/r_{i+1/2} - 1/r_{i+1})/(4 pi k_{i+1})
//         = [g_i/k_i + h_i/k_{i+1}] / (4 pi dr),
//   g_i = 1/(i+1/2) - 1/(i+1) = 1/(2 (i+1/2)(i+1)),  h_i = 1/(i+1) - 1/(i+3/2) = 1/(2 (i+1)(i+3/2))
// (C_i couples node i and node i+1; the bracket differences are evaluated in closed form, which
// avoids the cancellation of 1/r_i - 1/r_{i+1/2} for large i, and the whole expression is put
// over one division, shell_conductance below). Divisions per shell: C_i, the Thomas pivot and the
// update (the hot loop is division-bound).
//
// Theta scheme (shell_conduction.hpp) written for the increment dT = T' - T, which is the same
// equation: with F_i(T) the net inflow of shell i (conduction + Q0 - H T_p for the outermost),
// linear in T, F_i(T') = F_i(T) + L_i(dT) with L_i the homogeneous part (conduction - H dT_p), so
//   (m_i/dt) dT_i - theta L_i(dT) = F_i(T),   m_i = rho c V_i.
// Tridiagonal, symmetric: diagonal b_i = m_i/dt + theta (C_{i-1} + C_i) [+ theta H, outermost],
// off-diagonal e_i = -theta C_i between i and i+1; strictly diagonally dominant for dt > 0, so
// the Thomas algorithm needs no pivoting (the increment form keeps its round-off relative to
// dT rather than to T).
// Q_eff = Q0 - H (T_p + theta dT_p) = Q0 - H (theta T_p' + (1 - theta) T_p).
// Conservative update: from the solved dT, the step's flux through each interface,
//   f_i = C_i [(T_{i+1} - T_i) + theta (dT_{i+1} - dT_i)]   (from shell i+1 into shell i),
// is computed once and applied with opposite signs to both shells, and Q_eff to the outermost:
//   T_i' = T_i + dt (f_i - f_{i-1} [+ Q_eff for i = N-1]) / m_i.
// This is T + dT up to the solver's residual (dt r_i/m_i, far below the discretisation error),
// but the sum over shells telescopes, so sum_i m_i (T_i' - T_i) = dt Q_eff holds to the rounding
// of the update itself, independently of the Thomas solve's residual, which would otherwise
// enter the balance amplified by the cell Fourier number alpha dt/dr^2 (up to ~1e5 for a
// graphite pebble at dt = 5 s). The price: the temperatures, rather than the balance, now carry
// that amplified rounding, ~ eps T alpha dt/dr^2 near steady state (8e-8 K at alpha dt/dr^2 =
// 1.6e6; ~2e-12 K for a 3 cm graphite pebble, N = 40, at the paper's dt = 0.05 s; shell_test.cpp).
#include <cstddef>

#include "reference/core/constants.hpp"
#include "reference/particles/material.hpp"

namespace granrad::shell {

// Number of scratch doubles step_particle needs for n shells.
inline constexpr std::size_t scratch_size(int n) { return 4 * std::size_t(n); }

// Volume of shell i [m^3] with thickness dr [m].
inline double shell_volume(int i, double dr) {
  const double j = i;
  return 4.0 * pi / 3.0 * (3.0 * j * j + 3.0 * j + 1.0) * dr * dr * dr;
}

// Conductance between nodes i and i+1 [W/K] (exact steady spherical shell, split at the
// interface (i+1) dr), k_i, k_ip1 the conductivities of the two shells [W/(m K)]. With x, y, z
// = i + 1/2, i + 1, i + 3/2: g/k_i + h/k_ip1 = (z k_ip1 + x k_i)/(2 x y z k_i k_ip1), so
//   C_i = 8 pi dr x y z k_i k_ip1 / (z k_ip1 + x k_i)   (one division).
inline double shell_conductance(int i, double dr, double k_i, double k_ip1) {
  const double x = i + 0.5, y = i + 1.0, z = i + 1.5;
  return 8.0 * pi * dr * (x * y * z) * (k_i * k_ip1) / (z * k_ip1 + x * k_i);
}

// Half-shell conductance from the outermost node r_{N-1} to the surface R [W/K]:
// C_s = 4 pi k / (1/r_{N-1} - 1/R) = 4 pi k dr / (1/(N - 1/2) - 1/N) = 8 pi k dr (N - 1/2) N.
inline double surface_conductance(int n, double dr, double k_outer) {
  const double x = n - 0.5, y = n;
  return 8.0 * pi * dr * (x * y) * k_outer;
}

// Advance one particle by dt: T (n temperatures, 0 = centre) is overwritten by T'. rho_c [J/(m^3 K)],
// k the conductivity (evaluated at the start-of-step temperatures, lagged), theta in (0, 1], R [m],
// Q0 [W], H [W/K] >= 0, dt [s] > 0. scratch: scratch_size(n) doubles (contents irrelevant).
// Returns Q_eff [W].
inline double step_particle(int n, double theta, double rho_c, const Conductivity& k, double dt, double R, double Q0,
                            double H, double* T, double* scratch) {
  const double dr = R / n;
  const double c_dt = rho_c / dt;  // m_i/dt = c_dt V_i
  double* C = scratch;          // C[i], i = 0..n-2: conductance between i and i+1, then the flux f_i
  double* b = scratch + n;      // diagonal
  double* d = scratch + 2 * n;  // right-hand side F_i(T), then d'_i, then dT_i
  double* c = scratch + 3 * n;  // c'_i = e_i / w_i
  // Conductances from the lagged k(T).
  double k_i = k(T[0]);
  for (int i = 0; i + 1 < n; ++i) {
    const double k_next = k(T[i + 1]);
    C[i] = shell_conductance(i, dr, k_i, k_next);
    k_i = k_next;
  }
  // Assemble: b_i, F_i(T).
  for (int i = 0; i < n; ++i) {
    double diag = c_dt * shell_volume(i, dr);
    double F = 0.0;
    if (i > 0) {
      diag += theta * C[i - 1];
      F += C[i - 1] * (T[i - 1] - T[i]);
    }
    if (i + 1 < n) {
      diag += theta * C[i];
      F += C[i] * (T[i + 1] - T[i]);
    } else {
      diag += theta * H;
      F += Q0 - H * T[i];
    }
    b[i] = diag;
    d[i] = F;
  }
  // Thomas forward elimination, e_i = -theta C_i.
  for (int i = 0; i < n; ++i) {
    double w = b[i];
    double rhs = d[i];
    if (i > 0) {
      const double e = -theta * C[i - 1];
      w -= e * c[i - 1];
      rhs -= e * d[i - 1];
    }
    const double inv_w = 1.0 / w;
    d[i] = rhs * inv_w;
    if (i + 1 < n) c[i] = -theta * C[i] * inv_w;
  }
  // Back substitution: d becomes dT.
  for (int i = n - 2; i >= 0; --i) d[i] -= c[i] * d[i + 1];
  // Conservative update: each interface flux of the step, f_i = theta F(T') + (1 - theta) F(T)
  // from shell i+1 into shell i, is evaluated once (over C_i) and applied to both shells.
  for (int i = 0; i + 1 < n; ++i) C[i] *= (T[i + 1] - T[i]) + theta * (d[i + 1] - d[i]);
  const double Qeff = Q0 - H * (T[n - 1] + theta * d[n - 1]);
  for (int i = 0; i < n; ++i) {
    double net = (i + 1 < n) ? C[i] : Qeff;
    if (i > 0) net -= C[i - 1];
    T[i] += net / (c_dt * shell_volume(i, dr));
  }
  return Qeff;
}

}  // namespace granrad::shell
