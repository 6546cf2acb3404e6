#include "reference/driver/time_loop_steps.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "reference/core/constants.hpp"
#include "reference/core/error.hpp"
#include "reference/core/statistics.hpp"
#include "reference/mesh/mesh_loops.hpp"
#include "reference/particles/convection.hpp"
#include "reference/particles/shell_formulas.hpp"

namespace granrad {

namespace {

// Newton iteration of the implicit radiation term: converged when the linearisation
// temperature moves by less than this (relative) between iterations.
constexpr double newton_tolerance = 1e-10;
constexpr int newton_max_iterations = 50;

double particle_enthalpy(const Problem& p) {
  double h = 0;
  for (std::size_t s = 0; s < p.particles.size(); ++s) {
    const auto& ps = p.particles[s];
    for (std::size_t i = 0; i < ps.size(); ++i) h += p.shells[s]->enthalpy(ps.r[i], &ps.T[i * ps.n_shell]);
  }
  return h;
}

double mean_surface_T(const Problem& p) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& ps : p.particles)
    for (std::size_t i = 0; i < ps.size(); ++i, ++n) sum += ps.surface_T(i);
  return n ? sum / double(n) : 0.0;
}

// The surface temperature of the theta scheme over the step [K].
double theta_surface_T(const ParticleSet& ps, std::size_t i, double theta, double Ts_before) {
  return theta * ps.surface_T(i) + (1 - theta) * Ts_before;
}

MechanismHeat mean_rates(const MechanismHeat& e, double len) {
  return {e.rad / len, e.conv / len, e.conv_gain / len, e.conv_loss / len, e.contact / len};
}

// Lumped stability limit of the explicit contact exchange: dt <= 2 m c / H_i (a necessary
// condition, like the radiation guard).
void check_contact_stability(const ParticleSet& ps, std::size_t i, double Hi, double h, double t) {
  const double R = ps.r[i];
  const double mc = ps.material.density * ps.material.heat_capacity * 4.0 / 3.0 * pi * R * R * R;
  if (h * Hi > 2.0 * mc) {
    std::ostringstream msg;
    msg << "explicit contact conduction is unstable at this step: particle " << ps.id[i] << " of set '" << ps.name
        << "' at t = " << t << " s has contact conductances summing to " << Hi << " W/K, so dt = " << h
        << " s exceeds 2 m c / H = " << 2.0 * mc / Hi << " s; reduce time.dt or use contact.linearization = \"implicit\"";
    throw SolverError("contact", msg.str());
  }
}

// Contacts (Vargas & McCarthy; contact_coupling.hpp): Q = Q(T^n) - H_i (T_i - T_i^n) implicit
// in the particle's own temperature, neighbours at T^n; or Q(T^n) explicit.
void contact_term(const Problem& p, const LoopSettings& cfg, const LoopState& st, SetWork& w, std::size_t s,
                  std::size_t i) {
  const double Hi = p.contact->conductance(s, i);
  w.Q0k[i] = p.contact->heat(s, i) + (cfg.contact_implicit ? Hi * w.Ts_before[i] : 0.0);
  w.Hk[i] = cfg.contact_implicit ? Hi : 0.0;
  if (!cfg.contact_implicit) check_contact_stability(p.particles[s], i, Hi, st.h, st.t);
}

// The gas a particle sees: the state of its cell for a prescribed gas; for a flowing gas the
// AVM interpolation of the cell states with the particle's weights (Eq. 4).
GasState particle_gas(const Problem& p, const LoopSettings& cfg, const LoopState& st, std::size_t s, std::size_t i) {
  const auto& ps = p.particles[s];
  if (!cfg.gas_flows) return p.gas->state()[p.coupling->cell_of(ps.x[i], ps.y[i], ps.z[i])];
  const GasCells& gc = st.gas_cells;
  const ParticleCoupling& c = *p.coupling;
  GasState g;
  g.temperature = c.interpolate(s, i, gc.T);
  for (int a = 0; a < 3; ++a) g.velocity[a] = c.interpolate(s, i, gc.u[a]);
  g.conductivity = c.interpolate(s, i, gc.k);
  g.viscosity = c.interpolate(s, i, gc.mu);
  g.density = c.interpolate(s, i, gc.rho);
  g.heat_capacity = c.interpolate(s, i, gc.cp);
  return g;
}

