// Schumann's packed bed through the whole particle time loop: a fixed bed of lumped spheres
// heated by a gas in plug flow, with the porous gas model solved quasi-steadily every step and
// two-way coupled through the AVM (Eqs. 4-5) and Eq. 7 with a fixed heat-transfer coefficient.
// This checks together: the particles' heat into the gas (Sc, Sp distributed with the AVM
// weights), the gas at the particles (interpolated with the same weights), the enthalpy
// equation's source and the particles' shell update, against Schumann's exact solution
// (verification/support/schumann.hpp), with the observed order of the combined error.
//
// Set-up (constant properties, Schumann's assumptions): a column of cubic cells of side s, one
// sphere of radius 0.4 s centred in each (so every cell has the same porosity
// phi = 1 - (4/3) pi 0.4^3 = 0.732 with the exact-overlap mapping), two cells across with
// symmetry planes (plug flow exactly), the gas entering at x = 0 at T_in = 400 K into a bed at
// T0 = 300 K. Spheres: k = 1000 W/(m K), so Bi = h R/k < 1e-4 (lumped, as Schumann's solid).
// The gas's own conduction is negligible (k_g = 1e-8 W/(m K): Peclet ~ 1e10), and its heat
// capacity per bed volume is 2.7e-3 of the solid's (the quasi-steady gas is Schumann's gas
// to that order; the front's transit time x/u_i enters eta).
// Units: SI.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "reference/core/constants.hpp"
#include "reference/driver/transient.hpp"
#include "reference/gas/porous_flow.hpp"
#include "verification/support/run.hpp"
#include "verification/support/schumann.hpp"

using namespace granrad;

namespace {

constexpr double L = 0.2;         // [m] bed length
constexpr double T0 = 300, Tin = 400;  // [K]
constexpr double u_s = 0.1;       // [m/s] superficial gas velocity
constexpr double rho_g = 1.0, cp_g = 1000;   // gas [kg/m^3], [J/(kg K)]
constexpr double rho_s = 1000, cp_s = 1000;  // solid
constexpr double ha = 4000;       // [W/(m^3 K)] h a, held fixed when the bed is refined

struct Column {
  int n = 20;        // cells (and spheres) along x
  double dt = 2.0;   // [s]
  double end = 200;  // [s]
  bool transient_gas = false;  // PIMPLE over each particle step instead of the quasi-steady SIMPLE
  int every = 1;               // gas flow solved every N particle steps
  int energy_every = 0;        // between them, the enthalpy alone on the frozen flow every N steps
  std::string extra{};         // more [gas] keys
  double s() const { return L / n; }
  double R() const { return 0.4 * s(); }
  double a() const { return 4 * pi * R() * R() / (s() * s() * s()); }  // [1/m] sphere area per bed volume
  double phi() const { return 1 - 4.0 / 3.0 * pi * std::pow(0.4, 3); }
  double h() const { return ha / a(); }  // [W/(m^2 K)]
};

Scene column_scene(const Column& c) {
  std::ostringstream t;
  t.precision(17);
  const double s = c.s();
  t << "title = \"Schumann column\"\n[domain]\nmin = [0.0, 0.0, 0.0]\nmax = [" << L << ", " << 2 * s << ", " << 2 * s
    << "]\n[mesh]\ncells = [" << c.n << ", 2, 2]\n";
  for (const char* side : {"xmin", "xmax"})
    t << "[boundaries." << side << "]\ntype = \"wall\"\ntemperature = 300.0\nemissivity = 1.0\n";
  for (const char* side : {"ymin", "ymax", "zmin", "zmax"}) t << "[boundaries." << side << "]\ntype = \"symmetry\"\n";
  t << "[[particles]]\nname = \"bed\"\ntemperature = " << T0 << "\nn_shell = 4\nspheres = [\n";
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < c.n; ++i)
        t << "  [" << (i + 0.5) * s << ", " << (j + 0.5) * s << ", " << (k + 0.5) * s << ", " << c.R() << "],\n";
  t << "]\n[particles.material]\ndensity = " << rho_s << "\nheat_capacity = " << cp_s
    << "\nconductivity = 1000.0\nemissivity = 1.0\n";
  t << "[time]\ndt = " << c.dt << "\nend = " << c.end << "\n";
  t << "[convection]\nmodel = \"fixed\"\nh = " << c.h() << "\n";
  t << "[gas]\nmodel = \"porous\"\ntemperature = " << T0
    << "\nalgorithm = " << (c.transient_gas ? "\"pimple\"\ndt = 0.5" : "\"simple\"") << "\nevery = " << c.every
    << (c.energy_every > 0 ? "\nenergy_every = " + std::to_string(c.energy_every) : std::string()) << "\n"
    << c.extra
    << "\ndrag = \"none\"\ngravity = [0.0, 0.0, 0.0]\ntolerance = 1e-9\n"
       "[gas.properties]\nmodel = \"constant\"\nconductivity = 1e-8\nviscosity = 1.8e-5\nheat_capacity = "
    << cp_g << "\ndensity = \"constant\"\nconstant_density = " << rho_g << "\n";
  t << "[gas.boundaries.xmin]\ntype = \"inlet\"\nvelocity = " << u_s << "\ntemperature = " << Tin
    << "\n[gas.boundaries.xmax]\ntype = \"outlet\"\ntemperature = " << Tin << "\n";
  return parse_scene_text(t.str(), "<schumann column>");
}

