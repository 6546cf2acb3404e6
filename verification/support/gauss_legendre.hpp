#pragma once
// Gauss-Legendre nodes and weights on [-1, 1] (Newton on the Legendre recurrence), for exact
// references computed by quadrature in tests and studies.
#include <cmath>
#include <vector>

#include "reference/core/constants.hpp"

namespace granrad::testing {

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on the Legendre recurrence).
struct Gauss {
  std::vector<double> x, w;
};
inline Gauss gauss_legendre(int n) {
  Gauss g;
  g.x.resize(n);
  g.w.resize(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    g.x[i] = z;
    g.w[i] = 2.0 / ((1 - z * z) * dp * dp);
  }
  return g;
}
}  // namespace granrad::testing