// The convective film of a particle: Eq. 7's conductance A htc [W/K] with a fixed htc or
// Ranz-Marshall (Eqs. 8-10), and the gas temperature T_g [K] it exchanges with.
struct Film {
  double H = 0, Tg = 0;
};
Film convection_film(const Problem& p, const LoopSettings& cfg, const LoopState& st, std::size_t s, std::size_t i,
                     double Ts) {
  const Scene& sc = p.scene;
  const auto& ps = p.particles[s];
  const auto& spec = sc.particles[s];
  const double R = ps.r[i], A = 4.0 * pi * R * R;
  const GasState g = particle_gas(p, cfg, st, s, i);
  double htc = sc.convection.h;  // fixed
  if (sc.convection.model == ConvectionModel::ranz_marshall) {
    // A particle in a cell clamped to phi = 0 would divide by zero: floor at 1e-6.
    const double phi = std::max(p.coupling->particle_porosity(s, i), 1e-6);
    const double u = convection::slip(g.velocity, spec.velocity, phi, sc.convection.velocity == SlipVelocity::interstitial);
    const double Re = convection::reynolds(g.density, 2 * R, u, g.viscosity);
    const double Pr = convection::prandtl(g.heat_capacity, g.viscosity, g.conductivity);
    double Nu = convection::ranz_marshall_nu(Re, Pr);                             // Eq. 8
    if (sc.convection.packing_correction) Nu *= convection::packing_factor(phi);  // Eq. 10
    htc = convection::htc(Nu, g.conductivity, R);                                 // Eq. 9
  }
  // Eq. 7: A h (T_g - T_p) = A h T_g - A h T_p. With surface = "series" the film
  // conductance A h acts at r = R, in series with the outer half shell C_s.
  double Hc = A * htc;
  if (cfg.series_film) {
    const double Cs = shell::surface_conductance(ps.n_shell, R / ps.n_shell, spec.material.conductivity(Ts));
    Hc = Hc * Cs / (Cs + Hc);
  }
  return {Hc, g.temperature};
}

void convection_term(const Problem& p, const LoopSettings& cfg, const LoopState& st, SetWork& w, std::size_t s,
                     std::size_t i) {
  const Film f = convection_film(p, cfg, st, s, i, w.Ts_before[i]);
  w.Q0c[i] = f.H * f.Tg;
  w.Hc[i] = f.H;
}

// A particle-resolved model's net heat Q^n [W] at the surface temperature T^n of its solve,
// as Q0 - H T: explicit (H = 0), or with the particle's own emission linearised,
// Q ~ Q^n - 4 eps A sigma T^n^3 (T - T^n), which leaves the steady state unchanged.
void resolved_radiation_term(const Problem& p, const LoopSettings& cfg, std::size_t s, std::size_t i, double& Q0,
                             double& H) {
  std::size_t k = i;
  for (std::size_t q = 0; q < s; ++q) k += p.particles[q].size();
  const auto& ps = p.particles[s];
  const double Q = p.radiation->particle_heat()[k], Tn = p.radiation->particle_temperature()[k];
  H = cfg.implicit ? 4.0 * ps.material.emissivity * 4.0 * pi * ps.r[i] * ps.r[i] * sigma_sb * Tn * Tn * Tn : 0.0;
  Q0 = Q + H * Tn;
}