struct ColumnRun {
  double max_error = 0;  // [-] max |theta_s - exact| over the spheres at the end
  double mean_theta = 0;
  std::vector<double> theta;  // [-] per sphere at the end
  gas::GasBalance balance;    // of the last gas solution
  TransientResult result;
};

ColumnRun run_column(const Column& c) {
  auto p = testing::assemble_on(column_scene(c));
  ColumnRun r;
  r.result = run_transient(*p);
  const double t = r.result.time;
  const double u_i = u_s / c.phi();
  const auto& ps = p->particles[0];
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double x = ps.x[i];
    const double xi = ha * x / (rho_g * cp_g * u_s);
    const double eta = ha * (t - x / u_i) / ((1 - c.phi()) * rho_s * cp_s);
    const double theta = (ps.surface_T(i) - T0) / (Tin - T0);
    r.max_error = std::max(r.max_error, std::abs(theta - exact::schumann::theta_solid(xi, eta)));
    r.mean_theta += theta / double(ps.size());
    r.theta.push_back(theta);
  }
  r.balance = p->gas->flow()->balance();
  return r;
}

}  // namespace

TEST_CASE("Schumann bed through the coupled time loop: solid temperatures and first-order convergence",
          "[gas][coupling][exact]") {
  // At t = 200 s: eta = 2.98 at the inlet, xi = 8 at the outlet: the heated zone ends inside the bed.
  const ColumnRun coarse = run_column({.n = 20, .dt = 2.0, .end = 200});
  const ColumnRun fine = run_column({.n = 40, .dt = 1.0, .end = 200});
  INFO("max |theta_s error|: coarse " << coarse.max_error << ", fine " << fine.max_error);
  // The errors are first order in dx (upwind-limited front, vanleer falls to first order at the
  // front's extremum) and in dt (backward Euler, the gas lagging one step): halving both
  // must halve the error; the band 0.8-1.4 around 1 allows for the mixed constant.
  const double order = testing::observed_order(coarse.max_error, fine.max_error);
  CHECK(order > 0.8);
  CHECK(order < 1.4);
  // Measured: coarse 0.0116, fine 0.00549 (order 1.08). The bound of 0.05 of the temperature
  // step on the fine column (9x the measured error) fails for a missing, doubled or
  // mis-distributed source term, which change theta_s by O(0.1-1).
  CHECK(fine.max_error < 0.05);
  CHECK(fine.result.gas.solves == fine.result.steps);
  CHECK(fine.result.gas.converged);
}

TEST_CASE("Schumann bed: the coupled run closes mass and enthalpy; the exchange is O(dt)", "[gas][coupling]") {
  const ColumnRun coarse = run_column({.n = 20, .dt = 2.0, .end = 200});
  const ColumnRun fine = run_column({.n = 20, .dt = 1.0, .end = 200});
  // Each gas solve closes its own balances to its tolerance (1e-9 here; the enthalpy balance
  // of a converged steady solve is exact up to the linear solver's residual).
  CHECK(fine.balance.mass_relative < 1e-8);
  CHECK(fine.balance.enthalpy_relative < 1e-8);
  // What the gas gave up minus what the particles took: the two sides see each other one step
  // apart (the gas the start-of-step surface temperatures, the particles the last gas), so the
  // difference is first order in dt: halving dt must roughly halve it (band 1.5-2.5).
  // Measured: 22.6 J (dt 2 s) and 11.5 J (dt 1 s) of 768 J, ratio 1.97.
  const double e_coarse = std::abs(coarse.result.gas.to_particles_J - coarse.result.energy.conv);
  const double e_fine = std::abs(fine.result.gas.to_particles_J - fine.result.energy.conv);
  INFO("coupling imbalance [J]: dt 2 s " << e_coarse << ", dt 1 s " << e_fine << " of " << fine.result.energy.conv);
  CHECK(e_fine < 0.05 * std::abs(fine.result.energy.conv));
  CHECK(e_coarse / e_fine > 1.5);
  CHECK(e_coarse / e_fine < 2.5);
}

