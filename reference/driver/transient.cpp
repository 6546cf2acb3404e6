#include "reference/driver/transient.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "reference/core/constants.hpp"
#include "reference/core/error.hpp"
#include "reference/particles/convection.hpp"
#include "reference/particles/shell_formulas.hpp"

namespace granrad {

namespace {

// Per-set work arrays, allocated once per run.
struct SetWork {
  std::vector<double> Q0, H, Q0r, Hr, Q0c, Hc, Q0k, Hk, Ts_before, T_lin, T_start, window_sum;
  void resize(std::size_t n, int n_shell) {
    for (auto* v : {&Q0, &H, &Q0r, &Hr, &Q0c, &Hc, &Q0k, &Hk, &Ts_before, &T_lin, &window_sum}) v->assign(n, 0.0);
    T_start.assign(n * std::size_t(n_shell), 0.0);
  }
};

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

}  // namespace

TransientResult run_transient(Problem& p, const TransientHooks& hooks) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scene& sc = p.scene;
  const Mesh& m = p.mesh;
  TransientResult res;
  const bool radiation_on = sc.radiation_model != "none";
  const bool consistent = sc.coupling.eq18 == "consistent";
  const bool implicit = sc.coupling.linearization != "explicit";
  const bool newton = sc.coupling.linearization == "implicit";
  const bool convection_on = sc.convection.model != "none";
  const bool series_film = sc.convection.surface == "series";
  const bool contact_on = p.contact != nullptr;
  const bool contact_implicit = sc.contact.linearization == "implicit";
  const bool steady_max = sc.time.steady_measure == "max";
  const double dt = sc.time.dt;

  // Motion axis and residence time.
  int axis = -1;
  double speed = 0;
  for (const auto& spec : sc.particles)
    for (int a = 0; a < 3; ++a)
      if (spec.velocity[a] != 0) {
        axis = a;
        speed = std::max(speed, std::abs(spec.velocity[a]));
      }
  const double length = axis >= 0 ? m.hi(axis) - m.lo(axis) : 0.0;
  res.window = sc.time.steady_window > 0 ? sc.time.steady_window : (speed > 0 ? length / speed : sc.time.end / 10);

  std::vector<SetWork> work(p.particles.size());
  for (std::size_t s = 0; s < p.particles.size(); ++s) work[s].resize(p.particles[s].size(), p.particles[s].n_shell);
  struct Exit { double t, T; };
  std::vector<Exit> exits;

  const double H_start = particle_enthalpy(p);
  double window_sum = 0, window_start = 0;
  int window_steps = 0, windows_done = 0;
  MechanismHeat window_energy;
  std::vector<double> T_theta_flat(contact_on ? p.contact->size() : 0);  // for the walls' contact heat
  std::vector<double> window_prev;  // per-particle window means of the previous window ("max")
  bool relative_motion = false;     // sets moving at different velocities: search every step
  for (const auto& spec : sc.particles) relative_motion = relative_motion || spec.velocity != sc.particles[0].velocity;
  std::vector<double> outputs = sc.time.output_times;
  std::sort(outputs.begin(), outputs.end());
  std::size_t next_output = 0;

