#include "reference/radiation/boundary.hpp"

namespace granrad {

RadiationBoundaries make_radiation_boundaries(const Mesh& mesh, const std::array<BoundarySpec, 6>& spec) {
  RadiationBoundaries b;
  for (int side = 0; side < n_sides; ++side) {
    auto& s = b.sides[side];
    const auto& in = spec[side];
    s.kind = in.kind;
    if (in.kind != BoundaryKind::wall) continue;
    const auto ab = Mesh::side_axes(side);
    const std::size_t nf = mesh.side_faces(side);
    s.T.assign(nf, in.temperature);
    s.eps.assign(nf, in.emissivity);
    for (int ib = 0; ib < mesh.n(ab[1]); ++ib)
      for (int ia = 0; ia < mesh.n(ab[0]); ++ia) {
        std::array<double, 3> c{};
        c[side_axis(side)] = side_is_max(side) ? mesh.hi(side_axis(side)) : mesh.lo(side_axis(side));
        c[ab[0]] = mesh.centre(ab[0], ia);
        c[ab[1]] = mesh.centre(ab[1], ib);
        // A profile is sampled at the face centre (the face's mean to second order).
        if (in.profile_axis >= 0) s.T[ia + std::size_t(mesh.n(ab[0])) * ib] = in.temperature_at(c[in.profile_axis]);
        for (const auto& p : in.patches)
          if (p.box.contains(c)) {
            s.T[ia + std::size_t(mesh.n(ab[0])) * ib] = p.temperature;
            s.eps[ia + std::size_t(mesh.n(ab[0])) * ib] = p.emissivity;
          }
      }
  }
  return b;
}

}  // namespace granrad