// Eq. 18 linearised about T_lin for every particle of set s, and the total surface heat.
void radiation_terms(const Problem& p, const LoopSettings& cfg, SetWork& w, std::size_t s) {
  const auto& ps = p.particles[s];
  const bool resolved = cfg.radiation_on && p.radiation->resolves_particles();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    w.Q0r[i] = w.Hr[i] = 0;
    if (resolved && ps.active[i])
      resolved_radiation_term(p, cfg, s, i, w.Q0r[i], w.Hr[i]);
    else if (cfg.radiation_on && ps.active[i])
      p.coupling->radiation_heat(p.particles, s, i, p.radiation->G(), cfg.consistent, cfg.implicit, w.T_lin[i], w.Q0r[i],
                                 w.Hr[i]);
    w.Q0[i] = w.Q0r[i] + w.Q0c[i] + w.Q0k[i];
    w.H[i] = w.Hr[i] + w.Hc[i] + w.Hk[i];
  }
}

// Without recycling a particle whose centre leaves the box is frozen there: it counts as
// having left through the outlet and exchanges no more heat. Returns whether it was frozen.
bool freeze_if_outside(const Mesh& m, ParticleSet& ps, std::size_t i, double t_exit, std::vector<Exit>& exits) {
  const std::array<double, 3> c = ps.centre(i);
  bool inside = true;
  for (int a = 0; a < 3; ++a) inside = inside && c[a] >= m.lo(a) && c[a] <= m.hi(a);
  if (inside) return false;
  ps.active[i] = 0;
  exits.push_back({t_exit, ps.surface_T(i)});
  ps.Q_rad[i] = ps.Q_conv[i] = ps.Q_contact[i] = 0;
  return true;
}

// A particle past the outlet re-enters through the inlet at the inlet temperature (all
// shells), keeping its id. Returns whether it was recycled.
bool recycle_if_out(Problem& p, const LoopSettings& cfg, LoopState& st, std::size_t s, std::size_t i) {
  auto& ps = p.particles[s];
  const auto& v = p.scene.particles[s].velocity;
  const int axis = cfg.axis;
  double* c = axis == 0 ? &ps.x[i] : axis == 1 ? &ps.y[i] : &ps.z[i];
  const bool out = v[axis] > 0 ? *c > p.mesh.hi(axis) : *c < p.mesh.lo(axis);
  if (!out) return false;
  double* T = &ps.T[i * ps.n_shell];
  st.exits.push_back({st.t + st.h, ps.surface_T(i)});
  st.res.recycled_out += p.shells[s]->enthalpy(ps.r[i], T);
  *c += v[axis] > 0 ? -cfg.length : cfg.length;
  for (int k = 0; k < ps.n_shell; ++k) T[k] = p.scene.motion.inlet_temperature;
  st.work[s].dTs_dt[i] = 0;  // a new particle: no rate to extrapolate
  st.res.recycled_in += p.shells[s]->enthalpy(ps.r[i], T);
  ++ps.passes[i];
  return true;
}

// Closes the window ending at st.t: its means, and the steady measure against the previous one.
void close_window(const Problem& p, const LoopSettings& cfg, LoopState& st) {
  TransientResult& res = st.res;
  SteadyWindows& win = st.windows;
  res.previous_window_mean_T = res.last_window_mean_T;
  res.last_window_mean_T = win.sum / (st.t - win.start);
  const double len = st.t - win.start;
  res.heat_window = mean_rates(win.energy, len);
  double change = std::abs(res.last_window_mean_T - res.previous_window_mean_T);
  if (cfg.steady_max) {
    // The largest change of a particle's own window mean between consecutive windows.
    std::vector<double> now;
    for (std::size_t s = 0; s < p.particles.size(); ++s)
      for (std::size_t i = 0; i < p.particles[s].size(); ++i) {
        now.push_back(st.work[s].window_sum[i] / len);
        st.work[s].window_sum[i] = 0;
      }
    change = 0;
    if (win.previous.size() == now.size())
      for (std::size_t k = 0; k < now.size(); ++k) change = std::max(change, std::abs(now[k] - win.previous[k]));
    win.previous = std::move(now);
  }
  res.last_window_change = change;
  ++win.done;
  win.sum = 0;
  win.start = st.t;
  win.energy = {};
  if (p.scene.time.until_steady && win.done >= 2 && change < p.scene.time.steady_tolerance) res.steady = true;
}

