#pragma once
// Structured Cartesian mesh of a box: per-axis face coordinates (uniform or graded).
// Cells are indexed (i, j, k) along (x, y, z) and stored with i fastest:
//   cell = i + nx * (j + ny * k).
// Boundary sides are numbered side = 2 * axis + (0 for the min face, 1 for the max face):
//   0 xmin, 1 xmax, 2 ymin, 3 ymax, 4 zmin, 5 zmax.
// A boundary face on a side is indexed by the two other axes (a < b): face = ia + na * ib.
// Units: metres.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace granrad {

inline constexpr int n_sides = 6;
const char* side_name(int side);  // "xmin", ...
inline int side_axis(int side) { return side / 2; }
inline bool side_is_max(int side) { return side % 2 == 1; }

class Mesh {
 public:
  Mesh() = default;
  // faces[axis]: strictly increasing face coordinates [m], at least two per axis.
  explicit Mesh(std::array<std::vector<double>, 3> faces);

  int n(int axis) const { return n_[axis]; }
  std::size_t cells() const { return std::size_t(n_[0]) * n_[1] * n_[2]; }
  std::size_t index(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(n_[0]) * (std::size_t(j) + std::size_t(n_[1]) * k);
  }
  const std::vector<double>& faces(int axis) const { return faces_[axis]; }
  double lo(int axis) const { return faces_[axis].front(); }  // [m]
  double hi(int axis) const { return faces_[axis].back(); }   // [m]
  double width(int axis, int i) const { return faces_[axis][i + 1] - faces_[axis][i]; }  // [m]
  double centre(int axis, int i) const { return 0.5 * (faces_[axis][i] + faces_[axis][i + 1]); }
  double volume(int i, int j, int k) const { return width(0, i) * width(1, j) * width(2, k); }  // [m^3]

  // The two axes spanning a side (a < b) and its face count.
  static std::array<int, 2> side_axes(int side);
  std::size_t side_faces(int side) const;
  // Area [m^2] of the face (ia, ib) on a side, and the side's total area.
  double face_area(int side, int ia, int ib) const;
  double side_area(int side) const;
  // The cell adjacent to boundary face (ia, ib) of a side.
  std::size_t boundary_cell(int side, int ia, int ib) const;

 private:
  std::array<std::vector<double>, 3> faces_;
  std::array<int, 3> n_{0, 0, 0};
};

// Face coordinates for the scene's axis descriptions.
std::vector<double> uniform_faces(double lo, double hi, int cells);
// One segment of a graded axis: `cells` cells over `length`, the last cell `grading` times
// the first (geometric progression, blockMesh convention; grading = 1 is uniform).
struct AxisSegment {
  double length;  // [m]
  int cells;
  double grading;  // [-] last/first cell width
};
std::vector<double> graded_faces(double lo, const std::vector<AxisSegment>& segments);

}  // namespace granrad
