// The tables of the particles' heat exchange other than radiation: [convection], [contact]
// (with the walls' contact conductivities) and the prescribed [gas] state both may use
// (scene_tables.hpp).
#include <string>

#include "reference/core/error.hpp"
#include "reference/mesh/mesh.hpp"
#include "reference/scene/scene_tables.hpp"

namespace granrad::scene_tables {

namespace {

// The gas state of [gas] or of one of its regions (the caller finishes the table).
GasState read_gas_state(const TomlTable& t) {
  GasState g;
  g.temperature = require_temperature(t, "temperature", t.get_double("temperature"));
  g.velocity = t.has("velocity") ? t.get_vec3("velocity") : std::array<double, 3>{0, 0, 0};
  g.conductivity = require_positive(t, "conductivity", t.get_double("conductivity"));
  g.viscosity = require_positive(t, "viscosity", t.get_double("viscosity"));
  g.density = require_positive(t, "density", t.get_double("density"));
  g.heat_capacity = require_positive(t, "heat_capacity", t.get_double("heat_capacity"));
  return g;
}

}  // namespace

void read_convection(const TomlTable& top, Scene& s) {
  if (!top.has("convection")) return;
  auto c = top.get_table("convection");
  s.convection.model = get_choice<ConvectionModel>(c, "model");
  if (s.convection.model != ConvectionModel::none) s.convection.surface = get_choice(c, "surface", s.convection.surface);
  if (s.convection.model == ConvectionModel::fixed) {
    s.convection.h = require_positive(c, "h", c.get_double("h"));
  } else if (s.convection.model == ConvectionModel::ranz_marshall) {
    s.convection.velocity = get_choice(c, "velocity", s.convection.velocity);
    s.convection.packing_correction = c.get_bool("packing_correction", true);
  }
  if (s.convection.model != ConvectionModel::none && s.particles.empty()) c.fail("model", "convection needs particles");
  c.finish();
}

void read_contact(const TomlTable& top, Scene& s) {
  if (!top.has("contact")) return;
  auto c = top.get_table("contact");
  s.contact.model = get_choice<ContactModel>(c, "model");
  if (s.contact.model != ContactModel::none) {
    if (s.particles.empty()) c.fail("model", "contact conduction needs particles");
    s.contact.gap_tolerance = require_nonnegative(c, "gap_tolerance", c.get_double("gap_tolerance", 0.0));
    s.contact.walls = c.get_bool("walls", true);
    if (c.has("packing_young")) {
      s.contact.packing_young = require_positive(c, "packing_young", c.get_double("packing_young"));
      for (std::size_t k = 0; k < s.particles.size(); ++k)
        if (!(s.particles[k].material.young > 0))
          c.fail("packing_young", "needs the real Young's modulus of every particle material (particles[" +
                                      std::to_string(k) + "].material.young)");
    }
    s.contact.linearization = get_choice(c, "linearization", s.contact.linearization);
    s.contact.gas_layer = c.get_bool("gas_layer", false);
    if (s.contact.gas_layer) {
      s.contact.l_min = require_positive(c, "l_min", c.get_double("l_min", s.contact.l_min));
      s.contact.r_out_factor = require_positive(c, "r_out_factor", c.get_double("r_out_factor", s.contact.r_out_factor));
    }
  }
  c.finish();
}

void check_wall_contacts(const Scene& s) {
  // Walls in contact with particles need their conductivity; other walls must not give one.
  const bool wall_contacts = s.contact.model != ContactModel::none && s.contact.walls;
  for (int side = 0; side < n_sides; ++side) {
    const auto& b = s.boundaries[side];
    const std::string key = "boundaries." + std::string(side_name(side)) + ".contact_conductivity";
    if (b.kind == BoundaryKind::wall && wall_contacts && !b.has_contact_conductivity)
      throw InputError(s.source, key, "missing: contact conduction with the walls (contact.walls = true) needs each wall's conductivity [W/(m K)]");
    if (b.has_contact_conductivity && !wall_contacts)
      throw InputError(s.source, key, "unused: no particle-wall contact conduction (contact.model = \"none\" or contact.walls = false)");
  }
}

namespace {

// One side's or patch's gas conditions: `type` and the keys that type takes.
GasBoundarySpec read_gas_boundary(const TomlTable& t, GasBoundarySpec b) {
  using gas::GasBoundaryKind;
  b.kind = get_choice(t, "type", b.kind);
  b.velocity = 0;
  b.isothermal = false;
  switch (b.kind) {
    case GasBoundaryKind::inlet:
      b.velocity = require_positive(t, "velocity", t.get_double("velocity"));
      b.temperature = require_temperature(t, "temperature", t.get_double("temperature"));
      break;
    case GasBoundaryKind::outlet:  // backflow enters at this temperature (default: the initial gas's)
      b.temperature = require_temperature(t, "temperature", t.get_double("temperature", b.temperature));
      break;
    case GasBoundaryKind::wall:
      b.isothermal = t.has("temperature");
      if (b.isothermal) b.temperature = require_temperature(t, "temperature", t.get_double("temperature"));
      break;
    case GasBoundaryKind::symmetry: break;
  }
  return b;
}

// [gas.boundaries.<side>] with its [[...patch]]es; a side not given follows its radiation
// boundary: a wall is an adiabatic no-slip wall, a symmetry plane a symmetry plane.
void read_gas_boundaries(const TomlTable& g, Scene& s) {
  for (int side = 0; side < n_sides; ++side) {
    GasSideSpec& gs = s.gas.boundaries[side];
    gs.base.kind = s.boundaries[side].kind == BoundaryKind::symmetry ? gas::GasBoundaryKind::symmetry
                                                                      : gas::GasBoundaryKind::wall;
    gs.base.temperature = s.gas.temperature;
  }
  if (!g.has("boundaries")) return;
  const auto bt = g.get_table("boundaries");
  for (int side = 0; side < n_sides; ++side) {
    if (!bt.has(side_name(side))) continue;
    const auto t = bt.get_table(side_name(side));
    GasSideSpec& gs = s.gas.boundaries[side];
    gs.base = read_gas_boundary(t, gs.base);
    if (t.has("wall_velocity")) {
      gs.wall_velocity = t.get_vec3("wall_velocity");
      const int a = side_axis(side);
      if (gs.base.kind != gas::GasBoundaryKind::wall) t.fail("wall_velocity", "only a wall moves");
      if (gs.wall_velocity[a] != 0) t.fail("wall_velocity", "must be tangential: its component along the side's normal must be 0");
    }
    if (t.has("patch")) {
      for (const auto& pt : t.get_tables("patch")) {
        GasPatchSpec patch{read_box(pt, s.domain), read_gas_boundary(pt, gs.base)};
        const int a = side_axis(side);
        const double plane = side_is_max(side) ? s.domain.hi[a] : s.domain.lo[a];
        if (patch.box.lo[a] > plane || patch.box.hi[a] < plane)
          pt.fail("min", "the patch's box must contain the side's plane (" + std::string(axis_names[a]) + " = " +
                             std::to_string(plane) + " m)");
        pt.finish();
        gs.patches.push_back(patch);
      }
    }
    t.finish();
  }
  bt.finish();
}

}  // namespace

void read_avm(const TomlTable& top, Scene& s) {
  if (!top.has("avm")) return;
  auto t = top.get_table("avm");
  if (s.particles.empty()) t.fail("", "unused: the particle-cell mapping needs particles");
  s.avm.mapping = get_choice(t, "mapping", s.avm.mapping);
  if (s.avm.mapping == AvmMapping::gaussian) {
    s.avm.bandwidth = require_positive(t, "bandwidth", t.get_double("bandwidth", s.avm.bandwidth));
    s.avm.cutoff = require_positive(t, "cutoff", t.get_double("cutoff", s.avm.cutoff));
  }
  t.finish();
}

void read_gas(const TomlTable& top, Scene& s, const FamilyReader& family) {
  const bool gas_used = s.convection.model != ConvectionModel::none || s.contact.gas_layer;
  if (top.has("gas")) {
    auto g = top.get_table("gas");
    s.gas.model = g.get_string("model");
    const FamilyChoice choice = family(s.gas.model, g);  // checks the name, reads the model's own keys
    s.gas.options = choice.options;
    s.gas.present = choice.active;
    if (s.gas.model == "prescribed") {
      if (!gas_used) g.fail("model", "unused: neither a convection model nor the contacts' gas layer uses the prescribed gas state");
      s.gas.state = read_gas_state(g);
      if (g.has("region")) {
        for (const auto& r : g.get_tables("region")) {
          GasRegion gr{read_box(r, s.domain), read_gas_state(r)};
          r.finish();
          s.gas.regions.push_back(gr);
        }
      }
    } else if (s.gas.flows()) {
      s.gas.temperature = require_temperature(g, "temperature", g.get_double("temperature"));
      read_gas_boundaries(g, s);
    }
    g.finish();
  }
  if (!s.gas.present && s.contact.gas_layer)
    top.fail("gas", "missing: contact.gas_layer needs a gas ([gas] with model = \"prescribed\" or \"porous\")");
  if (!s.gas.present && s.convection.model != ConvectionModel::none)
    top.fail("gas", "missing: convection needs a gas ([gas] with model = \"prescribed\" or \"porous\")");
}

}  // namespace granrad::scene_tables