// Surface temperature of the particles as they left, over the last window (or over the whole
// run if none left in it): count, mean and standard deviation.
void outlet_statistics(const std::vector<Exit>& exits, double t, TransientResult& res) {
  std::vector<double> sel;
  for (const auto& e : exits)
    if (e.t > t - res.window) sel.push_back(e.T);
  if (sel.empty())
    for (const auto& e : exits) sel.push_back(e.T);
  res.outlet_count = sel.size();
  if (sel.empty()) return;
  const Summary s = summarize(sel);
  res.outlet_mean_T = s.mean;
  res.outlet_std_T = s.std;
}

}  // namespace

void SetWork::resize(std::size_t n, int n_shell) {
  for (auto* v : {&Q0, &H, &Q0r, &Hr, &Q0c, &Hc, &Q0k, &Hk, &Ts_before, &T_lin, &dTs_dt, &window_sum}) v->assign(n, 0.0);
  T_start.assign(n * std::size_t(n_shell), 0.0);
}

LoopSettings loop_settings(const Problem& p) {
  const Scene& sc = p.scene;
  const Mesh& m = p.mesh;
  LoopSettings cfg;
  cfg.radiation_on = p.radiation->radiates();
  cfg.consistent = sc.coupling.eq18 == Eq18Reading::consistent;
  cfg.implicit = sc.coupling.linearization != RadiationLinearization::explicit_;
  cfg.newton = sc.coupling.linearization == RadiationLinearization::implicit;
  cfg.convection_on = sc.convection.model != ConvectionModel::none;
  cfg.series_film = sc.convection.surface == FilmSurface::series;
  cfg.contact_on = p.contact != nullptr;
  cfg.contact_implicit = sc.contact.linearization == ContactLinearization::implicit;
  cfg.steady_max = sc.time.steady_measure == SteadyMeasure::max;
  cfg.gas_flows = p.gas->flows();
  cfg.gas_every = p.gas->solve_every();
  cfg.gas_energy_every = p.gas->energy_every();
  double speed = 0;
  for (const auto& spec : sc.particles) {
    for (int a = 0; a < 3; ++a)
      if (spec.velocity[a] != 0) {
        cfg.axis = a;
        speed = std::max(speed, std::abs(spec.velocity[a]));
      }
    cfg.relative_motion = cfg.relative_motion || spec.velocity != sc.particles[0].velocity;
  }
  cfg.length = cfg.axis >= 0 ? m.hi(cfg.axis) - m.lo(cfg.axis) : 0.0;
  // Default window: one residence time L/|u_p|, or end/10 without motion.
  cfg.window = sc.time.steady_window > 0 ? sc.time.steady_window : (speed > 0 ? cfg.length / speed : sc.time.end / 10);
  return cfg;
}

LoopState initial_state(const Problem& p, const LoopSettings& cfg) {
  LoopState st;
  st.res.window = cfg.window;
  st.work.resize(p.particles.size());
  for (std::size_t s = 0; s < p.particles.size(); ++s) st.work[s].resize(p.particles[s].size(), p.particles[s].n_shell);
  st.T_theta_flat.assign(cfg.contact_on ? p.contact->size() : 0, 0.0);
  st.outputs = p.scene.time.output_times;
  std::sort(st.outputs.begin(), st.outputs.end());
  st.enthalpy_start = particle_enthalpy(p);
  if (cfg.gas_flows) fill_gas_cells(p, st.gas_cells);
  return st;
}

void begin_step(const Problem& p, LoopState& st) {
  st.h = std::min(p.scene.time.dt, p.scene.time.end - st.t);
  st.rate = {};
}

