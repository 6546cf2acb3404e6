#include "reference/radiation/quadrature.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reference/core/constants.hpp"

namespace granrad {

Quadrature Quadrature::fvdom(int n_theta, int n_phi, int polar_axis) {
  if (n_theta < 2 || n_theta % 2 || n_phi < 1 || polar_axis < 0 || polar_axis > 2)
    throw std::invalid_argument("fvdom quadrature: need even n_theta >= 2, n_phi >= 1, axis 0..2");
  Quadrature q;
  q.name_ = "fvdom " + std::to_string(n_theta) + "x" + std::to_string(n_phi) + " (" +
            std::to_string(4 * n_theta * n_phi) + " directions, polar axis " + "xyz"[polar_axis] + ")";
  const double dtheta = pi / n_theta;
  const double dphi = pi / (2.0 * n_phi);
  // Local frame (e1, e2, e3) with e3 the polar axis, cyclic so that it stays right-handed.
  const int e3 = polar_axis, e1 = (polar_axis + 1) % 3, e2 = (polar_axis + 2) % 3;
  for (int it = 0; it < n_theta; ++it) {
    const double theta = (it + 0.5) * dtheta;
    for (int ip = 0; ip < 4 * n_phi; ++ip) {
      const double phi = (ip + 0.5) * dphi;
      Direction d;
      d.w = 2.0 * std::sin(theta) * std::sin(0.5 * dtheta) * dphi;
      // Band integrals of s: int sin^2(t) dt over the band = (dtheta - cos(2 theta) sin(dtheta))/2,
      // int sin(t) cos(t) dt = sin(2 theta) sin(dtheta)/2, int cos(p) dp = 2 cos(phi) sin(dphi/2).
      const double st = 0.5 * (dtheta - std::cos(2.0 * theta) * std::sin(dtheta));
      const double ct = 0.5 * std::sin(2.0 * theta) * std::sin(dtheta);
      const double sp = 2.0 * std::sin(phi) * std::sin(0.5 * dphi);
      const double cp = 2.0 * std::cos(phi) * std::sin(0.5 * dphi);
      d.s[e1] = std::sin(theta) * std::cos(phi);
      d.s[e2] = std::sin(theta) * std::sin(phi);
      d.s[e3] = std::cos(theta);
      d.D[e1] = st * cp;
      d.D[e2] = st * sp;
      d.D[e3] = ct * dphi;
      q.dirs_.push_back(d);
    }
  }
  q.build_mirrors();
  return q;
}

Quadrature Quadrature::level_symmetric(int order) {
  // mu_1 of Lewis & Miller (1984), Table 4-1.
  double mu1;
  switch (order) {
    case 2: mu1 = 1.0 / std::sqrt(3.0); break;
    case 4: mu1 = 0.3500212; break;
    case 6: mu1 = 0.2666355; break;
    case 8: mu1 = 0.2182179; break;
    default: throw std::invalid_argument("level-symmetric order must be 2, 4, 6 or 8");
  }
  Quadrature q;
  const int n = order / 2;  // cosines per axis and hemisphere
  q.name_ = "level-symmetric S" + std::to_string(order) + " (" + std::to_string(order * (order + 2)) + " directions)";
  // mu_i^2 = mu_1^2 + (i - 1) * 2 (1 - 3 mu_1^2)/(N - 2): every point (mu_i, mu_j, mu_k) with
  // i + j + k = n + 2 (1-based) is a unit vector.
  std::vector<double> mu(n);
  const double delta = order > 2 ? 2.0 * (1.0 - 3.0 * mu1 * mu1) / (order - 2) : 0.0;
  for (int i = 0; i < n; ++i) mu[i] = std::sqrt(mu1 * mu1 + i * delta);
  // Points of one octant and their weight classes (the sorted index triple).
  struct Point { int i, j, k, cls; };
  std::vector<Point> pts;
  std::vector<std::array<int, 3>> classes;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int k = n - 1 - i - j;
      if (k < 0) continue;
      std::array<int, 3> c{i, j, k};
      std::sort(c.begin(), c.end());
      int cls = -1;
      for (std::size_t m = 0; m < classes.size(); ++m)
        if (classes[m] == c) cls = int(m);
      if (cls < 0) { classes.push_back(c); cls = int(classes.size()) - 1; }
      pts.push_back({i, j, k, cls});
    }
  // Octant weights (normalised to 1): sum w = 1 and sum w mu_x^(2m) = 1/(2m + 1) for
  // m = 2, 3, ... (m = 1 holds by symmetry): one condition per class.
  const int nc = int(classes.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nc, nc);
  Eigen::VectorXd b(nc);
  for (int row = 0; row < nc; ++row) {
    const int p = row == 0 ? 0 : 2 * (row + 1);
    b(row) = 1.0 / (p + 1);
    for (const auto& pt : pts) A(row, pt.cls) += std::pow(mu[pt.i], p);
  }
  const Eigen::VectorXd wc = A.fullPivLu().solve(b);
  for (int sx : {1, -1})
    for (int sy : {1, -1})
      for (int sz : {1, -1})
        for (const auto& pt : pts) {
          Direction d;
          d.s = {sx * mu[pt.i], sy * mu[pt.j], sz * mu[pt.k]};
          d.w = wc(pt.cls) * (4.0 * pi / 8.0);
          d.D = {d.w * d.s[0], d.w * d.s[1], d.w * d.s[2]};
          q.dirs_.push_back(d);
        }
  q.build_mirrors();
  return q;
}

void Quadrature::build_mirrors() {
  for (int axis = 0; axis < 3; ++axis) {
    mirror_[axis].assign(dirs_.size(), dirs_.size());
    for (std::size_t d = 0; d < dirs_.size(); ++d) {
      auto t = dirs_[d].s;
      t[axis] = -t[axis];
      for (std::size_t e = 0; e < dirs_.size(); ++e) {
        const auto& u = dirs_[e].s;
        if (std::abs(u[0] - t[0]) + std::abs(u[1] - t[1]) + std::abs(u[2] - t[2]) < 1e-12) mirror_[axis][d] = e;
      }
      if (mirror_[axis][d] == dirs_.size())
        throw std::logic_error("quadrature " + name_ + " is not symmetric in a coordinate plane");
    }
  }
}

}  // namespace granrad
