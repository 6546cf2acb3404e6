// The loop body reads as the list of steps of time_loop_steps.hpp, one call per step, in order.
#include "reference/driver/transient.hpp"

#include <chrono>

#include "reference/driver/time_loop_steps.hpp"

namespace granrad {

namespace {

// Adds the time since the last lap to one phase.
class Laps {
 public:
  void to(double& phase) {
    const auto now = std::chrono::steady_clock::now();
    phase += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

TransientResult run_transient(Problem& p, const TransientHooks& hooks) {
  const auto t0 = std::chrono::steady_clock::now();
  const LoopSettings cfg = loop_settings(p);
  LoopState st = initial_state(p, cfg);
  PhaseSeconds& ph = st.res.phases;
  Laps lap;
  for (st.step = 0; st.t < p.scene.time.end * (1 - 1e-12); ++st.step) {
    begin_step(p, st);
    p.coupling->update_geometry(p.particles);  // overlaps and porosity at the current positions
    lap.to(ph.geometry);
    if (cfg.radiation_on) {
      if (st.step % p.scene.coupling.every == 0) solve_radiation(p, cfg, st.res);  // Eqs. 14-17
      account_radiation(p, st);
    }
    lap.to(ph.radiation);
    // The gas phase (Eqs. 1-5): after radiation (the gas neither absorbs nor emits, S_rad = 0),
    // before the surface heat, whose convection reads the gas's new state.
    if (cfg.gas_flows && st.step % cfg.gas_every == 0) solve_gas(p, cfg, st);
    else if (cfg.gas_flows && cfg.gas_energy_every > 0 && st.step % cfg.gas_energy_every == 0)
      solve_gas(p, cfg, st, /*energy_only=*/true);  // the enthalpy alone on the frozen flow
    lap.to(ph.gas);
    if (cfg.contact_on) p.contact->update(p.particles);  // conductances and Q_contact at T^n
    lap.to(ph.contacts);
    for (std::size_t s = 0; s < p.particles.size(); ++s) {
      surface_heat_terms(p, cfg, st, s);  // contact, convection (Eqs. 7-10)
      if (cfg.radiation_on && !cfg.implicit) check_radiation_stability(p, cfg, st, s);
      update_shells(p, cfg, st, s);  // Eq. 6 with Eq. 18 (Newton on sigma T^4 when implicit)
      check_and_account(p, cfg, st, s);
    }
    lap.to(ph.particles);
    if (cfg.contact_on) wall_contact_heat(p, st);
    lap.to(ph.contacts);
    integrate_heat(st);
    move_particles(p, cfg, st);
    lap.to(ph.motion);
    st.t += st.h;
    st.res.steps = st.step + 1;
    const double meanT = update_windows(p, cfg, st);
    report(hooks, p, meanT, st);
    lap.to(ph.other);
    if (st.res.steady) break;
  }
  finish(p, st);
  st.res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return st.res;
}

}  // namespace granrad