ParticleSurfaces particle_surfaces(const Problem& p) {
  ParticleSurfaces ps;
  for (const auto& set : p.particles)
    for (std::size_t i = 0; i < set.size(); ++i) {
      ps.centre.push_back(set.centre(i));
      ps.r.push_back(set.r[i]);
      ps.T.push_back(set.surface_T(i));
      ps.eps.push_back(set.material.emissivity);
      ps.active.push_back(set.active[i] ? 1 : 0);
    }
  return ps;
}

void solve_radiation(Problem& p, const LoopSettings& cfg, TransientResult& res) {
  p.a_total = p.absorption;
  p.E_total = p.emission;
  if (p.radiation->resolves_particles()) {
    // The particles' own surfaces instead of their cell sources (Eqs. 16-17), in vacuum.
    for (double a : p.absorption)
      if (a != 0)
        throw SolverError("radiation", "a particle-resolved radiation model needs a transparent medium (absorption 0)");
    res.radiation = p.radiation->solve_particles(particle_surfaces(p));
  } else {
    p.coupling->add_radiation_sources(p.particles, cfg.consistent, p.a_total, p.E_total);
    res.radiation = p.radiation->solve(p.a_total, p.E_total);
  }
  ++res.radiation_solves;
  res.radiation_iterations += res.radiation.iterations;
}

void account_radiation(const Problem& p, LoopState& st) {
  const Mesh& m = p.mesh;
  const auto& G = p.radiation->G();
  const double walls = wall_radiation(m, *p.radiation).Q_net;
  double medium = 0, parts = 0;
  for_each_cell(m, [&](std::size_t c, int i, int j, int k) {
    const double V = m.volume(i, j, k);
    medium += (p.absorption[c] * G[c] - p.emission[c]) * V;
    parts += ((p.a_total[c] - p.absorption[c]) * G[c] - (p.E_total[c] - p.emission[c])) * V;
  });
  if (p.radiation->resolves_particles())
    for (double Q : p.radiation->particle_heat()) parts += Q;
  st.res.walls_net += walls * st.h;
  st.res.medium_net += medium * st.h;
  st.res.rte_particles += parts * st.h;
}

void surface_heat_terms(const Problem& p, const LoopSettings& cfg, LoopState& st, std::size_t s) {
  const auto& ps = p.particles[s];
  SetWork& w = st.work[s];
  for (std::size_t i = 0; i < ps.size(); ++i) {
    w.Ts_before[i] = ps.surface_T(i);
    w.T_lin[i] = w.Ts_before[i];
    w.Q0c[i] = w.Hc[i] = w.Q0k[i] = w.Hk[i] = 0;
    if (!ps.active[i]) continue;
    if (cfg.contact_on) contact_term(p, cfg, st, w, s, i);
    if (cfg.convection_on) convection_term(p, cfg, st, w, s, i);
  }
}

void check_radiation_stability(const Problem& p, const LoopSettings& cfg, const LoopState& st, std::size_t s) {
  // Explicit coupling: the lumped radiative relaxation e' = (1 - dt/tau) e is unstable
  // for dt > 2 tau, tau = m c / (4 eps A phi sigma T^3) (docs/verification.md): stop
  // rather than produce a bounded but meaningless oscillation. (A necessary condition:
  // a sphere with a large Biot number can oscillate already below it.)
  const auto& ps = p.particles[s];
  const double eps = ps.material.emissivity, rc = ps.material.density * ps.material.heat_capacity;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!ps.active[i]) continue;
    // tau at the particle's radiative equilibrium in the current field,
    // sigma T_eq^4 = (phi G)_p/(4 phi_p): the fixed point whose stability decides.
    const double R = ps.r[i], phi = p.coupling->particle_porosity(s, i);
    const double phiG = cfg.consistent ? p.coupling->interpolate_phi(s, i, p.radiation->G())
                                       : phi * p.coupling->interpolate(s, i, p.radiation->G());
    if (!(phi > 0) || !(phiG > 0)) continue;
    const double T = std::pow(phiG / (4.0 * phi * sigma_sb), 0.25);
    const double tau = rc * R / (3.0 * 4.0 * eps * phi * sigma_sb * T * T * T);  // m c / (4 eps A phi sigma T^3)
    if (st.h > 2.0 * tau) {
      std::ostringstream msg;
      msg << "explicit radiation coupling is unstable at this step: particle " << ps.id[i] << " of set '" << ps.name
          << "' at t = " << st.t << " s has a radiative time constant tau = " << tau << " s (at its equilibrium temperature "
          << T << " K), and dt = " << st.h << " s > 2 tau; reduce time.dt or use radiation.linearization = \"implicit\"";
      throw SolverError("particles", msg.str());
    }
  }
}