TEST_CASE("Schumann bed: the quasi-steady gas equals the transient gas to the gas holdup", "[gas][coupling]") {
  // The quasi-steady coupling (a steady gas solve per step) against PIMPLE steps of 0.5 s
  // covering each 1 s particle step: the gas's heat capacity per bed volume is 2.7e-3 of the
  // solid's and it crosses the bed in 1.5 s, so the two must agree to a few 1e-3 of the
  // temperature step behind the front (the bound 0.01 leaves a factor ~3 for the front, where
  // the transient gas lags by its transit time). Measured: 6.4e-4.
  const ColumnRun steady = run_column({.n = 20, .dt = 1.0, .end = 200});
  Column c{.n = 20, .dt = 1.0, .end = 200};
  c.transient_gas = true;
  const ColumnRun transient = run_column(c);
  double worst = 0;
  for (std::size_t i = 0; i < steady.theta.size(); ++i) worst = std::max(worst, std::abs(steady.theta[i] - transient.theta[i]));
  INFO("max |theta_s(quasi-steady) - theta_s(transient)|: " << worst);
  CHECK(worst < 0.01);
  CHECK(transient.result.gas.converged);
}

TEST_CASE("Schumann bed: enthalpy-only updates on the frozen flow equal full gas solves", "[gas][coupling]") {
  // With constant density and properties the flow does not depend on the temperature, so a
  // flow solve every 10 steps with the enthalpy alone updated on the frozen mass flows in
  // between (energy_every = 1) must reproduce a full solve every step up to the solves'
  // tolerance (1e-9 on the residuals; the bound 1e-6 of the temperature step leaves 1e3 for
  // its propagation over 200 steps). Without the updates the gas would lag the bed by up to 10
  // steps, which changes theta_s by O(0.01-0.1) (the control). Measured: 1.5e-10; control 0.031.
  const ColumnRun every_step = run_column({.n = 20, .dt = 1.0, .end = 200});
  Column c{.n = 20, .dt = 1.0, .end = 200};
  c.every = 10;
  c.energy_every = 1;
  const ColumnRun updated = run_column(c);
  c.energy_every = 0;
  const ColumnRun lagging = run_column(c);
  double worst = 0, control = 0;
  for (std::size_t i = 0; i < every_step.theta.size(); ++i) {
    worst = std::max(worst, std::abs(every_step.theta[i] - updated.theta[i]));
    control = std::max(control, std::abs(every_step.theta[i] - lagging.theta[i]));
  }
  INFO("max |theta_s difference|: energy updates " << worst << ", no updates (control) " << control);
  CHECK(worst < 1e-6);
  CHECK(control > 1e-3);  // the check above would see a missing update
  CHECK(updated.result.gas.solves == 20);
  CHECK(updated.result.gas.energy_updates == 180);
  // The exchange closes like the full solves' (same O(dt) imbalance, first test case above).
  const double e_every = std::abs(every_step.result.gas.to_particles_J - every_step.result.energy.conv);
  const double e_updated = std::abs(updated.result.gas.to_particles_J - updated.result.energy.conv);
  CHECK(std::abs(e_updated - e_every) < 1e-6 * std::abs(every_step.result.energy.conv));
}

TEST_CASE("Schumann bed: a failed steady solve falls back to a transient window", "[gas][coupling]") {
  // SIMPLE with relax_u = relax_h = 0.02 cannot reach the tolerance 1e-9 in 30 outer iterations (the
  // contraction is at least 1 - relax_u per iteration), so every steady solve fails and the
  // fallback advances PIMPLE steps from the last solution instead: the run must equal a PIMPLE
  // run with the same window and step (the same solves from the same states, up to the
  // solves' tolerance 1e-9; bound 1e-6 as above), and count one fallback per solve.
  // Measured: 9.2e-12.
  Column c{.n = 20, .dt = 1.0, .end = 40};
  c.extra = "relax_u = 0.02\nrelax_h = 0.02\nmax_iterations = 30\nfallback_window = 0.5\nfallback_dt = 0.5\npimple_relax_u = 0.7\n";
  const ColumnRun fallback = run_column(c);
  Column d{.n = 20, .dt = 1.0, .end = 40};
  d.transient_gas = true;  // one PIMPLE step of 0.5 s per coupling, as the fallback's
  d.extra = "max_iterations = 30\nwindow = 0.5\n";
  const ColumnRun pimple = run_column(d);
  double worst = 0;
  for (std::size_t i = 0; i < fallback.theta.size(); ++i)
    worst = std::max(worst, std::abs(fallback.theta[i] - pimple.theta[i]));
  INFO("max |theta_s(fallback) - theta_s(pimple)|: " << worst);
  CHECK(fallback.result.gas.fallbacks == fallback.result.gas.solves);
  CHECK(fallback.result.gas.solves == 40);
  CHECK(worst < 1e-6);
  // Without the fallback the same scene stops with the solver's message.
  c.extra = "relax_u = 0.02\nrelax_h = 0.02\nmax_iterations = 30\n";
  CHECK_THROWS_WITH(run_column(c), Catch::Contains("SIMPLE: not converged") && Catch::Contains("at t = 0 s"));
}
