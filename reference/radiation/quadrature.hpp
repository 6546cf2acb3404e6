#pragma once
// Angular quadratures for the Discrete Ordinates Method (Eq. 11: G = sum_i I_i w_i).
//
// Each direction carries its unit vector s, its solid-angle weight w [sr] and the vector
// D = integral of s over the direction's solid angle [sr], which multiplies the face area
// vectors in the finite-volume form (Eq. 15) and in the wall fluxes (Eq. 19):
// - fvdom: OpenFOAM's fvDOM family: the sphere split into n_theta polar bands over [0, pi]
//   and 4 n_phi azimuthal bands over [0, 2 pi]; s at the band centres, w the exact band
//   solid angle 2 sin(theta) sin(dtheta/2) dphi, D the exact band integral of s ("dAve" in
//   OpenFOAM's radiativeIntensityRay). The polar axis can be x, y or z (OpenFOAM: z). The
//   paper uses n_theta = 4, n_phi = 3: 48 directions.
// - levelsymmetric: S_N sets (N = 2, 4, 6, 8), mu_1 from Lewis & Miller, Computational
//   Methods of Neutron Transport (1984), Table 4-1; the level-weights solved here from the
//   even moment conditions sum w mu^(2k) = 4 pi/(2k + 1) per axis, which reproduces that
//   table. D = w s.
// All sets are symmetric under reflection in each coordinate plane; mirror(d, axis) gives the
// reflected direction (for symmetry boundaries).
#include <array>
#include <string>
#include <vector>

namespace granrad {

struct Direction {
  std::array<double, 3> s;  // unit vector [-]
  double w;                 // solid angle [sr]
  std::array<double, 3> D;  // integral of s over the solid angle [sr]
};

class Quadrature {
 public:
  static Quadrature fvdom(int n_theta, int n_phi, int polar_axis);
  static Quadrature level_symmetric(int order);

  const std::string& name() const { return name_; }
  std::size_t size() const { return dirs_.size(); }
  const Direction& operator[](std::size_t d) const { return dirs_[d]; }
  const std::vector<Direction>& directions() const { return dirs_; }
  // Index of the direction reflected in the plane normal to `axis`.
  std::size_t mirror(std::size_t d, int axis) const { return mirror_[axis][d]; }

 private:
  void build_mirrors();
  std::string name_;
  std::vector<Direction> dirs_;
  std::array<std::vector<std::size_t>, 3> mirror_;
};

}  // namespace granrad