void update_shells(Problem& p, const LoopSettings& cfg, LoopState& st, std::size_t s) {
  auto& ps = p.particles[s];
  SetWork& w = st.work[s];
  const double theta = p.shells[s]->theta();
  const bool iterate = cfg.newton && cfg.radiation_on;
  if (iterate) {
    w.T_start = ps.T;  // same size: no allocation
    // First guess: the theta-weighted surface temperature extrapolated at the last step's rate.
    // Newton then starts O(h^2) rather than O(h) from the step's solution and needs about two
    // iterations fewer to the same tolerance; the converged step does not depend on the guess.
    for (std::size_t i = 0; i < ps.size(); ++i) w.T_lin[i] = w.Ts_before[i] + theta * st.h * w.dTs_dt[i];
  }
  // Radiation is linearised about T_lin; "implicit" iterates T_lin to the step's own
  // (theta-weighted) surface temperature, i.e. solves the nonlinear step exactly.
  for (int it = 1;; ++it) {
    radiation_terms(p, cfg, w, s);
    p.shells[s]->step(st.h, ps.size(), ps.r.data(), w.Q0.data(), w.H.data(), ps.T.data(), ps.Q_eff.data());
    if (!iterate) break;
    double change = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const double Tth = theta_surface_T(ps, i, theta, w.Ts_before[i]);
      change = std::max(change, std::abs(Tth - w.T_lin[i]) / std::max(Tth, 1e-300));
      w.T_lin[i] = Tth;
    }
    st.res.newton_iterations_max = std::max(st.res.newton_iterations_max, it);
    ++st.res.newton_iterations;
    if (change <= newton_tolerance) break;
    if (it == newton_max_iterations || !std::isfinite(change)) {
      std::ostringstream msg;
      msg << "the implicit radiation coupling did not converge in " << it << " Newton iterations at t = " << st.t
          << " s (relative change " << change << "): reduce time.dt";
      throw SolverError("particles", msg.str());
    }
    ps.T = w.T_start;
  }
}

void check_and_account(Problem& p, const LoopSettings& cfg, LoopState& st, std::size_t s) {
  auto& ps = p.particles[s];
  SetWork& w = st.work[s];
  const double theta = p.shells[s]->theta();
  MechanismHeat& rate = st.rate;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    for (int k = 0; k < ps.n_shell; ++k) {
      const double T = ps.T[i * ps.n_shell + k];
      if (!std::isfinite(T) || T <= 0) {
        std::ostringstream msg;
        msg << "particle " << ps.id[i] << " of set '" << ps.name << "' reached T = " << T << " K in shell " << k
            << " at t = " << st.t + st.h << " s (step " << st.step + 1 << "); the time step " << st.h
            << " s is too large for " << (cfg.implicit ? "this coupling" : "the explicit radiation coupling")
            << ": reduce time.dt" << (cfg.implicit ? "" : " or use radiation.linearization = \"implicit\"");
        throw SolverError("particles", msg.str());
      }
    }
    // The heat each mechanism delivered in the step, at the scheme's surface temperature.
    const double Tth = theta_surface_T(ps, i, theta, w.Ts_before[i]);
    w.dTs_dt[i] = (ps.surface_T(i) - w.Ts_before[i]) / st.h;
    ps.Q_rad[i] = w.Q0r[i] - w.Hr[i] * Tth;
    ps.Q_conv[i] = w.Q0c[i] - w.Hc[i] * Tth;
    ps.Q_contact[i] = w.Q0k[i] - w.Hk[i] * Tth;
    if (cfg.contact_on) st.T_theta_flat[p.contact->flat_index(s, i)] = cfg.contact_implicit ? Tth : w.Ts_before[i];
    rate.contact += ps.Q_contact[i];
    rate.rad += ps.Q_rad[i];
    rate.conv += ps.Q_conv[i];
    (ps.Q_conv[i] >= 0 ? rate.conv_gain : rate.conv_loss) += ps.Q_conv[i];
  }
}

