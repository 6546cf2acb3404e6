#include "reference/mesh/mesh.hpp"

#include <cmath>
#include <stdexcept>

namespace granrad {

const char* side_name(int side) {
  static const char* names[n_sides] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  return names[side];
}

Mesh::Mesh(std::array<std::vector<double>, 3> faces) : faces_(std::move(faces)) {
  for (int a = 0; a < 3; ++a) {
    if (faces_[a].size() < 2) throw std::invalid_argument("Mesh: an axis needs at least one cell");
    for (std::size_t i = 1; i < faces_[a].size(); ++i)
      if (!(faces_[a][i] > faces_[a][i - 1]))
        throw std::invalid_argument("Mesh: face coordinates must increase strictly");
    n_[a] = int(faces_[a].size()) - 1;
  }
}

std::array<int, 2> Mesh::side_axes(int side) {
  switch (side_axis(side)) {
    case 0: return {1, 2};
    case 1: return {0, 2};
    default: return {0, 1};
  }
}

std::size_t Mesh::side_faces(int side) const {
  auto ab = side_axes(side);
  return std::size_t(n_[ab[0]]) * n_[ab[1]];
}

double Mesh::face_area(int side, int ia, int ib) const {
  auto ab = side_axes(side);
  return width(ab[0], ia) * width(ab[1], ib);
}

double Mesh::side_area(int side) const {
  auto ab = side_axes(side);
  return (hi(ab[0]) - lo(ab[0])) * (hi(ab[1]) - lo(ab[1]));
}

std::size_t Mesh::boundary_cell(int side, int ia, int ib) const {
  const int axis = side_axis(side);
  const int edge = side_is_max(side) ? n_[axis] - 1 : 0;
  switch (axis) {
    case 0: return index(edge, ia, ib);
    case 1: return index(ia, edge, ib);
    default: return index(ia, ib, edge);
  }
}

std::vector<double> uniform_faces(double lo, double hi, int cells) {
  std::vector<double> f(std::size_t(cells) + 1);
  for (int i = 0; i <= cells; ++i) f[i] = lo + (hi - lo) * double(i) / double(cells);
  f.back() = hi;  // exact end point
  return f;
}

std::vector<double> graded_faces(double lo, const std::vector<AxisSegment>& segments) {
  std::vector<double> f{lo};
  double start = lo;
  for (const auto& s : segments) {
    // Widths w_m = w_0 r^m, r = grading^(1/(n-1)), sum = length.
    const int n = s.cells;
    const double r = n > 1 ? std::pow(s.grading, 1.0 / double(n - 1)) : 1.0;
    double total = 0.0, w = 1.0;
    for (int m = 0; m < n; ++m) { total += w; w *= r; }
    double x = start;
    w = s.length / total;
    for (int m = 0; m < n - 1; ++m) { x += w; f.push_back(x); w *= r; }
    start += s.length;
    f.push_back(start);  // segment ends exactly where it should
  }
  return f;
}

}  // namespace granrad
