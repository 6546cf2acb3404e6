// The particle tables of a scene: [motion], [[particles]] with their materials, [time]
// (scene_tables.hpp).
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "reference/core/error.hpp"
#include "reference/core/format.hpp"
#include "reference/scene/limits.hpp"
#include "reference/scene/scene_tables.hpp"

namespace granrad::scene_tables {

namespace {

Material read_material(const TomlTable& t) {
  Material m;
  m.density = require_positive(t, "density", t.get_double("density"));
  m.heat_capacity = require_positive(t, "heat_capacity", t.get_double("heat_capacity"));
  m.conductivity = read_conductivity(t, "conductivity");
  m.emissivity = require_emissivity(t, "emissivity", t.get_double("emissivity"));
  // Elastic constants are needed only by contact conduction: optional here.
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

// The spheres of a set: from its packing CSV (a path relative to `base`) or inline rows.
void read_spheres(const TomlTable& t, const std::filesystem::path& base, ParticleSetSpec& ps) {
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
      const std::string key = "spheres[" + std::to_string(row - 1) + "]";
      if (!(v[3] > 0)) t.fail(key, "radius must be positive");
      // Areas and volumes are r^2 and r^3: a radius of 1e-200 m underflows them to 0.
      if (!(v[3] >= limits::min_length))
        t.fail(key, "radius " + show(v[3]) + " m is below " + show(limits::min_length) + " m");
      for (int a = 0; a < 3; ++a) require_coordinate(t, key + "[" + std::to_string(a) + "]", v[std::size_t(a)]);
      ps.spheres.push_back({v[0], v[1], v[2], v[3], NAN, -1, row});
    }
    if (ps.spheres.empty()) t.fail("spheres", "no spheres given");
  }
}

// One [[particles]] table; `index` names a set without a name.
ParticleSetSpec read_particles(const TomlTable& t, const std::filesystem::path& base, const Box& domain, int index,
                               bool recycle, double inlet_temperature) {
  ParticleSetSpec ps;
  ps.name = t.get_string("name", "set" + std::to_string(index));
  read_spheres(t, base, ps);
  bool all_have_T = true;
  for (const auto& sp : ps.spheres) all_have_T = all_have_T && std::isfinite(sp.T);
  if (all_have_T && !t.has("temperature")) {
    ps.temperature = 0;
  } else {
    ps.temperature = require_temperature(t, "temperature", t.get_double("temperature"));
  }
  ps.n_shell = require_at_least(t, "n_shell", t.get_int("n_shell", 40), 1);
  if (ps.n_shell > 10000) t.fail("n_shell", "at most 10000, got " + std::to_string(ps.n_shell));
  ps.scheme = get_choice(t, "scheme", ps.scheme);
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

}  // namespace

void read_motion(const TomlTable& top, Scene& s) {
  if (!top.has("motion")) return;
  auto m = top.get_table("motion");
  s.motion.recycle = m.get_bool("recycle", false);
  if (s.motion.recycle)
    s.motion.inlet_temperature = require_temperature(m, "inlet_temperature", m.get_double("inlet_temperature"));
  m.finish();
}

void read_particle_sets(const TomlTable& top, const std::filesystem::path& base, Scene& s) {
  if (!top.has("particles")) return;
  int index = 0;
  double total = 0;
  for (const auto& t : top.get_tables("particles")) {
    s.particles.push_back(read_particles(t, base, s.domain, index++, s.motion.recycle, s.motion.inlet_temperature));
    total += double(s.particles.back().spheres.size());
    if (total > limits::max_particles)
      t.fail("", "the sets have " + show(total) + " spheres up to here (at most " + show(limits::max_particles) + ")");
  }
}

void check_particle_sets(const TomlTable& top, const Scene& s) {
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
  if (!s.motion.recycle) return;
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

void read_time(const TomlTable& top, Scene& s) {
  if (!top.has("time")) {
    if (!s.particles.empty()) top.fail("time", "missing: a scene with particles needs [time] with dt and end");
    return;
  }
  auto t = top.get_table("time");
  if (s.particles.empty()) t.fail("", "a time loop needs particles (a scene without particles is a steady radiation solve)");
  s.time.dt = require_positive(t, "dt", t.get_double("dt"));
  s.time.end = require_positive(t, "end", t.get_double("end"));
  s.time.until_steady = t.get_bool("until_steady", false);
  if (s.time.until_steady) {
    s.time.steady_window = require_nonnegative(t, "steady_window", t.get_double("steady_window", 0.0));
    s.time.steady_tolerance = require_positive(t, "steady_tolerance", t.get_double("steady_tolerance", 0.5));
    s.time.steady_measure = get_choice(t, "steady_measure", s.time.steady_measure);
  }
  if (t.has("output_times")) {
    s.time.output_times = t.get_doubles("output_times");
    if (s.time.output_times.size() > std::size_t(limits::max_output_times))
      t.fail("output_times", "at most " + std::to_string(limits::max_output_times) + " times (one file each), got " +
                                 std::to_string(s.time.output_times.size()));
    for (double x : s.time.output_times)
      if (!(x > 0 && x <= s.time.end)) t.fail("output_times", "times must lie in (0, end], got " + show(x));
  }
  if (s.time.dt > s.time.end) t.fail("dt", "larger than the end time");
  if (s.time.end / s.time.dt > limits::max_time_steps)
    t.fail("dt", "more than 1e8 steps (end / dt = " + show(s.time.end / s.time.dt) + ")");
  t.finish();
}

}  // namespace granrad::scene_tables