void wall_contact_heat(const Problem& p, LoopState& st) {
  const auto qw = p.contact->wall_heat_at(st.T_theta_flat);
  for (int side = 0; side < n_sides; ++side) {
    st.res.walls_contact[side] += qw[side] * st.h;
    st.res.walls_contact_last[side] = qw[side];
  }
}

void integrate_heat(LoopState& st) {
  st.res.heat_last = st.rate;
  for (MechanismHeat* e : {&st.res.energy, &st.windows.energy}) {
    e->rad += st.rate.rad * st.h;
    e->conv += st.rate.conv * st.h;
    e->conv_gain += st.rate.conv_gain * st.h;
    e->conv_loss += st.rate.conv_loss * st.h;
    e->contact += st.rate.contact * st.h;
  }
  st.res.gas.to_particles_J += st.gas_to_particles * st.h;
}

void move_particles(Problem& p, const LoopSettings& cfg, LoopState& st) {
  const bool recycle = p.scene.motion.recycle && cfg.axis >= 0;
  bool network_changed = cfg.relative_motion;
  for (std::size_t s = 0; s < p.particles.size(); ++s) {
    auto& ps = p.particles[s];
    const auto& v = p.scene.particles[s].velocity;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.active[i]) continue;
      ps.x[i] += v[0] * st.h;
      ps.y[i] += v[1] * st.h;
      ps.z[i] += v[2] * st.h;
      const bool changed = recycle ? recycle_if_out(p, cfg, st, s, i) : freeze_if_outside(p.mesh, ps, i, st.t + st.h, st.exits);
      network_changed = network_changed || changed;
    }
  }
  if (cfg.contact_on && network_changed) p.contact->rebuild(p.particles);
}

double update_windows(const Problem& p, const LoopSettings& cfg, LoopState& st) {
  const double meanT = mean_surface_T(p);
  st.windows.sum += meanT * st.h;
  if (cfg.steady_max)
    for (std::size_t s = 0; s < p.particles.size(); ++s)
      for (std::size_t i = 0; i < p.particles[s].size(); ++i) st.work[s].window_sum[i] += p.particles[s].surface_T(i) * st.h;
  if (st.t - st.windows.start >= st.res.window * (1 - 1e-9)) close_window(p, cfg, st);
  return meanT;
}

void report(const TransientHooks& hooks, const Problem& p, double meanT, LoopState& st) {
  if (hooks.progress) hooks.progress(st.t, p.scene.time.end, meanT);
  while (st.next_output < st.outputs.size() && st.outputs[st.next_output] <= st.t * (1 + 1e-12)) {
    if (hooks.snapshot) hooks.snapshot(st.t);
    ++st.next_output;
  }
}

void finish(const Problem& p, LoopState& st) {
  TransientResult& res = st.res;
  if (st.windows.done == 0) {  // run shorter than a window: report the whole run
    res.last_window_mean_T = st.windows.sum / std::max(st.t - st.windows.start, 1e-300);
    res.heat_window = mean_rates(st.windows.energy, std::max(st.t - st.windows.start, 1e-300));
  }
  res.time = st.t;
  res.particle_enthalpy_change = particle_enthalpy(p) - st.enthalpy_start;
  outlet_statistics(st.exits, st.t, res);
}

