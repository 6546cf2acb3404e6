#include "reference/io/writers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <array>
#include <fstream>

#include "reference/core/error.hpp"
#include "reference/core/statistics.hpp"
#include "reference/io/json.hpp"

namespace granrad {

namespace {
std::ofstream open(const std::filesystem::path& file) {
  std::ofstream os(file);
  if (!os) throw SolverError("output", "cannot write " + file.string());
  return os;
}
void close(std::ofstream& os, const std::filesystem::path& file) {
  os.close();
  if (!os) throw SolverError("output", "error while writing " + file.string());
}

// Surface temperatures [K] of all particles, set after set.
Summary surface_stats(const Problem& p) {
  std::vector<double> T;
  for (const auto& ps : p.particles)
    for (std::size_t i = 0; i < ps.size(); ++i) T.push_back(ps.surface_T(i));
  return summarize(T);
}
void heat_object(JsonWriter& j, const std::string& key, const MechanismHeat& h, const char* unit) {
  j.begin_object(key);
  j.value(std::string("radiation_") + unit, h.rad);
  j.value(std::string("convection_") + unit, h.conv);
  j.value(std::string("convection_gained_") + unit, h.conv_gain);
  j.value(std::string("convection_lost_") + unit, h.conv_loss);
  j.value(std::string("contact_") + unit, h.contact);
  j.end_object();
}

// The sections of summary.json, in the order they appear.
void mesh_section(JsonWriter& j, const Problem& p) {
  j.begin_object("mesh");
  j.value("cells", p.mesh.cells());
  j.value("nx", p.mesh.n(0));
  j.value("ny", p.mesh.n(1));
  j.value("nz", p.mesh.n(2));
  j.end_object();
}

void walls_section(JsonWriter& j, const RunResult& r) {
  j.begin_object("walls");
  for (int side = 0; side < n_sides; ++side) {
    const auto& w = r.walls[side];
    j.begin_object(side_name(side));
    j.value("type", w.kind == BoundaryKind::wall ? "wall" : "symmetry");
    j.value("area_m2", w.area);
    j.value("q_in_W_m2", w.q_in);
    j.value("q_out_W_m2", w.q_out);
    j.value("q_net_W_m2", w.q_net);
    j.value("Q_net_W", w.Q_net);
    j.end_object();
  }
  j.end_object();
}

void radiation_section(JsonWriter& j, const Problem& p, const RunResult& r, const RunInfo& info) {
  j.begin_object("radiation");
  j.value("model", p.scene.radiation_model);
  j.value("description", r.radiation_description);
  j.value("directions", r.radiation.directions);
  j.value("iterations", r.radiation.iterations);
  j.value("converged", r.radiation.converged);
  j.value("residual", r.radiation.residual);
  j.value("tolerance", p.radiation->tolerance());
  j.value("seconds", r.radiation.seconds);
  j.value("backend", info.backend);
  j.value("threads", info.threads);
  j.end_object();
}

void energy_balance_section(JsonWriter& j, const RunResult& r) {
  j.begin_object("energy_balance");
  j.value("emitted_W", r.energy.emitted);
  j.value("walls_net_W", r.energy.walls_net);
  j.value("medium_net_absorbed_W", r.energy.medium_net);
  j.value("residual_W", r.energy.residual);
  j.value("relative", r.energy.relative);
  j.end_object();
}

void time_section(JsonWriter& j, const Problem& p, const TransientResult& tr) {
  j.begin_object("time");
  j.value("dt_s", p.scene.time.dt);
  j.value("steps", tr.steps);
  j.value("end_s", tr.time);
  j.value("steady", tr.steady);
  j.value("window_s", tr.window);
  j.value("last_window_mean_T_K", tr.last_window_mean_T);
  j.value("previous_window_mean_T_K", tr.previous_window_mean_T);
  j.value("steady_measure", to_string(p.scene.time.steady_measure));
  j.value("last_window_change_K", tr.last_window_change);
  j.value("radiation_solves", tr.radiation_solves);
  j.value("radiation_iterations", tr.radiation_iterations);
  j.value("newton_iterations", tr.newton_iterations);
  j.value("newton_iterations_max", tr.newton_iterations_max);
  j.value("seconds", tr.seconds);
  j.begin_object("phases_s");
  j.value("geometry", tr.phases.geometry);
  j.value("radiation", tr.phases.radiation);
  j.value("gas", tr.phases.gas);
  j.value("contacts", tr.phases.contacts);
  j.value("particles", tr.phases.particles);
  j.value("motion", tr.phases.motion);
  j.value("other", tr.phases.other);
  j.end_object();
  j.end_object();
}

void particles_section(JsonWriter& j, const Problem& p, const TransientResult& tr) {
  const Summary st = surface_stats(p);
  j.begin_object("particles");
  j.value("count", st.count);
  j.value("surface_T_mean_K", st.mean);
  j.value("surface_T_std_K", st.std);
  j.value("surface_T_min_K", st.min);
  j.value("surface_T_max_K", st.max);
  heat_object(j, "heat_last_step", tr.heat_last, "W");
  heat_object(j, "heat_last_window", tr.heat_window, "W");
  heat_object(j, "energy_run", tr.energy, "J");
  j.begin_object("outlet");
  j.value("count", tr.outlet_count);
  j.value("surface_T_mean_K", tr.outlet_mean_T);
  j.value("surface_T_std_K", tr.outlet_std_T);
  j.end_object();
  j.value("porosity_clamped_cells", p.coupling->clamped_cells());
  j.end_object();
}

void contacts_section(JsonWriter& j, const Problem& p, const TransientResult& tr) {
  j.begin_object("contacts");
  j.value("model", to_string(p.scene.contact.model));
  j.value("pairs", p.contact->pair_contacts());
  j.value("walls", p.contact->wall_contacts());
  j.value("searches", p.contact->searches());
  j.begin_object("wall_heat_last_step_W");
  for (int side = 0; side < n_sides; ++side) j.value(side_name(side), tr.walls_contact_last[side]);
  j.end_object();
  j.end_object();
}

void energy_run_section(JsonWriter& j, const Problem& p, const TransientResult& tr) {
  j.begin_object("energy_run");
  j.value("particle_enthalpy_change_J", tr.particle_enthalpy_change);
  j.value("recycled_out_J", tr.recycled_out);
  j.value("recycled_in_J", tr.recycled_in);
  j.value("particles_radiation_J", tr.energy.rad);
  j.value("particles_convection_J", tr.energy.conv);
  j.value("rte_lost_to_particles_J", tr.rte_particles);
  j.value("walls_net_J", tr.walls_net);
  j.value("medium_net_J", tr.medium_net);
  j.value("particles_contact_J", tr.energy.contact);
  double walls_contact = 0;
  for (double q : tr.walls_contact) walls_contact += q;
  j.value("walls_contact_J", walls_contact);
  // Shell integration: enthalpy change minus the heat put in (round-off).
  j.value("particle_balance_residual_J",
          tr.particle_enthalpy_change - (tr.energy.rad + tr.energy.conv + tr.energy.contact) + tr.recycled_out -
              tr.recycled_in);
  // Contact exchange: what the particles received plus what the walls received through
  // contacts (round-off with contact.linearization = "explicit"; O(dt) when implicit).
  if (p.contact) j.value("contact_imbalance_J", tr.energy.contact + walls_contact);
  // Radiation coupling: what the RTE lost to the particles minus what they received
  // (zero for the consistent reading with explicit coupling; docs/model.md).
  j.value("coupling_imbalance_J", tr.rte_particles - tr.energy.rad);
  // Gas coupling: what the gas gave up (its enthalpy balance) minus what the particles received
  // by convection; O(dt): the gas sees the particles at the start of its step, the particles
  // the gas of its last solve (docs/gas.md).
  if (p.gas->flows()) {
    j.value("gas_to_particles_J", tr.gas.to_particles_J);
    j.value("gas_coupling_imbalance_J", tr.gas.to_particles_J - tr.energy.conv);
  }
  j.end_object();
}

// The flowing gas: balances of the solution in force, the solver's effort, the last solve's
// residual history (one entry per outer iteration).
void gas_section(JsonWriter& j, const Problem& p, const RunInfo& info, const gas::GasSolveStats& last, int solves,
                 int iterations, double seconds, const GasRunStats* run = nullptr) {
  const gas::PorousFlow& f = *p.gas->flow();
  const gas::GasBalance b = f.balance();
  j.begin_object("gas");
  j.value("model", p.scene.gas.model);
  j.value("description", p.gas->description());
  j.value("mass_in_kg_s", b.mass_in);
  j.value("mass_out_kg_s", b.mass_out);
  j.value("mass_balance_relative", b.mass_relative);
  j.value("enthalpy_in_W", b.enthalpy_in);
  j.value("enthalpy_out_W", b.enthalpy_out);
  j.value("to_particles_W", b.to_particles);
  j.value("to_walls_W", b.to_walls);
  j.value("storage_W", b.storage);
  j.value("enthalpy_balance_relative", b.enthalpy_relative);
  j.value("pressure_drop_Pa", b.pressure_drop);
  j.value("solves", solves);
  j.value("iterations", iterations);
  j.value("last_iterations", last.iterations);
  j.value("converged", last.converged);
  j.value("seconds", seconds);
  j.value("backend", info.backend);  // the assembly's backend (the Eigen solvers are serial on both)
  j.value("threads", info.threads);
  if (run) {
    j.value("fallbacks", run->fallbacks);
    j.value("energy_updates", run->energy_updates);
    j.value("energy_iterations", run->energy_iterations);
    j.value("energy_seconds", run->energy_seconds);
  }
  j.begin_object("residual_history");
  std::vector<double> mom, mass, h;
  for (const auto& r : last.history) {
    mom.push_back(r.momentum);
    mass.push_back(r.mass);
    h.push_back(r.enthalpy);
  }
  j.array("momentum", mom);
  j.array("mass", mass);
  j.array("enthalpy", h);
  j.end_object();
  j.end_object();
}

// Cell-centred gas fields for the cell outputs: superficial velocity u, v, w [m/s], p_rgh [Pa], T_gas [K].
struct GasCellFields {
  std::array<std::vector<double>, 3> u;
  std::vector<double> p, T;
};
GasCellFields gas_cell_fields(const Problem& p) {
  GasCellFields g;
  const gas::GasFields& f = p.gas->flow()->fields();
  for (auto& u : g.u) u.resize(p.mesh.cells());
  for (std::size_t c = 0; c < p.mesh.cells(); ++c) {
    const auto v = f.cell_velocity(p.mesh, c);
    for (int a = 0; a < 3; ++a) g.u[a][c] = v[a];
  }
  g.p = f.p;
  g.T = f.T;
  return g;
}

// The porosity the gas saw: the particles' (AVM), or 1 without particles.
std::vector<double> gas_porosity(const Problem& p) {
  return p.coupling ? p.coupling->porosity() : std::vector<double>(p.mesh.cells(), 1.0);
}

}  // namespace

void write_summary_json(const std::filesystem::path& file, const Problem& p, const RunResult& r, const RunInfo& info,
                        const TransientResult* tr) {
  auto os = open(file);
  JsonWriter j(os);
  j.begin_object();
  j.value("granrad_version", info.version);
  j.value("scene", p.scene.source);
  j.value("title", p.scene.title);
  mesh_section(j, p);
  walls_section(j, r);
  radiation_section(j, p, r, info);
  energy_balance_section(j, r);
  if (p.gas->flows()) {
    if (tr) gas_section(j, p, info, tr->gas.last, tr->gas.solves, tr->gas.iterations, tr->gas.seconds, &tr->gas);
    else gas_section(j, p, info, r.gas, 1, r.gas.iterations, r.gas.seconds);
  }
  if (tr) {
    time_section(j, p, *tr);
    particles_section(j, p, *tr);
    if (p.contact) contacts_section(j, p, *tr);
    energy_run_section(j, p, *tr);
  }
  j.end_object();
  close(os, file);
}

void write_cells_csv(const std::filesystem::path& file, const Problem& p) {
  auto os = open(file);
  const Mesh& m = p.mesh;
  const auto& G = p.radiation->G();
  const bool gas = p.gas->flows();
  GasCellFields g;
  std::vector<double> phi;
  if (gas) {
    g = gas_cell_fields(p);
    phi = gas_porosity(p);
  }
  os << "i,j,k,x,y,z,G,absorption,emission,T" << (gas ? ",u,v,w,p,T_gas,porosity" : "") << "\n";
  char b[512];
  for (int k = 0; k < m.n(2); ++k)
    for (int j = 0; j < m.n(1); ++j)
      for (int i = 0; i < m.n(0); ++i) {
        const std::size_t c = m.index(i, j, k);
        std::snprintf(b, sizeof b, "%d,%d,%d,%.9g,%.9g,%.9g,%.12g,%.12g,%.12g,%.12g", i, j, k, m.centre(0, i),
                      m.centre(1, j), m.centre(2, k), G[c], p.absorption[c], p.emission[c], p.temperature[c]);
        os << b;
        if (gas) {
          std::snprintf(b, sizeof b, ",%.12g,%.12g,%.12g,%.12g,%.12g,%.12g", g.u[0][c], g.u[1][c], g.u[2][c], g.p[c],
                        g.T[c], phi[c]);
          os << b;
        }
        os << "\n";
      }
  close(os, file);
}

void write_cells_vtk(const std::filesystem::path& file, const Problem& p) {
  auto os = open(file);
  const Mesh& m = p.mesh;
  os << "# vtk DataFile Version 3.0\ngranrad cells: " << p.scene.source << "\nASCII\nDATASET RECTILINEAR_GRID\n";
  os << "DIMENSIONS " << m.n(0) + 1 << " " << m.n(1) + 1 << " " << m.n(2) + 1 << "\n";
  char b[64];
  for (int a = 0; a < 3; ++a) {
    os << "XYZ"[a] << "_COORDINATES " << m.n(a) + 1 << " double\n";
    for (double f : m.faces(a)) { std::snprintf(b, sizeof b, "%.12g\n", f); os << b; }
  }
  os << "CELL_DATA " << m.cells() << "\n";
  auto field = [&](const char* name, const std::vector<double>& v) {
    os << "SCALARS " << name << " double 1\nLOOKUP_TABLE default\n";
    for (double x : v) { std::snprintf(b, sizeof b, "%.12g\n", x); os << b; }
  };
  field("G", p.radiation->G());
  field("absorption", p.absorption);
  field("emission", p.emission);
  field("T", p.temperature);
  if (p.gas->flows()) {
    const GasCellFields g = gas_cell_fields(p);
    os << "VECTORS velocity double\n";
    for (std::size_t c = 0; c < m.cells(); ++c) {
      char v[128];
      std::snprintf(v, sizeof v, "%.12g %.12g %.12g\n", g.u[0][c], g.u[1][c], g.u[2][c]);
      os << v;
    }
    field("u", g.u[0]);
    field("v", g.u[1]);
    field("w", g.u[2]);
    field("p", g.p);
    field("T_gas", g.T);
    field("porosity", gas_porosity(p));
  } else if (p.coupling) {
    field("porosity", p.coupling->porosity());
  }
  close(os, file);
}

void write_particles_csv(const std::filesystem::path& file, const Problem& p) {
  auto os = open(file);
  os << "id,set,x,y,z,r,T_surface,T_surface_extrapolated,T_centre,Q_rad,Q_conv,Q_contact,passes\n";
  char b[512];
  for (std::size_t s = 0; s < p.particles.size(); ++s) {
    const auto& ps = p.particles[s];
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const double Text = p.shells[s]->surface_temperature(ps.r[i], &ps.T[i * ps.n_shell], ps.Q_eff[i]);
      std::snprintf(b, sizeof b, "%lld,%s,%.9g,%.9g,%.9g,%.9g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d\n", ps.id[i],
                    ps.name.c_str(), ps.x[i], ps.y[i], ps.z[i], ps.r[i], ps.surface_T(i), Text, ps.centre_T(i),
                    ps.Q_rad[i], ps.Q_conv[i], ps.Q_contact[i], ps.passes[i]);
      os << b;
    }
  }
  close(os, file);
}

