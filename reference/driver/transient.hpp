#pragma once
// The time loop of a scene with particles: the particles' shell temperatures advanced in steps
// of time.dt, coupled through their surface heat to the radiation field, to a prescribed gas
// (convection) and to each other and the walls (contact conduction). Per step of length dt (the steps are functions of time_loop_steps.hpp, called in this
// order by run_transient):
//   1. particle <-> cell overlaps and porosity for the current positions;
//   2. radiation (every radiation.every steps): the RTE with the medium's and the particles'
//      absorption and emission (Eqs. 14-17);
//   3. each particle's surface heat, linear in its surface temperature: radiation (Eq. 18,
//      linearised), convection (Eqs. 7-10), contact conduction (Vargas & McCarthy; conductances
//      and neighbours at the start of the step, contact_coupling.hpp);
//   4. shell conduction of every particle (Eq. 6), which integrates that heat; with
//      radiation.linearization = "implicit" steps 3-4 are repeated with the radiation term
//      linearised about the new surface temperature (Newton) until it changes by less than
//      1e-10 relative, so the step solves the nonlinear sigma T^4 exactly ("linearized": one
//      pass, linearised about the start of the step; "explicit": Q_rad at the start);
//   5. heat by mechanism, energy accounting, divergence checks (non-finite or non-positive
//      temperature stops the run with a message; so does an explicit radiation coupling with
//      dt above its lumped stability limit 2 m c/(4 eps A phi sigma T^3));
//   6. motion at the prescribed velocity; particles leaving through the outlet face re-enter
//      through the inlet face at the inlet temperature (all shells), keeping their id.
//      Without recycling, a particle whose centre leaves the box is frozen (inactive).
// Stops at time.end, or earlier at a statistically steady state when time.until_steady:
// windows of length W (time.steady_window, default one residence time L/|u_p|, or end/10
// without motion) are averaged; steady when the window-mean surface temperature of all
// particles changes by less than time.steady_tolerance [K] between two consecutive windows
// (time.steady_measure = "max": the largest change of any particle's own window mean).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "reference/driver/problem.hpp"

namespace granrad {

struct MechanismHeat {
  double rad = 0, conv = 0, conv_gain = 0, conv_loss = 0, contact = 0;  // [W] or [J]
};

// The flowing gas over a run (gas.model = "porous").
struct GasRunStats {
  int solves = 0;
  int iterations = 0;      // outer iterations, summed over solves
  int iterations_max = 0;  // most outer iterations of one solve
  double seconds = 0;      // wall time in the gas solver (flow solves)
  int fallbacks = 0;          // steady solves replaced by a transient window (fallback_window)
  int energy_updates = 0;     // enthalpy-only updates on the frozen flow between solves
  int energy_iterations = 0;  // their deferred-correction iterations, summed
  double energy_seconds = 0;  // their wall time
  bool converged = true;   // the last solve
  gas::GasSolveStats last; // the last solve, with its residual history
  double to_particles_J = 0;  // [J] the gas's heat to the particles (its balance), integrated over the steps
};

// Wall time of the loop's steps over the run [s] (time_loop_steps.hpp, steps 1-10), so that a
// user sees where a run's time goes. The gas flow and enthalpy updates are also in GasRunStats.
struct PhaseSeconds {
  double geometry = 0;   // overlaps and porosity (step 1)
  double radiation = 0;  // radiation solves and their accounting (step 2)
  double gas = 0;        // gas flow solves and enthalpy updates (between steps 2 and 3)
  double contacts = 0;   // contact conductances (step 3) and the walls' contact heat (step 8)
  double particles = 0;  // surface terms, shell conduction with the Newton iteration, checks (4-7)
  double motion = 0;     // motion, recycling and the contact search (step 9)
  double other = 0;      // heat integration, windows, progress and snapshots (8, 10)
};

struct TransientResult {
  int steps = 0;
  double time = 0;             // [s] reached
  bool steady = false;         // stopped by the steady-state criterion
  double window = 0;           // [s] averaging window W
  double last_window_mean_T = 0, previous_window_mean_T = 0;  // [K]
  double last_window_change = 0;  // [K] the steady measure between the last two windows
  RadiationStats radiation;    // last radiation solve
  int radiation_solves = 0;
  int radiation_iterations = 0;  // summed over solves
  int newton_iterations_max = 0;  // most Newton iterations of the implicit coupling in a step
  std::size_t newton_iterations = 0;  // summed over steps and particle sets
  MechanismHeat heat_last;     // rates of the last step [W]
  MechanismHeat heat_window;   // mean rates over the last window [W]
  MechanismHeat energy;        // time integrals over the run [J]
  // Energy accounting over the run [J].
  double particle_enthalpy_change = 0;  // of the particles in the box (recycling included)
  double recycled_out = 0, recycled_in = 0;  // enthalpy carried out and brought in
  double walls_net = 0;                  // integral of sum of wall Q_net
  double medium_net = 0;                 // integral of the grey medium's own net absorption
  double rte_particles = 0;              // integral of what the RTE lost to the particles
  std::array<double, 6> walls_contact{};       // heat into each wall through particle contacts [J]
  std::array<double, 6> walls_contact_last{};  // its rate in the last step [W]
  // Outlet statistics: surface temperature of particles as they leave (over the last window,
  // or over the whole run if none left in it).
  std::size_t outlet_count = 0;
  double outlet_mean_T = 0, outlet_std_T = 0;
  double seconds = 0;          // wall time
  PhaseSeconds phases;         // its split over the loop's steps
  GasRunStats gas;
};

struct TransientHooks {
  std::function<void(double t, double end, double meanT)> progress;  // after each step
  std::function<void(double t)> snapshot;  // at the scene's output times
};

TransientResult run_transient(Problem& p, const TransientHooks& hooks = {});

}  // namespace granrad