void solve_gas(Problem& p, const LoopSettings& cfg, LoopState& st, bool energy_only) {
  const Mesh& m = p.mesh;
  const ParticleCoupling& c = *p.coupling;
  gas::PorousMedium& md = st.medium;
  md.resize(m);
  md.porosity = c.porosity();
  std::vector<std::array<double, 3>> set_velocity;
  for (const auto& spec : p.scene.particles) set_velocity.push_back(spec.velocity);
  c.cell_particle_stats(p.particles, set_velocity, md.diameter, md.particle_velocity);
  // S_h = -(the particles' Eq. 7) = sum_p w_pc H_p (T_p - T_g): Sc = sum w H T_p, Sp = sum w H,
  // with each particle's film at the gas state in force and its surface temperature now.
  std::vector<std::vector<double>> HT(p.particles.size()), H(p.particles.size());
  for (std::size_t s = 0; s < p.particles.size(); ++s) {
    const auto& ps = p.particles[s];
    HT[s].assign(ps.size(), 0.0);
    H[s].assign(ps.size(), 0.0);
    if (!cfg.convection_on) continue;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.active[i]) continue;
      const double Ts = ps.surface_T(i);
      const Film f = convection_film(p, cfg, st, s, i, Ts);
      H[s][i] = f.H;
      HT[s][i] = f.H * Ts;
    }
  }
  c.distribute(p.particles, HT, md.Sc);
  c.distribute(p.particles, H, md.Sp);
  GasRunStats& g = st.res.gas;
  // A failed gas solve names when it happened (the solver's message names the equation).
  auto when = [&](const SolverError& e) {
    char b[96];
    std::snprintf(b, sizeof b, " (at t = %.6g s, particle step %d)", st.t, st.step);
    std::string m = e.what();
    const std::string prefix = "gas: ";
    if (m.rfind(prefix, 0) == 0) m = m.substr(prefix.size());
    return SolverError("gas", m + b);
  };
  if (energy_only) {
    GasAdvance r;
    try {
      r = p.gas->update_energy(md);
    } catch (const SolverError& e) {
      throw when(e);
    }
    ++g.energy_updates;
    g.energy_iterations += r.stats.iterations;
    g.energy_seconds += r.stats.seconds;
    st.gas_to_particles = p.gas->flow()->balance().to_particles;
    fill_gas_cells(p, st.gas_cells);
    return;
  }
  // The interval this solve stands for: since the last one, or for the first the one ahead.
  const double elapsed = st.step == 0 ? st.h * cfg.gas_every : st.t - st.gas_time;
  GasAdvance r;
  try {
    r = p.gas->advance(md, elapsed);
  } catch (const SolverError& e) {
    throw when(e);
  }
  st.gas_time = st.t;
  ++g.solves;
  if (r.fallback) ++g.fallbacks;
  g.iterations += r.stats.iterations;
  g.iterations_max = std::max(g.iterations_max, r.stats.iterations);
  g.seconds += r.stats.seconds;
  g.converged = r.stats.converged;
  g.last = r.stats;
  st.gas_to_particles = p.gas->flow()->balance().to_particles;
  fill_gas_cells(p, st.gas_cells);
}

void fill_gas_cells(const Problem& p, GasCells& gc) {
  const auto& state = p.gas->state();
  const std::size_t n = state.size();
  gc.T.resize(n);
  for (auto& u : gc.u) u.resize(n);
  gc.k.resize(n);
  gc.mu.resize(n);
  gc.rho.resize(n);
  gc.cp.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    gc.T[c] = state[c].temperature;
    for (int a = 0; a < 3; ++a) gc.u[a][c] = state[c].velocity[a];
    gc.k[c] = state[c].conductivity;
    gc.mu[c] = state[c].viscosity;
    gc.rho[c] = state[c].density;
    gc.cp[c] = state[c].heat_capacity;
  }
}

}  // namespace granrad