void write_particles_vtk(const std::filesystem::path& file, const Problem& p) {
  auto os = open(file);
  std::size_t n = 0;
  for (const auto& ps : p.particles) n += ps.size();
  os << "# vtk DataFile Version 3.0\ngranrad particles: " << p.scene.source << "\nASCII\nDATASET POLYDATA\n";
  os << "POINTS " << n << " double\n";
  char b[128];
  for (const auto& ps : p.particles)
    for (std::size_t i = 0; i < ps.size(); ++i) {
      std::snprintf(b, sizeof b, "%.9g %.9g %.9g\n", ps.x[i], ps.y[i], ps.z[i]);
      os << b;
    }
  os << "VERTICES " << n << " " << 2 * n << "\n";
  for (std::size_t i = 0; i < n; ++i) os << "1 " << i << "\n";
  os << "POINT_DATA " << n << "\n";
  auto field = [&](const char* name, auto get) {
    os << "SCALARS " << name << " double 1\nLOOKUP_TABLE default\n";
    for (const auto& ps : p.particles)
      for (std::size_t i = 0; i < ps.size(); ++i) {
        std::snprintf(b, sizeof b, "%.10g\n", double(get(ps, i)));
        os << b;
      }
  };
  field("radius", [](const ParticleSet& ps, std::size_t i) { return ps.r[i]; });
  field("T_surface", [](const ParticleSet& ps, std::size_t i) { return ps.surface_T(i); });
  field("T_centre", [](const ParticleSet& ps, std::size_t i) { return ps.centre_T(i); });
  field("Q_rad", [](const ParticleSet& ps, std::size_t i) { return ps.Q_rad[i]; });
  field("Q_conv", [](const ParticleSet& ps, std::size_t i) { return ps.Q_conv[i]; });
  field("id", [](const ParticleSet& ps, std::size_t i) { return double(ps.id[i]); });
  close(os, file);
}

}  // namespace granrad
