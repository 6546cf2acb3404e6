#pragma once
// The steps of one time step of the particle time loop (run_transient, transient.hpp), over an
// explicit loop state. In the order the loop calls them, for a step of length h from t:
//   1. overlaps and porosity of the particles at their current positions
//      (ParticleCoupling::update_geometry);
//   2. solve_radiation: every radiation.every steps, the RTE with the medium's and the
//      particles' absorption and emission (Eqs. 14-17); account_radiation: the energy of the
//      radiation field in force over the step (walls, medium, what the RTE loses to the particles);
//   3. contact conduction at the start of the step (ContactCoupling::update);
//   then for each particle set in turn:
//   4. surface_heat_terms: each particle's contact (Vargas & McCarthy, contact_coupling.hpp) and
//      convection (Eqs. 7-10) heat, linear in its surface temperature, with the lumped stability
//      guard of an explicit contact exchange;
//   5. check_radiation_stability: with radiation.linearization = "explicit", the lumped
//      stability guard of the radiation coupling;
//   6. update_shells: shell conduction (Eq. 6) with the radiation term of Eq. 18 linearised,
//      and with "implicit" the Newton iteration on sigma T^4;
//   7. check_and_account: non-finite or non-positive temperatures stop the run; the heat each
//      mechanism delivered in the step;
//   after all sets:
//   8. wall_contact_heat: what the walls received through particle contacts;
//      integrate_heat: the step's rates into the run's and the window's energies;
//   9. move_particles: motion at the prescribed velocity, recycling or freezing at the outlet,
//      contact search when the network changed;
//  10. update_windows: the steady-state windows; report: progress and snapshots (hooks).
// After the loop, finish: the partial window of a run shorter than one, enthalpy change and
// outlet statistics.
// A step throws SolverError with a message naming the particle, the time and the remedy.
// Units: SI (s, K, W, J).
#include <array>
#include <cstddef>
#include <vector>

#include "reference/driver/problem.hpp"
#include "reference/driver/transient.hpp"

namespace granrad {

// What the scene switches on, read once per run.
struct LoopSettings {
  bool radiation_on = false;
  bool consistent = false;        // radiation.eq18 = "consistent"
  bool implicit = false;          // radiation term linearised (not "explicit")
  bool newton = false;            // radiation.linearization = "implicit"
  bool convection_on = false;
  bool series_film = false;       // convection.surface = "series"
  bool contact_on = false;
  bool contact_implicit = false;  // contact.linearization = "implicit"
  bool steady_max = false;        // time.steady_measure = "max"
  bool gas_flows = false;         // a flowing gas model (porous): solved in the loop, two-way coupled
  int gas_every = 1;              // gas solved every N steps
  int gas_energy_every = 0;       // between solves, its energy alone every N steps (0: never)
  bool relative_motion = false;   // sets moving at different velocities: contact search every step
  int axis = -1;                  // motion axis (-1: no motion)
  double length = 0;              // [m] box length along the motion axis
  double window = 0;              // [s] averaging window W
};
LoopSettings loop_settings(const Problem& p);

// Per-set work arrays, allocated once per run. Q0 - H T_p is a particle's surface heat [W, W/K]:
// in total and by mechanism (r radiation, c convection, k contact).
struct SetWork {
  std::vector<double> Q0, H, Q0r, Hr, Q0c, Hc, Q0k, Hk;
  std::vector<double> Ts_before;   // [K] surface temperature at the start of the step
  std::vector<double> T_lin;       // [K] the radiation term's linearisation temperature
  std::vector<double> dTs_dt;      // [K/s] surface temperature rate of the last step (Newton's first guess)
  std::vector<double> T_start;     // [K] all shells at the start of the step (Newton restarts)
  std::vector<double> window_sum;  // [K s] integral of the surface temperature over the window
  void resize(std::size_t n, int n_shell);
};

// The windows of the steady-state criterion and of the window-mean heat rates.
struct SteadyWindows {
  double sum = 0;                // [K s] integral of the mean surface temperature over the open window
  double start = 0;              // [s] start of the open window
  int done = 0;                  // windows closed
  MechanismHeat energy;          // [J] heat by mechanism over the open window
  std::vector<double> previous;  // [K] per-particle means of the last closed window ("max")
};

// A particle leaving through the outlet: time [s] and surface temperature [K].
struct Exit {
  double t, T;
};

// The gas model's cell states as one array per quantity, for the AVM interpolation to the
// particles (Eq. 4): T [K], superficial velocity [m/s], k, mu, rho, cp.
struct GasCells {
  std::vector<double> T, k, mu, rho, cp;
  std::array<std::vector<double>, 3> u;
};

struct LoopState {
  TransientResult res;
  int step = 0;
  double t = 0;                        // [s] start of the step
  double h = 0;                        // [s] length of the step
  std::vector<SetWork> work;           // per set
  MechanismHeat rate;                  // [W] heat by mechanism in this step
  std::vector<double> T_theta_flat;    // [K] per particle (contact flat index), for the walls' contact heat
  SteadyWindows windows;
  std::vector<Exit> exits;
  std::vector<double> outputs;         // [s] snapshot times, sorted
  std::size_t next_output = 0;
  double enthalpy_start = 0;           // [J] of the particles at t = 0
  GasCells gas_cells;                  // the flowing gas's state for the particles
  gas::PorousMedium medium;            // what the particles give the gas (porosity, drag, heat)
  double gas_time = 0;                 // [s] time of the last gas solve
  double gas_to_particles = 0;         // [W] what the gas gives the particles in its last solve
};
LoopState initial_state(const Problem& p, const LoopSettings& cfg);

void begin_step(const Problem& p, LoopState& st);
// The gas phase (Eqs. 1-5): the particles' porosity, Ergun inputs and heat S_h through the AVM
// (Eq. 5) into a solve of the flowing gas, whose state the particles then see (Eq. 4);
// energy_only: the enthalpy alone on the frozen flow (GasModel::update_energy).
void solve_gas(Problem& p, const LoopSettings& cfg, LoopState& st, bool energy_only = false);
void fill_gas_cells(const Problem& p, GasCells& gc);
void solve_radiation(Problem& p, const LoopSettings& cfg, TransientResult& res);
// Every particle's surface (centre, radius, surface T, emissivity, active) in the flat order of
// the sets, for a particle-resolved radiation model.
ParticleSurfaces particle_surfaces(const Problem& p);
void account_radiation(const Problem& p, LoopState& st);
void surface_heat_terms(const Problem& p, const LoopSettings& cfg, LoopState& st, std::size_t s);
void check_radiation_stability(const Problem& p, const LoopSettings& cfg, const LoopState& st, std::size_t s);
void update_shells(Problem& p, const LoopSettings& cfg, LoopState& st, std::size_t s);
void check_and_account(Problem& p, const LoopSettings& cfg, LoopState& st, std::size_t s);
void wall_contact_heat(const Problem& p, LoopState& st);
void integrate_heat(LoopState& st);
void move_particles(Problem& p, const LoopSettings& cfg, LoopState& st);
// Returns the mean surface temperature of all particles after the step [K].
double update_windows(const Problem& p, const LoopSettings& cfg, LoopState& st);
void report(const TransientHooks& hooks, const Problem& p, double meanT, LoopState& st);
void finish(const Problem& p, LoopState& st);

}  // namespace granrad
