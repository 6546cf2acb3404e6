// Reading PACK.toml (pack_spec.hpp; the keys and their ranges: docs/packing.md).
#include "reference/packing/pack_spec.hpp"

#include <algorithm>
#include <cmath>

#include "reference/core/format.hpp"
#include "reference/scene/limits.hpp"
#include "reference/scene/toml_reader.hpp"

namespace granrad::dem {

namespace {

int axis_of(const TomlTable& t, const std::string& key, const std::string& v) {
  require_choice(t, key, v, {"x", "y", "z"});
  return v[0] - 'x';
}

// [box]: min, max, periodic. Needs s.radius and s.up (the width checks and the up axis).
void read_box(const TomlTable& top, PackSpec& s) {
  const TomlTable b = top.get_table("box");
  const std::array<double, 3> lo = b.get_vec3("min"), hi = b.get_vec3("max");
  const std::string per = b.get_string("periodic", "");
  for (char c : per) {
    if (c < 'x' || c > 'z') b.fail("periodic", "axes are letters x, y, z (e.g. \"x\" or \"xy\"), got \"" + per + "\"");
    if (s.periodic[c - 'x']) b.fail("periodic", "axis " + std::string(1, c) + " given twice");
    s.periodic[c - 'x'] = true;
  }
  for (int a = 0; a < 3; ++a) {
    require_coordinate(b, "min[" + std::to_string(a) + "]", lo[a]);
    require_coordinate(b, "max[" + std::to_string(a) + "]", hi[a]);
    if (!(hi[a] > lo[a])) b.fail("max", "must exceed min along " + std::string(1, char('x' + a)));
    if (hi[a] - lo[a] < 2 * s.radius * (s.periodic[a] ? 3 : 1))
      b.fail("max", "the box is narrower along " + std::string(1, char('x' + a)) + " than " +
                        (s.periodic[a] ? "three sphere diameters (periodic axis)" : "one sphere diameter"));
  }
  if (s.periodic[s.up]) b.fail("periodic", "the up axis (gravity) cannot be periodic");
  // The neighbour grid has cells of one diameter over the box and over the initial lattice,
  // which may reach above it (layers of sites 2.2 radii apart). A box in millimetres with
  // radii in metres would need ~1e12 cells (and overflow the grid's int index).
  auto cells_along = [&](int a) { return std::max(1.0, std::floor((hi[a] - lo[a]) / (2 * s.radius))); };
  const double across = cells_along((s.up + 1) % 3) * cells_along((s.up + 2) % 3);
  const double layers = std::ceil(s.count / std::max(1.0, std::floor(0.8 * across)));
  const double cells = across * std::max(cells_along(s.up), 1.1 * layers + 2);
  if (cells > limits::max_pack_grid_cells)
    b.fail("max", "the box holds " + show(cells) + " cells of one sphere diameter (radius " + show(s.radius) +
                      " m); the neighbour grid allows at most " + show(limits::max_pack_grid_cells) +
                      " (are the box and the radius both in metres?)");
  s.lo = lo;
  s.hi = hi;
  b.finish();
}

// [material]: density, young, poisson, restitution, friction.
void read_material(const TomlTable& top, DemMaterial& m) {
  const TomlTable t = top.get_table("material");
  m.density = require_positive(t, "density", t.get_double("density"));
  m.young = require_positive(t, "young", t.get_double("young"));
  m.poisson = t.get_double("poisson");
  if (!(m.poisson >= 0 && m.poisson < 0.5))
    t.fail("poisson", "Poisson ratio must be in [0, 0.5), got " + show(m.poisson));
  m.restitution = t.get_double("restitution");
  if (!(m.restitution >= 0.05 && m.restitution <= 1))
    t.fail("restitution", "must be in [0.05, 1], got " + show(m.restitution));
  m.friction = require_nonnegative(t, "friction", t.get_double("friction"));
  t.finish();
}

// [settle] (optional): the rest criterion, the time step and the force-loop backend.
void read_settle(const TomlTable& top, PackSpec& s) {
  const TomlTable t = top.get_table("settle");
  s.ke_threshold = require_positive(t, "kinetic_energy", t.get_double("kinetic_energy", s.ke_threshold));
  s.settle_steps = require_at_least(t, "steps", t.get_int("steps", s.settle_steps), 1);
  if (s.settle_steps > limits::max_settle_steps)
    t.fail("steps", "at most " + std::to_string(limits::max_settle_steps) + ", got " + std::to_string(s.settle_steps));
  s.max_time = require_positive(t, "max_time", t.get_double("max_time", s.max_time));
  s.steps_per_contact = require_at_least(t, "steps_per_contact", t.get_int("steps_per_contact", s.steps_per_contact), 10);
  if (s.steps_per_contact > limits::max_steps_per_contact)
    t.fail("steps_per_contact",
           "at most " + std::to_string(limits::max_steps_per_contact) + ", got " + std::to_string(s.steps_per_contact));
  s.backend = t.get_string("backend", s.backend);
  require_choice(t, "backend", s.backend, {"reference", "openmp"});
  if (t.has("threads")) {
    if (s.backend != "openmp") t.fail("threads", "is used only with backend = \"openmp\"");
    s.threads = require_at_least(t, "threads", t.get_int("threads"), 1);
  }
  t.finish();
}

// [lid] (optional): speed [m/s] of the ceiling wall moving down to box.max[up].
void read_lid(const TomlTable& top, PackSpec& s) {
  const TomlTable t = top.get_table("lid");
  s.lid_speed = require_positive(t, "speed", t.get_double("speed"));
  t.finish();
}

}  // namespace

PackSpec parse_pack_text(const std::string& text, const std::string& source_name) {
  const toml::table root = parse_toml_text(text, source_name);
  PackSpec s;
  s.source = source_name;
  TomlTable top(root, source_name, "");
  s.title = top.get_string("title", "");
  s.count = require_at_least(top, "count", top.get_int("count"), 1);
  if (s.count > limits::max_pack_count)
    top.fail("count", "at most " + std::to_string(limits::max_pack_count) + " spheres, got " + std::to_string(s.count));
  s.radius = require_positive(top, "radius", top.get_double("radius"));
  if (!(s.radius >= limits::min_length))
    top.fail("radius", "at least " + show(limits::min_length) + " m, got " + show(s.radius));
  s.seed = std::uint64_t(require_at_least(top, "seed", top.get_int("seed"), 0));
  s.up = axis_of(top, "up", top.get_string("up", "z"));
  s.gravity = require_positive(top, "gravity", top.get_double("gravity", s.gravity));
  if (top.has("thin_to")) {
    s.thin_to = require_at_least(top, "thin_to", top.get_int("thin_to"), 1);
    if (s.thin_to > s.count)
      top.fail("thin_to", "cannot keep " + std::to_string(s.thin_to) + " of " + std::to_string(s.count) + " spheres");
    s.thin_seed = std::uint64_t(require_at_least(top, "thin_seed", top.get_int("thin_seed", 1), 0));
  } else if (top.has("thin_seed")) {
    top.fail("thin_seed", "is used only with thin_to");
  }
  read_box(top, s);
  read_material(top, s.material);
  if (top.has("settle")) read_settle(top, s);
  if (top.has("lid")) read_lid(top, s);
  top.finish();
  return s;
}

PackSpec load_pack_file(const std::string& path) {
  return parse_pack_text(read_text_file(path, "the packing file"), path);
}

}  // namespace granrad::dem
