// The geometry tables of a scene: [domain], [mesh], [boundaries], [medium] (scene_tables.hpp).
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "reference/core/format.hpp"
#include "reference/mesh/mesh.hpp"
#include "reference/scene/limits.hpp"
#include "reference/scene/scene_tables.hpp"

namespace granrad::scene_tables {

namespace {

// Generated faces must increase strictly: a cell count too large for the extent, or an extreme
// grading, can leave cells of zero width after round-off.
std::vector<double> require_increasing(const TomlTable& t, const std::string& key, std::vector<double> f) {
  for (std::size_t i = 1; i < f.size(); ++i)
    if (!(f[i] > f[i - 1]))
      t.fail(key, "face coordinates must increase strictly, but cell " + std::to_string(i - 1) +
                      " has zero width after round-off (too many cells or too extreme a grading)");
  return f;
}

// Sizes a 2-core, 24 GiB machine can hold (limits.hpp): the DOM stores 8 bytes per cell and
// direction (48 directions: 384 bytes per cell).
using limits::max_axis_cells;

int axis_cells(const TomlTable& t, const std::string& key, int n) {
  require_at_least(t, key, n, 1);
  if (n > max_axis_cells) t.fail(key, "at most " + std::to_string(max_axis_cells) + " cells per axis, got " + std::to_string(n));
  return n;
}

// One axis table [mesh.x] of the mesh: uniform cells, explicit faces, or graded segments.
std::vector<double> read_axis(const TomlTable& ax, double lo, double hi) {
  const int given = int(ax.has("cells")) + int(ax.has("faces")) + int(ax.has("segments"));
  if (given != 1) ax.fail("", "give exactly one of 'cells', 'faces' or 'segments'");
  const double slack = 1e-12 * (hi - lo);
  if (ax.has("cells"))
    return require_increasing(ax, "cells", uniform_faces(lo, hi, axis_cells(ax, "cells", ax.get_int("cells"))));
  if (ax.has("faces")) {
    auto f = ax.get_doubles("faces");
    if (f.size() > std::size_t(max_axis_cells) + 1)
      ax.fail("faces",
              "at most " + std::to_string(max_axis_cells) + " cells per axis, got " + std::to_string(f.size() - 1));
    if (f.size() < 2) ax.fail("faces", "needs at least two face coordinates");
    for (std::size_t i = 1; i < f.size(); ++i)
      if (!(f[i] > f[i - 1])) ax.fail("faces", "coordinates must increase strictly (element " + std::to_string(i) + ")");
    if (std::abs(f.front() - lo) > slack || std::abs(f.back() - hi) > slack)
      ax.fail("faces", "must start at the domain's min (" + show(lo) + ") and end at its max (" + show(hi) + ")");
    f.front() = lo;
    f.back() = hi;
    return f;
  }
  std::vector<AxisSegment> segs;
  double total = 0;
  long long cells = 0;
  for (const auto& s : ax.get_tables("segments")) {
    AxisSegment g{require_positive(s, "length", s.get_double("length")), axis_cells(s, "cells", s.get_int("cells")),
                  s.get_double("grading", 1.0)};
    // Any positive grading: an extreme one is caught by require_increasing below.
    if (!(g.grading > 0)) s.fail("grading", "must be positive, got " + show(g.grading));
    s.finish();
    total += g.length;
    // The axis' limit holds for the sum of its segments, checked before any face is made.
    cells += g.cells;
    if (cells > max_axis_cells)
      ax.fail("segments", "at most " + std::to_string(max_axis_cells) + " cells per axis, the segments have " +
                              std::to_string(cells) + " after segment " + std::to_string(segs.size()));
    segs.push_back(g);
  }
  if (segs.empty()) ax.fail("segments", "needs at least one segment");
  if (std::abs(total - (hi - lo)) > 1e-9 * (hi - lo))
    ax.fail("segments", "lengths add up to " + show(total) + " m, the domain is " + show(hi - lo) + " m");
  auto f = graded_faces(lo, segs);
  f.back() = hi;
  return require_increasing(ax, "segments", std::move(f));
}

// One side of [boundaries]: a symmetry plane, or a wall with its temperature (uniform or a
// profile), emissivity, optional patches and optional contact conductivity.
BoundarySpec read_boundary(const TomlTable& t, int side, const Box& domain) {
  BoundarySpec b;
  const std::string type = t.get_string("type");
  require_choice(t, "type", type, {"wall", "symmetry"});
  if (type == "symmetry") {
    b.kind = BoundaryKind::symmetry;
    t.finish();
    return b;
  }
  b.kind = BoundaryKind::wall;
  if (!t.has("temperature") && !t.has("temperature_profile"))
    t.fail("temperature", "missing (required): give 'temperature' [K] or a 'temperature_profile'");
  if (t.has("temperature") && t.has("temperature_profile"))
    t.fail("temperature_profile", "give only one of 'temperature' and 'temperature_profile'");
  if (t.has("temperature")) {
    b.temperature = require_temperature(t, "temperature", t.get_double("temperature"), true);
  } else {
    auto pr = t.get_table("temperature_profile");
    const std::string ax = pr.get_string("axis");
    require_choice(pr, "axis", ax, {"x", "y", "z"});
    b.profile_axis = ax == "x" ? 0 : ax == "y" ? 1 : 2;
    if (b.profile_axis == side_axis(side))
      pr.fail("axis", "must lie in the wall's plane (the wall is normal to " + ax + ")");
    b.profile = pr.get_doubles("coefficients");
    if (b.profile.empty() || b.profile.size() > 8) pr.fail("coefficients", "needs 1 to 8 coefficients c0, c1, ...");
    for (std::size_t i = 0; i < b.profile.size(); ++i)
      if (std::abs(b.profile[i]) > limits::max_magnitude)
        pr.fail("coefficients[" + std::to_string(i) + "]",
                "magnitude at most " + show(limits::max_magnitude) + ", got " + show(b.profile[i]));
    pr.finish();
    // The profile must stay positive over the wall (checked at 65 points, ends included).
    const double lo = domain.lo[b.profile_axis], hi = domain.hi[b.profile_axis];
    for (int k = 0; k <= 64; ++k) {
      const double x = lo + (hi - lo) * k / 64.0;
      if (!(b.temperature_at(x) > 0))
        t.fail("temperature_profile", "T(" + show(x) + ") = " + show(b.temperature_at(x)) + " K is not positive");
      if (!(b.temperature_at(x) <= limits::max_temperature))
        t.fail("temperature_profile", "T(" + show(x) + ") = " + show(b.temperature_at(x)) + " K exceeds " +
                                          show(limits::max_temperature) + " K");
    }
  }
  b.emissivity = require_emissivity(t, "emissivity", t.get_double("emissivity"));
  if (t.has("contact_conductivity")) {
    b.has_contact_conductivity = true;
    b.contact_conductivity = read_conductivity(t, "contact_conductivity");
  }
  if (t.has("patch")) {
    for (const auto& p : t.get_tables("patch")) {
      WallPatch w{read_box(p, domain), require_temperature(p, "temperature", p.get_double("temperature"), true),
                  require_emissivity(p, "emissivity", p.get_double("emissivity", b.emissivity))};
      // A patch is a rectangle on its wall: flat along the wall's axis, at the wall.
      const int a = side_axis(side);
      w.box.lo[a] = domain.lo[a];
      w.box.hi[a] = domain.hi[a];
      p.finish();
      b.patches.push_back(w);
    }
  }
  t.finish();
  return b;
}

}  // namespace

Box read_box(const TomlTable& t, const Box& domain) {
  Box b{t.get_vec3("min"), t.get_vec3("max")};
  for (int a = 0; a < 3; ++a) {
    const double slack = 1e-12 * (domain.hi[a] - domain.lo[a]);
    if (!(b.hi[a] > b.lo[a]))
      t.fail("max", std::string("must exceed min along ") + axis_names[a] + " (" + show(b.lo[a]) +
                        " >= " + show(b.hi[a]) + ")");
    if (b.lo[a] < domain.lo[a] - slack || b.hi[a] > domain.hi[a] + slack)
      t.fail("", std::string("region [") + show(b.lo[a]) + ", " + show(b.hi[a]) + "] along " + axis_names[a] +
                     " lies outside the domain [" + show(domain.lo[a]) + ", " + show(domain.hi[a]) + "]");
  }
  return b;
}

Conductivity read_conductivity(const TomlTable& t, const std::string& key) {
  Conductivity k;
  if (t.is_array(key)) {
    k.coeffs = t.get_doubles(key);
    if (k.coeffs.empty() || k.coeffs.size() > 8)
      t.fail(key, "a polynomial k(T) = c0 + c1 T + ... needs 1 to 8 coefficients");
  } else {
    k.coeffs = {require_positive(t, key, t.get_double(key))};
  }
  for (std::size_t i = 0; i < k.coeffs.size(); ++i)
    if (std::abs(k.coeffs[i]) > limits::max_magnitude)
      t.fail(key, "coefficient " + std::to_string(i) + ": magnitude at most " + show(limits::max_magnitude) + ", got " +
                      show(k.coeffs[i]));
  return k;
}

void read_domain(const TomlTable& top, Scene& s) {
  auto d = top.get_table("domain");
  s.domain.lo = d.get_vec3("min");
  s.domain.hi = d.get_vec3("max");
  for (int a = 0; a < 3; ++a) {
    require_coordinate(d, "min[" + std::to_string(a) + "]", s.domain.lo[a]);
    require_coordinate(d, "max[" + std::to_string(a) + "]", s.domain.hi[a]);
    if (!(s.domain.hi[a] > s.domain.lo[a]))
      d.fail("max", std::string("must exceed min along ") + axis_names[a]);
    // Cell volumes and areas are products of widths: a 1e-200 m box underflows them to 0.
    if (!(s.domain.hi[a] - s.domain.lo[a] >= limits::min_length))
      d.fail("max", std::string("the extent along ") + axis_names[a] + " is " + show(s.domain.hi[a] - s.domain.lo[a]) +
                        " m; at least " + show(limits::min_length) + " m");
  }
  d.finish();
}

// Per axis: a [mesh.x] table, or the axis' count of mesh.cells = [nx, ny, nz] (uniform).
void read_mesh(const TomlTable& top, Scene& s) {
  auto m = top.get_table("mesh");
  std::array<int, 3> cells{0, 0, 0};
  bool all_axes = true;
  for (int a = 0; a < 3; ++a) all_axes = all_axes && m.has(axis_names[a]);
  if (m.has("cells") && !all_axes) {
    auto c = m.get_ints("cells");
    if (c.size() != 3) m.fail("cells", "must be [nx, ny, nz]");
    for (int a = 0; a < 3; ++a) cells[a] = axis_cells(m, "cells", c[a]);
  }
  for (int a = 0; a < 3; ++a) {
    if (m.has(axis_names[a])) {
      auto ax = m.get_table(axis_names[a]);
      s.faces[a] = read_axis(ax, s.domain.lo[a], s.domain.hi[a]);
      ax.finish();
    } else if (cells[a] > 0) {
      s.faces[a] = require_increasing(m, "cells", uniform_faces(s.domain.lo[a], s.domain.hi[a], cells[a]));
    } else {
      m.fail(axis_names[a], "missing: give mesh.cells = [nx, ny, nz] or a [mesh." + std::string(axis_names[a]) + "] table");
    }
  }
  m.finish();  // with all three axis tables given, mesh.cells is unused: an error
  const double total = double(s.faces[0].size() - 1) * double(s.faces[1].size() - 1) * double(s.faces[2].size() - 1);
  if (total > limits::max_total_cells)
    m.fail("",
           "too many cells: " + show(total) + " (at most " + show(limits::max_total_cells) + ", docs/reliability.md)");
}

void read_boundaries(const TomlTable& top, Scene& s) {
  auto b = top.get_table("boundaries");
  for (int side = 0; side < n_sides; ++side) {
    auto t = b.get_table(side_name(side));
    s.boundaries[side] = read_boundary(t, side, s.domain);
  }
  b.finish();
}

void read_medium(const TomlTable& top, Scene& s) {
  if (!top.has("medium")) return;
  auto m = top.get_table("medium");
  s.medium.absorption = require_nonnegative(m, "absorption", m.get_double("absorption", 0.0));
  s.medium.temperature = require_temperature(m, "temperature", m.get_double("temperature", 0.0), true);
  if (m.has("region")) {
    for (const auto& r : m.get_tables("region")) {
      MediumRegion g{read_box(r, s.domain), require_nonnegative(r, "absorption", r.get_double("absorption")),
                     require_temperature(r, "temperature", r.get_double("temperature"), true)};
      r.finish();
      s.medium.regions.push_back(g);
    }
  }
  m.finish();
}

}  // namespace granrad::scene_tables
