#include "reference/scene/scene.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "reference/core/error.hpp"
#include "reference/mesh/mesh.hpp"
#include "reference/radiation/registry.hpp"
#include "reference/scene/embedded.hpp"
#include "reference/scene/toml_reader.hpp"

namespace granrad {

namespace {

const char* axis_names[3] = {"x", "y", "z"};

std::string show(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// A box given by min/max inside the domain (with a relative slack for round-off in the file).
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

// Generated faces must increase strictly: a cell count too large for the extent, or an extreme
// grading, can leave cells of zero width after round-off.
std::vector<double> require_increasing(const TomlTable& t, const std::string& key, std::vector<double> f) {
  for (std::size_t i = 1; i < f.size(); ++i)
    if (!(f[i] > f[i - 1]))
      t.fail(key, "face coordinates must increase strictly, but cell " + std::to_string(i - 1) +
                      " has zero width after round-off (too many cells or too extreme a grading)");
  return f;
}

// Sizes a 2-core, 24 GiB machine can hold: the DOM stores 8 bytes per cell and direction
// (48 directions: 384 bytes per cell), so 1e8 cells is already ~40 GB.
constexpr int max_axis_cells = 1000000;
constexpr double max_total_cells = 1e8;

int axis_cells(const TomlTable& t, const std::string& key, int n) {
  require_at_least(t, key, n, 1);
  if (n > max_axis_cells) t.fail(key, "at most " + std::to_string(max_axis_cells) + " cells per axis, got " + std::to_string(n));
  return n;
}

std::vector<double> read_axis(const TomlTable& ax, double lo, double hi) {
  const int given = int(ax.has("cells")) + int(ax.has("faces")) + int(ax.has("segments"));
  if (given != 1) ax.fail("", "give exactly one of 'cells', 'faces' or 'segments'");
  const double slack = 1e-12 * (hi - lo);
  if (ax.has("cells"))
    return require_increasing(ax, "cells", uniform_faces(lo, hi, axis_cells(ax, "cells", ax.get_int("cells"))));
  if (ax.has("faces")) {
    auto f = ax.get_doubles("faces");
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
  for (const auto& s : ax.get_tables("segments")) {
    AxisSegment g{require_positive(s, "length", s.get_double("length")),
                  axis_cells(s, "cells", s.get_int("cells")),
                  require_positive(s, "grading", s.get_double("grading", 1.0))};
    s.finish();
    total += g.length;
    segs.push_back(g);
  }
  if (segs.empty()) ax.fail("segments", "needs at least one segment");
  if (std::abs(total - (hi - lo)) > 1e-9 * (hi - lo))
    ax.fail("segments", "lengths add up to " + show(total) + " m, the domain is " + show(hi - lo) + " m");
  auto f = graded_faces(lo, segs);
  f.back() = hi;
  return require_increasing(ax, "segments", std::move(f));
}

// k(T) as a number (constant) or an array of polynomial coefficients c0, c1, ... (T in K).
Conductivity read_conductivity(const TomlTable& t, const std::string& key) {
  Conductivity k;
  if (t.is_array(key)) {
    k.coeffs = t.get_doubles(key);
    if (k.coeffs.empty() || k.coeffs.size() > 8)
      t.fail(key, "a polynomial k(T) = c0 + c1 T + ... needs 1 to 8 coefficients");
  } else {
    k.coeffs = {require_positive(t, key, t.get_double(key))};
  }
  return k;
}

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
    b.temperature = require_nonnegative(t, "temperature", t.get_double("temperature"));
  } else {
    auto pr = t.get_table("temperature_profile");
    const std::string ax = pr.get_string("axis");
    require_choice(pr, "axis", ax, {"x", "y", "z"});
    b.profile_axis = ax == "x" ? 0 : ax == "y" ? 1 : 2;
    if (b.profile_axis == side_axis(side))
      pr.fail("axis", "must lie in the wall's plane (the wall is normal to " + ax + ")");
    b.profile = pr.get_doubles("coefficients");
    if (b.profile.empty() || b.profile.size() > 8) pr.fail("coefficients", "needs 1 to 8 coefficients c0, c1, ...");
    pr.finish();
    // The profile must stay positive over the wall (checked at 65 points, ends included).
    const double lo = domain.lo[b.profile_axis], hi = domain.hi[b.profile_axis];
    for (int k = 0; k <= 64; ++k) {
      const double x = lo + (hi - lo) * k / 64.0;
      if (!(b.temperature_at(x) > 0))
        t.fail("temperature_profile", "T(" + show(x) + ") = " + show(b.temperature_at(x)) + " K is not positive");
    }
  }
  b.emissivity = require_emissivity(t, "emissivity", t.get_double("emissivity"));
  if (t.has("contact_conductivity")) {
    b.has_contact_conductivity = true;
    b.contact_conductivity = read_conductivity(t, "contact_conductivity");
  }
  if (t.has("patch")) {
    for (const auto& p : t.get_tables("patch")) {
      WallPatch w{read_box(p, domain), require_nonnegative(p, "temperature", p.get_double("temperature")),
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

void read_dom(const TomlTable& r, DomSpec& d) {
  d.quadrature = r.get_string("quadrature", d.quadrature);
  require_choice(r, "quadrature", d.quadrature, {"fvdom", "levelsymmetric"});
  if (d.quadrature == "fvdom") {
    d.n_theta = require_at_least(r, "n_theta", r.get_int("n_theta", d.n_theta), 2);
    if (d.n_theta % 2) r.fail("n_theta", "must be even (so that the polar bands split at the equator)");
    d.n_phi = require_at_least(r, "n_phi", r.get_int("n_phi", d.n_phi), 1);
    const std::string ax = r.get_string("polar_axis", "z");
    require_choice(r, "polar_axis", ax, {"x", "y", "z"});
    d.polar_axis = ax == "x" ? 0 : ax == "y" ? 1 : 2;
  } else {
    d.sn_order = r.get_int("order", d.sn_order);
    if (d.sn_order != 2 && d.sn_order != 4 && d.sn_order != 6 && d.sn_order != 8)
      r.fail("order", "level-symmetric order must be 2, 4, 6 or 8, got " + std::to_string(d.sn_order));
  }
  d.scheme = r.get_string("scheme", d.scheme);
  require_choice(r, "scheme", d.scheme, {"step"});
  d.tolerance = require_positive(r, "tolerance", r.get_double("tolerance", d.tolerance));
  d.max_iterations = require_at_least(r, "max_iterations", r.get_int("max_iterations", d.max_iterations), 1);
}

Material read_material(const TomlTable& t) {
  Material m;
  m.density = require_positive(t, "density", t.get_double("density"));
  m.heat_capacity = require_positive(t, "heat_capacity", t.get_double("heat_capacity"));
  m.conductivity = read_conductivity(t, "conductivity");
  m.emissivity = require_emissivity(t, "emissivity", t.get_double("emissivity"));
  // Elastic constants are needed only by contact conduction (issue 4): optional here.
  m.young = t.has("young") ? require_positive(t, "young", t.get_double("young")) : 0.0;
  m.poisson = t.get_double("poisson", 0.0);
  if (!(m.poisson >= 0 && m.poisson < 0.5)) t.fail("poisson", "Poisson ratio must be in [0, 0.5), got " + show(m.poisson));
  t.finish();
  return m;
}

// Spheres must lie inside the domain, up to the set's max_wall_overlap (a DEM packing presses
// its spheres slightly into the walls they rest on); along the motion axis of a recycling bed
// they may straddle the inlet and outlet faces (centre inside).
void check_spheres(const TomlTable& t, const std::string& file, const ParticleSetSpec& ps, const Box& domain,
                   int free_axis) {
  const char* ax = "xyz";
  for (const auto& sp : ps.spheres) {
    const double c[3] = {sp.x, sp.y, sp.z};
    for (int a = 0; a < 3; ++a) {
      const double slack = 1e-9 * (domain.hi[a] - domain.lo[a]);
      const double allowed = ps.max_wall_overlap >= 0 ? ps.max_wall_overlap : 1e-3 * sp.r;
      const double reach = a == free_axis ? 0.0 : sp.r - allowed;
      if (c[a] - reach < domain.lo[a] - slack || c[a] + reach > domain.hi[a] + slack) {
        std::ostringstream m;
        m.precision(10);
        m << "particle at (" << sp.x << ", " << sp.y << ", " << sp.z << ") with r = " << sp.r
          << " lies outside the domain along " << ax[a] << " [" << domain.lo[a] << ", " << domain.hi[a]
          << "] by more than max_wall_overlap = " << allowed << " m";
        // Inline spheres are named by their key, counting from 0 like every array element.
        if (file.empty()) t.fail("spheres[" + std::to_string(sp.row - 1) + "]", m.str());
        throw InputError(file, "", "row " + std::to_string(sp.row) + ": " + m.str());
      }
    }
  }
}

ParticleSetSpec read_particles(const TomlTable& t, const std::filesystem::path& base, const Box& domain, int index,
                               bool recycle, double inlet_temperature) {
  ParticleSetSpec ps;
  ps.name = t.get_string("name", "set" + std::to_string(index));
  const bool from_file = t.has("packing"), inline_ = t.has("spheres");
  if (from_file == inline_) t.fail("", "give exactly one of 'packing' (a CSV file) or 'spheres' (inline [x, y, z, r] rows)");
  if (from_file) {
    std::filesystem::path p = t.get_string("packing");
    if (p.is_relative()) p = base / p;
    ps.packing = p.lexically_normal().string();
    ps.spheres = read_packing_csv(ps.packing);
  } else {
    std::size_t row = 0;
    for (const auto& v : t.get_rows("spheres", 4)) {
      ++row;
      if (!(v[3] > 0)) t.fail("spheres[" + std::to_string(row - 1) + "]", "radius must be positive");
      ps.spheres.push_back({v[0], v[1], v[2], v[3], NAN, -1, row});
    }
    if (ps.spheres.empty()) t.fail("spheres", "no spheres given");
  }
  bool all_have_T = true;
  for (const auto& sp : ps.spheres) all_have_T = all_have_T && std::isfinite(sp.T);
  if (all_have_T && !t.has("temperature")) {
    ps.temperature = 0;
  } else {
    ps.temperature = require_positive(t, "temperature", t.get_double("temperature"));
  }
  ps.n_shell = require_at_least(t, "n_shell", t.get_int("n_shell", 40), 1);
  if (ps.n_shell > 10000) t.fail("n_shell", "at most 10000, got " + std::to_string(ps.n_shell));
  ps.scheme = t.get_string("scheme", ps.scheme);
  require_choice(t, "scheme", ps.scheme, {"backward_euler", "crank_nicolson"});
  if (t.has("velocity")) ps.velocity = t.get_vec3("velocity");
  if (t.has("max_wall_overlap"))
    ps.max_wall_overlap = require_nonnegative(t, "max_wall_overlap", t.get_double("max_wall_overlap"));
  ps.material = read_material(t.get_table("material"));
  // The shell conduction needs k_p(T) > 0: a conductivity polynomial must at least be
  // positive at the temperatures the particles start (and re-enter) at.
  auto check_k = [&](double T, const std::string& what) {
    const double k = ps.material.conductivity(T);
    if (!(k > 0))
      throw InputError(t.file(), t.key_path("material.conductivity"),
                       "k(T) = " + show(k) + " W/(m K) at " + what + " " + show(T) +
                           " K: the conductivity must be positive");
  };
  for (const auto& sp : ps.spheres)
    if (std::isfinite(sp.T)) check_k(sp.T, "the temperature of row " + std::to_string(sp.row) + ",");
  if (!all_have_T) check_k(ps.temperature, "the set's temperature");
  if (recycle) check_k(inlet_temperature, "the inlet temperature");
  int free_axis = -1;
  if (recycle)
    for (int a = 0; a < 3; ++a)
      if (ps.velocity[a] != 0) free_axis = a;
  check_spheres(t, ps.packing, ps, domain, free_axis);
  t.finish();
  return ps;
}

GasState read_gas_state(const TomlTable& t) {
  GasState g;
  g.temperature = require_positive(t, "temperature", t.get_double("temperature"));
  g.velocity = t.has("velocity") ? t.get_vec3("velocity") : std::array<double, 3>{0, 0, 0};
  g.conductivity = require_positive(t, "conductivity", t.get_double("conductivity"));
  g.viscosity = require_positive(t, "viscosity", t.get_double("viscosity"));
  g.density = require_positive(t, "density", t.get_double("density"));
  g.heat_capacity = require_positive(t, "heat_capacity", t.get_double("heat_capacity"));
  return g;
}

Scene parse_table(const toml::table& root, const std::string& source, const std::filesystem::path& base) {
  TomlTable top(root, source, "");
  Scene s;
  s.source = source;
  s.title = top.get_string("title", "");

  {
    auto d = top.get_table("domain");
    s.domain.lo = d.get_vec3("min");
    s.domain.hi = d.get_vec3("max");
    for (int a = 0; a < 3; ++a)
      if (!(s.domain.hi[a] > s.domain.lo[a]))
        d.fail("max", std::string("must exceed min along ") + axis_names[a]);
    d.finish();
  }
  {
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
    if (total > max_total_cells) m.fail("", "too many cells: " + show(total) + " (at most " + show(max_total_cells) + ")");
  }
  {
    auto b = top.get_table("boundaries");
    for (int side = 0; side < n_sides; ++side) {
      auto t = b.get_table(side_name(side));
      s.boundaries[side] = read_boundary(t, side, s.domain);
    }
    b.finish();
  }
  if (top.has("medium")) {
    auto m = top.get_table("medium");
    s.medium.absorption = require_nonnegative(m, "absorption", m.get_double("absorption", 0.0));
    s.medium.temperature = require_nonnegative(m, "temperature", m.get_double("temperature", 0.0));
    if (m.has("region")) {
      for (const auto& r : m.get_tables("region")) {
        MediumRegion g{read_box(r, s.domain), require_nonnegative(r, "absorption", r.get_double("absorption")),
                       require_nonnegative(r, "temperature", r.get_double("temperature"))};
        r.finish();
        s.medium.regions.push_back(g);
      }
    }
    m.finish();
  }
  if (top.has("motion")) {
    auto m = top.get_table("motion");
    s.motion.recycle = m.get_bool("recycle", false);
    if (s.motion.recycle)
      s.motion.inlet_temperature = require_positive(m, "inlet_temperature", m.get_double("inlet_temperature"));
    m.finish();
  }
  if (top.has("particles")) {
    int index = 0;
    for (const auto& t : top.get_tables("particles"))
      s.particles.push_back(read_particles(t, base, s.domain, index++, s.motion.recycle, s.motion.inlet_temperature));
  }
  {
    // Ids and set names must be unique across all sets (outputs are keyed by them).
    std::map<long long, std::string> seen;
    std::set<std::string> names;
    for (std::size_t k = 0; k < s.particles.size(); ++k) {
      const auto& ps = s.particles[k];
      if (!names.insert(ps.name).second)
        top.fail("particles[" + std::to_string(k) + "].name", "duplicate particle set name '" + ps.name + "'");
      const std::string where = ps.packing.empty() ? "set '" + ps.name + "'" : ps.packing;
      for (const auto& sp : ps.spheres) {
        if (sp.id < 0) continue;
        auto [it, fresh] = seen.emplace(sp.id, where);
        if (!fresh && k > 0 && it->second != where)
          top.fail("particles[" + std::to_string(k) + "]", "id " + std::to_string(sp.id) + " of " + where +
                                                             " (row " + std::to_string(sp.row) + ") is also used by " + it->second);
      }
    }
  }
  if (s.motion.recycle) {
    if (s.particles.empty()) top.fail("motion", "recycling needs particles");
    int axis = -1;
    for (const auto& ps : s.particles)
      for (int a = 0; a < 3; ++a)
        if (ps.velocity[a] != 0) {
          if ((ps.velocity[(a + 1) % 3] != 0) || (ps.velocity[(a + 2) % 3] != 0) || (axis >= 0 && axis != a))
            top.fail("motion", "recycling needs every particle set to move along one and the same axis");
          axis = a;
        }
    if (axis < 0) top.fail("motion", "recycling needs a non-zero particle velocity");
  }
  if (top.has("time")) {
    auto t = top.get_table("time");
    if (s.particles.empty()) t.fail("", "a time loop needs particles (a scene without particles is a steady radiation solve)");
    s.time.dt = require_positive(t, "dt", t.get_double("dt"));
    s.time.end = require_positive(t, "end", t.get_double("end"));
    s.time.until_steady = t.get_bool("until_steady", false);
    if (s.time.until_steady) {
      s.time.steady_window = require_nonnegative(t, "steady_window", t.get_double("steady_window", 0.0));
      s.time.steady_tolerance = require_positive(t, "steady_tolerance", t.get_double("steady_tolerance", 0.5));
      s.time.steady_measure = t.get_string("steady_measure", s.time.steady_measure);
      require_choice(t, "steady_measure", s.time.steady_measure, {"mean", "max"});
    }
    if (t.has("output_times")) {
      s.time.output_times = t.get_doubles("output_times");
      for (double x : s.time.output_times)
        if (!(x > 0 && x <= s.time.end)) t.fail("output_times", "times must lie in (0, end], got " + show(x));
    }
    if (s.time.dt > s.time.end) t.fail("dt", "larger than the end time");
    if (s.time.end / s.time.dt > 1e8) t.fail("dt", "more than 1e8 steps");
    t.finish();
  } else if (!s.particles.empty()) {
    top.fail("time", "missing: a scene with particles needs [time] with dt and end");
  }
  if (top.has("convection")) {
    auto c = top.get_table("convection");
    s.convection.model = c.get_string("model");
    require_choice(c, "model", s.convection.model, {"ranz_marshall", "fixed", "none"});
    if (s.convection.model != "none") {
      s.convection.surface = c.get_string("surface", s.convection.surface);
      require_choice(c, "surface", s.convection.surface, {"outer_node", "series"});
    }
    if (s.convection.model == "fixed") {
      s.convection.h = require_positive(c, "h", c.get_double("h"));
    } else if (s.convection.model == "ranz_marshall") {
      s.convection.velocity = c.get_string("velocity", s.convection.velocity);
      require_choice(c, "velocity", s.convection.velocity, {"superficial", "interstitial"});
      s.convection.packing_correction = c.get_bool("packing_correction", true);
    }
    if (s.convection.model != "none" && s.particles.empty()) c.fail("model", "convection needs particles");
    c.finish();
  }
  if (top.has("contact")) {
    auto c = top.get_table("contact");
    s.contact.model = c.get_string("model");
    require_choice(c, "model", s.contact.model, {"vargas_mccarthy", "none"});
    if (s.contact.model != "none") {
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
      s.contact.linearization = c.get_string("linearization", s.contact.linearization);
      require_choice(c, "linearization", s.contact.linearization, {"implicit", "explicit"});
      s.contact.gas_layer = c.get_bool("gas_layer", false);
      if (s.contact.gas_layer) {
        s.contact.l_min = require_positive(c, "l_min", c.get_double("l_min", s.contact.l_min));
        s.contact.r_out_factor = require_positive(c, "r_out_factor", c.get_double("r_out_factor", s.contact.r_out_factor));
      }
    }
    c.finish();
  }
  {
    // Walls in contact with particles need their conductivity; other walls must not give one.
    const bool wall_contacts = s.contact.model != "none" && s.contact.walls;
    for (int side = 0; side < n_sides; ++side) {
      const auto& b = s.boundaries[side];
      const std::string key = "boundaries." + std::string(side_name(side)) + ".contact_conductivity";
      if (b.kind == BoundaryKind::wall && wall_contacts && !b.has_contact_conductivity)
        throw InputError(source, key, "missing: contact conduction with the walls (contact.walls = true) needs each wall's conductivity [W/(m K)]");
      if (b.has_contact_conductivity && !wall_contacts)
        throw InputError(source, key, "unused: no particle-wall contact conduction (contact.model = \"none\" or contact.walls = false)");
    }
  }
  const bool gas_used = s.convection.model != "none" || s.contact.gas_layer;
  if (top.has("gas")) {
    auto g = top.get_table("gas");
    if (!gas_used) g.fail("", "unused: neither a convection model nor the contacts' gas layer uses the gas state");
    s.gas.present = true;
    s.gas.state = read_gas_state(g);
    if (g.has("region")) {
      for (const auto& r : g.get_tables("region")) {
        GasRegion gr{read_box(r, s.domain), read_gas_state(r)};
        r.finish();
        s.gas.regions.push_back(gr);
      }
    }
    g.finish();
  } else if (s.contact.gas_layer) {
    top.fail("gas", "missing: contact.gas_layer needs the gas state ([gas] with its conductivity)");
  } else if (s.convection.model != "none") {
    top.fail("gas", "missing: convection needs the gas state ([gas] with temperature, conductivity, viscosity, density, heat_capacity)");
  }
  if (top.has("radiation")) {
    auto r = top.get_table("radiation");
    s.radiation_model = r.get_string("model");
    require_choice(r, "model", s.radiation_model, radiation_model_names());
    if (s.radiation_model == "dom") read_dom(r, s.dom);
    if (s.radiation_model != "none" && !s.particles.empty()) {
      s.coupling.eq18 = r.get_string("eq18", s.coupling.eq18);
      require_choice(r, "eq18", s.coupling.eq18, {"paper", "consistent"});
      s.coupling.linearization = r.get_string("linearization", s.coupling.linearization);
      require_choice(r, "linearization", s.coupling.linearization, {"implicit", "linearized", "explicit"});
      s.coupling.every = require_at_least(r, "every", r.get_int("every", 1), 1);
    }
    r.finish();  // options of a model not chosen are unused keys
  }
  if (top.has("kernels")) {
    auto k = top.get_table("kernels");
    s.backend = k.get_string("backend", s.backend);
    require_choice(k, "backend", s.backend, backend_names());
    s.threads = require_at_least(k, "threads", k.get_int("threads", 0), 0);
    if (s.threads > 256) k.fail("threads", "at most 256, got " + std::to_string(s.threads));
    k.finish();
  }
  top.finish();
  return s;
}

}  // namespace

Scene parse_scene_text(const std::string& text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(source_name, "",
                     "TOML syntax error at line " + std::to_string(b.line) + ", column " +
                         std::to_string(b.column) + ": " + std::string(e.description()));
  }
  std::filesystem::path base = std::filesystem::path(source_name).parent_path();
  if (source_name.empty() || source_name[0] == '<') base = std::filesystem::current_path();
  return parse_table(root, source_name, base);
}

Scene load_scene_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the scene file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_scene_text(ss.str(), path);
}

Scene default_scene() { return parse_scene_text(default_scene_text(), default_scene_name); }

}  // namespace granrad