  double t = 0;
  for (int step = 0; t < sc.time.end * (1 - 1e-12); ++step) {
    const double h = std::min(dt, sc.time.end - t);
    p.coupling->update_geometry(p.particles);

    // 2. Radiation with the particles' sources (Eqs. 14-17).
    if (radiation_on && step % sc.coupling.every == 0) {
      p.a_total = p.absorption;
      p.E_total = p.emission;
      p.coupling->add_radiation_sources(p.particles, consistent, p.a_total, p.E_total);
      res.radiation = p.radiation->solve(p.a_total, p.E_total);
      ++res.radiation_solves;
      res.radiation_iterations += res.radiation.iterations;
    }
    if (radiation_on) {
      // Energy bookkeeping of the radiation field in force during this step.
      const auto& G = p.radiation->G();
      double walls = 0, medium = 0, parts = 0;
      for (int side = 0; side < n_sides; ++side) {
        const auto ab = Mesh::side_axes(side);
        for (int ib = 0; ib < m.n(ab[1]); ++ib)
          for (int ia = 0; ia < m.n(ab[0]); ++ia) {
            const std::size_t f = ia + std::size_t(m.n(ab[0])) * ib;
            walls += (p.radiation->q_in(side)[f] - p.radiation->q_out(side)[f]) * m.face_area(side, ia, ib);
          }
      }
      for (int k = 0; k < m.n(2); ++k)
        for (int j = 0; j < m.n(1); ++j)
          for (int i = 0; i < m.n(0); ++i) {
            const std::size_t c = m.index(i, j, k);
            const double V = m.volume(i, j, k);
            medium += (p.absorption[c] * G[c] - p.emission[c]) * V;
            parts += ((p.a_total[c] - p.absorption[c]) * G[c] - (p.E_total[c] - p.emission[c])) * V;
          }
      res.walls_net += walls * h;
      res.medium_net += medium * h;
      res.rte_particles += parts * h;
    }

    // Contact conduction at the start of the step: conductances at T^n, Q_contact(T^n), H_i.
    if (contact_on) p.contact->update(p.particles);

    // 3-4. Surface heat, linear in T_p, and the shell update.
    MechanismHeat rate;
    for (std::size_t s = 0; s < p.particles.size(); ++s) {
      auto& ps = p.particles[s];
      auto& w = work[s];
      const auto& spec = sc.particles[s];
      const double theta = p.shells[s]->theta();
      for (std::size_t i = 0; i < ps.size(); ++i) {
        w.Ts_before[i] = ps.surface_T(i);
        w.T_lin[i] = w.Ts_before[i];
        w.Q0c[i] = w.Hc[i] = w.Q0k[i] = w.Hk[i] = 0;
        if (contact_on && ps.active[i]) {
          // Contacts (Vargas & McCarthy; contact_coupling.hpp): Q = Q(T^n) - H_i (T_i - T_i^n)
          // implicit in the particle's own temperature, neighbours at T^n; or Q(T^n) explicit.
          const double Hi = p.contact->conductance(s, i);
          w.Q0k[i] = p.contact->heat(s, i) + (contact_implicit ? Hi * w.Ts_before[i] : 0.0);
          w.Hk[i] = contact_implicit ? Hi : 0.0;
          if (!contact_implicit) {
            // Lumped stability limit of the explicit exchange: dt <= 2 m c / H_i (a necessary
            // condition, like the radiation guard below).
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
        }
        if (convection_on && ps.active[i]) {
          const double R = ps.r[i], A = 4.0 * pi * R * R;
          const GasState& g = p.gas[p.coupling->cell_of(ps.x[i], ps.y[i], ps.z[i])];
          double htc = sc.convection.h;  // fixed
          if (sc.convection.model == "ranz_marshall") {
            // A particle in a cell clamped to phi = 0 would divide by zero: floor at 1e-6.
            const double phi = std::max(p.coupling->particle_porosity(s, i), 1e-6);
            const double u = convection::slip(g.velocity, spec.velocity, phi, sc.convection.velocity == "interstitial");
            const double Re = convection::reynolds(g.density, 2 * R, u, g.viscosity);
            const double Pr = convection::prandtl(g.heat_capacity, g.viscosity, g.conductivity);
            double Nu = convection::ranz_marshall_nu(Re, Pr);                  // Eq. 8
            if (sc.convection.packing_correction) Nu *= convection::packing_factor(phi);  // Eq. 10
            htc = convection::htc(Nu, g.conductivity, R);                       // Eq. 9
          }
          // Eq. 7: A h (T_g - T_p) = A h T_g - A h T_p. With surface = "series" the film
          // conductance A h acts at r = R, in series with the outer half shell C_s.
          double Hc = A * htc;
          if (series_film) {
            const double Cs = shell::surface_conductance(ps.n_shell, R / ps.n_shell, spec.material.conductivity(w.Ts_before[i]));
            Hc = Hc * Cs / (Cs + Hc);
          }
          w.Q0c[i] = Hc * g.temperature;
          w.Hc[i] = Hc;
        }
      }
      if (!implicit && radiation_on) {
        // Explicit coupling: the lumped radiative relaxation e' = (1 - dt/tau) e is unstable
        // for dt > 2 tau, tau = m c / (4 eps A phi sigma T^3) (docs/verification.md): stop
        // rather than produce a bounded but meaningless oscillation. (A necessary condition:
        // a sphere with a large Biot number can oscillate already below it.)
        const double eps = ps.material.emissivity, rc = ps.material.density * ps.material.heat_capacity;
        for (std::size_t i = 0; i < ps.size(); ++i) {
          if (!ps.active[i]) continue;
          // tau at the particle's radiative equilibrium in the current field,
          // sigma T_eq^4 = (phi G)_p/(4 phi_p): the fixed point whose stability decides.
          const double R = ps.r[i], phi = p.coupling->particle_porosity(s, i);
          const double phiG = consistent ? p.coupling->interpolate_phi(s, i, p.radiation->G())
                                         : phi * p.coupling->interpolate(s, i, p.radiation->G());
          if (!(phi > 0) || !(phiG > 0)) continue;
          const double T = std::pow(phiG / (4.0 * phi * sigma_sb), 0.25);
          const double tau = rc * R / (3.0 * 4.0 * eps * phi * sigma_sb * T * T * T);  // m c / (4 eps A phi sigma T^3)
          if (h > 2.0 * tau) {
            std::ostringstream msg;
            msg << "explicit radiation coupling is unstable at this step: particle " << ps.id[i] << " of set '"
                << ps.name << "' at t = " << t << " s has a radiative time constant tau = " << tau
                << " s (at its equilibrium temperature " << T << " K), and dt = " << h << " s > 2 tau; reduce time.dt or use radiation.linearization = \"implicit\"";
            throw SolverError("particles", msg.str());
          }
        }
      }
      if (newton && radiation_on) w.T_start = ps.T;  // same size: no allocation
      // Radiation is linearised about T_lin; "implicit" iterates T_lin to the step's own
      // (theta-weighted) surface temperature, i.e. solves the nonlinear step exactly.
      for (int it = 1;; ++it) {
        for (std::size_t i = 0; i < ps.size(); ++i) {
          w.Q0r[i] = w.Hr[i] = 0;
          if (radiation_on && ps.active[i])
            p.coupling->radiation_heat(p.particles, s, i, p.radiation->G(), consistent, implicit, w.T_lin[i], w.Q0r[i],
                                       w.Hr[i]);
          w.Q0[i] = w.Q0r[i] + w.Q0c[i] + w.Q0k[i];
          w.H[i] = w.Hr[i] + w.Hc[i] + w.Hk[i];
        }
        p.shells[s]->step(h, ps.size(), ps.r.data(), w.Q0.data(), w.H.data(), ps.T.data(), ps.Q_eff.data());
        if (!(newton && radiation_on)) break;
        double change = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
          const double Tth = theta * ps.surface_T(i) + (1 - theta) * w.Ts_before[i];
          change = std::max(change, std::abs(Tth - w.T_lin[i]) / std::max(Tth, 1e-300));
          w.T_lin[i] = Tth;
        }
        res.newton_iterations_max = std::max(res.newton_iterations_max, it);
        if (change <= newton_tolerance) break;
        if (it == newton_max_iterations || !std::isfinite(change)) {
          std::ostringstream msg;
          msg << "the implicit radiation coupling did not converge in " << it << " Newton iterations at t = " << t
              << " s (relative change " << change << "): reduce time.dt";
          throw SolverError("particles", msg.str());
        }
        ps.T = w.T_start;
      }
      for (std::size_t i = 0; i < ps.size(); ++i) {
        for (int k = 0; k < ps.n_shell; ++k) {
          const double T = ps.T[i * ps.n_shell + k];
          if (!std::isfinite(T) || T <= 0) {
            std::ostringstream msg;
            msg << "particle " << ps.id[i] << " of set '" << ps.name << "' reached T = " << T << " K in shell " << k
                << " at t = " << t + h << " s (step " << step + 1 << "); the time step " << h
                << " s is too large for " << (implicit ? "this coupling" : "the explicit radiation coupling")
                << ": reduce time.dt" << (implicit ? "" : " or use radiation.linearization = \"implicit\"");
            throw SolverError("particles", msg.str());
          }
        }
        // The heat each mechanism delivered in the step, at the scheme's surface temperature.
        const double Tth = theta * ps.surface_T(i) + (1 - theta) * w.Ts_before[i];
        ps.Q_rad[i] = w.Q0r[i] - w.Hr[i] * Tth;
        ps.Q_conv[i] = w.Q0c[i] - w.Hc[i] * Tth;
        ps.Q_contact[i] = w.Q0k[i] - w.Hk[i] * Tth;
        if (contact_on) T_theta_flat[p.contact->flat_index(s, i)] = contact_implicit ? Tth : w.Ts_before[i];
        rate.contact += ps.Q_contact[i];
        rate.rad += ps.Q_rad[i];
        rate.conv += ps.Q_conv[i];
        (ps.Q_conv[i] >= 0 ? rate.conv_gain : rate.conv_loss) += ps.Q_conv[i];
      }
    }
    if (contact_on) {
      const auto qw = p.contact->wall_heat_at(T_theta_flat);
      for (int side = 0; side < n_sides; ++side) {
        res.walls_contact[side] += qw[side] * h;
        res.walls_contact_last[side] = qw[side];
      }
    }
    res.heat_last = rate;
    for (MechanismHeat* e : {&res.energy, &window_energy}) {
      e->rad += rate.rad * h;
      e->conv += rate.conv * h;
      e->conv_gain += rate.conv_gain * h;
      e->conv_loss += rate.conv_loss * h;
      e->contact += rate.contact * h;
    }

    // 6. Motion and recycling.
    bool network_changed = relative_motion;
    for (std::size_t s = 0; s < p.particles.size(); ++s) {
      auto& ps = p.particles[s];
      const auto& v = sc.particles[s].velocity;
      for (std::size_t i = 0; i < ps.size(); ++i) {
        if (!ps.active[i]) continue;
        ps.x[i] += v[0] * h;
        ps.y[i] += v[1] * h;
        ps.z[i] += v[2] * h;
        if (!sc.motion.recycle || axis < 0) {
          // Without recycling a particle whose centre leaves the box is frozen there: it
          // counts as having left through the outlet and exchanges no more heat.
          const std::array<double, 3> c = ps.centre(i);
          bool inside = true;
          for (int a = 0; a < 3; ++a) inside = inside && c[a] >= m.lo(a) && c[a] <= m.hi(a);
          if (!inside) {
            ps.active[i] = 0;
            network_changed = true;
            exits.push_back({t + h, ps.surface_T(i)});
            ps.Q_rad[i] = ps.Q_conv[i] = ps.Q_contact[i] = 0;
          }
          continue;
        }
        double* c = axis == 0 ? &ps.x[i] : axis == 1 ? &ps.y[i] : &ps.z[i];
        const bool out = v[axis] > 0 ? *c > m.hi(axis) : *c < m.lo(axis);
        if (!out) continue;
        double* T = &ps.T[i * ps.n_shell];
        exits.push_back({t + h, ps.surface_T(i)});
        network_changed = true;
        res.recycled_out += p.shells[s]->enthalpy(ps.r[i], T);
        *c += v[axis] > 0 ? -length : length;
        for (int k = 0; k < ps.n_shell; ++k) T[k] = sc.motion.inlet_temperature;
        res.recycled_in += p.shells[s]->enthalpy(ps.r[i], T);
        ++ps.passes[i];
      }
    }
    if (contact_on && network_changed) p.contact->rebuild(p.particles);
    t += h;
    res.steps = step + 1;

    // Windows for the steady-state criterion and the window-mean heat rates.
    const double meanT = mean_surface_T(p);
    window_sum += meanT * h;
    if (steady_max)
      for (std::size_t s = 0; s < p.particles.size(); ++s)
        for (std::size_t i = 0; i < p.particles[s].size(); ++i) work[s].window_sum[i] += p.particles[s].surface_T(i) * h;
    ++window_steps;
    if (t - window_start >= res.window * (1 - 1e-9)) {
      res.previous_window_mean_T = res.last_window_mean_T;
      res.last_window_mean_T = window_sum / (t - window_start);
      const double len = t - window_start;
      res.heat_window = {window_energy.rad / len, window_energy.conv / len, window_energy.conv_gain / len,
                         window_energy.conv_loss / len, window_energy.contact / len};
      double change = std::abs(res.last_window_mean_T - res.previous_window_mean_T);
      if (steady_max) {
        // The largest change of a particle's own window mean between consecutive windows.
        std::vector<double> now;
        for (std::size_t s = 0; s < p.particles.size(); ++s)
          for (std::size_t i = 0; i < p.particles[s].size(); ++i) {
            now.push_back(work[s].window_sum[i] / len);
            work[s].window_sum[i] = 0;
          }
        change = 0;
        if (window_prev.size() == now.size())
          for (std::size_t k = 0; k < now.size(); ++k) change = std::max(change, std::abs(now[k] - window_prev[k]));
        window_prev = std::move(now);
      }
      res.last_window_change = change;
      ++windows_done;
      window_sum = 0;
      window_steps = 0;
      window_start = t;
      window_energy = {};
      if (sc.time.until_steady && windows_done >= 2 && change < sc.time.steady_tolerance) {
        res.steady = true;
      }
    }
    if (hooks.progress) hooks.progress(t, sc.time.end, meanT);
    while (next_output < outputs.size() && outputs[next_output] <= t * (1 + 1e-12)) {
      if (hooks.snapshot) hooks.snapshot(t);
      ++next_output;
    }
    if (res.steady) break;
  }
  if (windows_done == 0) {  // run shorter than a window: report the whole run
    res.last_window_mean_T = window_sum / std::max(t - window_start, 1e-300);
    const double len = std::max(t - window_start, 1e-300);
    res.heat_window = {window_energy.rad / len, window_energy.conv / len, window_energy.conv_gain / len,
                       window_energy.conv_loss / len, window_energy.contact / len};
  }
  res.time = t;
  res.particle_enthalpy_change = particle_enthalpy(p) - H_start;

  // Outlet statistics over the last window (or the whole run).
  std::vector<double> sel;
  for (const auto& e : exits)
    if (e.t > t - res.window) sel.push_back(e.T);
  if (sel.empty())
    for (const auto& e : exits) sel.push_back(e.T);
  res.outlet_count = sel.size();
  if (!sel.empty()) {
    double s1 = 0;
    for (double x : sel) s1 += x;
    res.outlet_mean_T = s1 / double(sel.size());
    double s2 = 0;
    for (double x : sel) s2 += (x - res.outlet_mean_T) * (x - res.outlet_mean_T);
    res.outlet_std_T = std::sqrt(s2 / double(sel.size()));
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace granrad
