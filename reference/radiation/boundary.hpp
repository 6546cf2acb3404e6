#pragma once
// Radiation boundaries of the box, per boundary face: grey diffuse walls (Eqs. 19-21) with a
// temperature [K] and emissivity [-] per face (uniform, or patches), or symmetry planes
// (specular reflection).
#include <array>
#include <vector>

#include "reference/mesh/mesh.hpp"
#include "reference/scene/scene.hpp"

namespace granrad {

struct RadiationSide {
  BoundaryKind kind = BoundaryKind::wall;
  std::vector<double> T;    // [K] per face (walls)
  std::vector<double> eps;  // [-] per face (walls)
};

struct RadiationBoundaries {
  std::array<RadiationSide, n_sides> sides;
};

RadiationBoundaries make_radiation_boundaries(const Mesh& mesh, const std::array<BoundarySpec, 6>& spec);

}  // namespace granrad
