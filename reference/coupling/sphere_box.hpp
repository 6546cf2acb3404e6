#pragma once
// Exact overlap volume of a sphere with axis-aligned boxes and mesh cells (issue 3, item 4):
// the cell porosity phi = 1 - (particle volume in the cell) / V_cell, and the weights with
// which a particle's absorption and emission (Eqs. 16-17) are shared among the cells it
// touches, and with which G is interpolated back to it (Eq. 18).
//
// Method: F(a, b, c) = volume of the sphere (centred at 0) inside the octant-like region
// {x <= a, y <= b, z <= c}; a box's overlap is the inclusion-exclusion sum of F over its 8
// corners. Summed over the cells of a mesh the corner terms telescope, so the cell overlaps
// of a sphere inside the mesh add up to 4/3 pi R^3 to round-off, however F is evaluated.
// Units: m, m^3.
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "reference/mesh/mesh.hpp"
#include "reference/scene/scene.hpp"

namespace granrad {

// Volume of {|x| <= R} ∩ {x_1 <= a, x_2 <= b, x_3 <= c} [m^3]; symmetric in (a, b, c).
double sphere_octant_volume(double R, double a, double b, double c);

// Volume of the sphere (centre, R) inside the box [m^3].
double sphere_box_volume(const std::array<double, 3>& centre, double R, const Box& box);

// The cells the sphere overlaps, with overlap volumes [m^3] (> 0), appended to `out`
// (cleared first). Only cells intersecting the sphere's bounding box are visited.
void sphere_cell_overlaps(const Mesh& mesh, const std::array<double, 3>& centre, double R,
                          std::vector<std::pair<std::size_t, double>>& out);

}  // namespace granrad
