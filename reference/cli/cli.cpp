#include "reference/cli/cli.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <memory>
#include <sstream>

#include "kernels/register.hpp"
#include "reference/cli/budget.hpp"
#include "reference/core/error.hpp"
#include "reference/driver/problem.hpp"
#include "reference/driver/transient.hpp"
#include "reference/io/output_dir.hpp"
#include "reference/io/packing_stats_writers.hpp"
#include "reference/io/writers.hpp"
#include "reference/packing/dem.hpp"
#include "reference/packing/dem_system.hpp"
#include "reference/packing/packing_stats.hpp"
#include "reference/packing/voronoi.hpp"
#include "reference/particles/particle_set.hpp"
#include "reference/scene/embedded.hpp"

namespace granrad {

namespace {

std::string version_string() { return std::string(GRANRAD_VERSION) + " (" + GRANRAD_GIT + ")"; }

// ---- interruption (SIGINT, SIGTERM; docs/reliability.md) ----
// While nothing is staged the handler ends the program at once (nothing to clean up). While a
// staging directory exists (`cooperative`), it only records the signal: the time loop's
// progress hook and the solvers' progress callbacks call poll_interrupt(), which throws, and
// the unwinding OutputDir removes the staging directory.
volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_cooperative = 0;

extern "C" void on_signal(int sig) {
  g_signal = sig;
  if (!g_cooperative) {
    static const char msg[] = "granrad: interrupted; nothing was written\n";
    const ssize_t ignored = ::write(2, msg, sizeof msg - 1);
    (void)ignored;
    ::_exit(128 + sig);
  }
}

class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int sig)
      : std::runtime_error(std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") +
                           "; the staged outputs were removed, nothing was written"),
        signal_(sig) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

void poll_interrupt() {
  if (g_signal) throw Interrupted(int(g_signal));
}

// The handlers for one command; the previous ones are restored afterwards (granrad_main also
// runs in-process in the tests).
class SignalScope {
 public:
  SignalScope() {
    g_signal = 0;
    g_cooperative = 0;
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_RESTART;  // a write or read under way resumes; the flag is looked at after it
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &old_int_);
    ::sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalScope() {
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
    g_cooperative = 0;
  }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

// Staged outputs exist while one of these lives (declare it before the OutputDir, so that the
// staging directory is gone before the handler may end the program again).
struct Cooperative {
  Cooperative() { g_cooperative = 1; }
  ~Cooperative() { g_cooperative = 0; }
};

// Moves the staged files into place with SIGINT and SIGTERM held back, so that a signal cannot
// cut the moves short; a signal that came before is honoured first.
template <class Commit>
void commit_outputs(Commit&& commit) {
  poll_interrupt();
  const TerminationSignalsHeld held;
  commit();
}

// The files `run` writes for a scene (snapshot names as run_particles makes them).
std::string snapshot_name(double t) {
  char name[64];
  std::snprintf(name, sizeof name, "particles_t%010.3f.csv", t);
  return name;
}
std::vector<std::string> run_outputs(const Scene& scene) {
  std::vector<std::string> names{"summary.json", "cells.csv", "cells.vtk"};
  if (scene.transient()) {
    names.push_back("particles.csv");
    names.push_back("particles.vtk");
    for (double t : scene.time.output_times) names.push_back(snapshot_name(t));
  }
  return names;
}

// A solver's failure with the scene keys most likely behind it, unless the message names one.
std::string with_likely_keys(const std::string& message) {
  struct Hint {
    const char* solver;
    const char* keys;
  };
  static const Hint hints[] = {
      {"dom:", "radiation.tolerance, radiation.max_iterations, medium.absorption, boundaries.*.temperature"},
      {"p1:", "radiation.tolerance, radiation.max_iterations, medium.absorption, boundaries.*.temperature"},
      {"radiation:", "radiation.model, medium.absorption"},
      {"particles:", "time.dt, particles[*].temperature, particles[*].material"},
      {"contact:", "contact.model, contact.gap_tolerance, particles[*].material.young"},
      {"gas:", "gas.tolerance, gas.max_iterations, gas.relax_u, gas.relax_p, time.dt"},
      {"dem:", "settle.max_time, material.restitution, box.max"},
  };
  // A message that already names a key (a dotted word or a table) needs no hint.
  for (const char* named : {"time.", "radiation.", "gas.", "settle.", "contact.", "medium.", "particles[", "box."})
    if (message.find(named) != std::string::npos) return message;
  // A field that became inf or nan: most often a magnitude of the input (a temperature, an
  // absorption coefficient, a cell size) rather than the solver's settings.
  if (message.find("not finite") != std::string::npos || message.find("non-finite") != std::string::npos)
    return message +
           " (the likely keys: boundaries.*.temperature, medium.temperature, medium.absorption, mesh, time.dt)";
  for (const auto& h : hints)
    if (message.rfind(h.solver, 0) == 0) return message + " (the likely keys: " + h.keys + ")";
  return message;
}

void print_result(std::ostream& out, const Problem& p, const RunResult& r) {
  out << "granrad: " << (p.scene.title.empty() ? p.scene.source : p.scene.title) << "\n";
  out << "  mesh " << p.mesh.n(0) << " x " << p.mesh.n(1) << " x " << p.mesh.n(2) << " = " << p.mesh.cells()
      << " cells; radiation: " << r.radiation_description << "\n";
  out << "  " << r.radiation.iterations << " iteration(s), residual " << std::setprecision(3)
      << r.radiation.residual << ", " << std::fixed << std::setprecision(3) << r.radiation.seconds << " s\n";
  out << "  wall      type      area [m2]   q_in [W/m2]  q_net [W/m2]   Q_net [W]\n";
  for (int s = 0; s < n_sides; ++s) {
    const auto& w = r.walls[s];
    char b[160];
    std::snprintf(b, sizeof b, "  %-8s  %-8s  %9.4f  %12.2f  %12.2f  %10.3f\n", side_name(s),
                  w.kind == BoundaryKind::wall ? "wall" : "symmetry", w.area, w.q_in, w.q_net, w.Q_net);
    out << b;
  }
  char b[200];
  std::snprintf(b, sizeof b, "  energy: emitted %.3f W, walls net %.3f W, medium net %.3f W, residual %.3e W (%.2e relative)\n",
                r.energy.emitted, r.energy.walls_net, r.energy.medium_net, r.energy.residual, r.energy.relative);
  out << b;
  out.unsetf(std::ios::floatfield);
}

// The flowing gas: its balances now and the solver's effort.
void print_gas(std::ostream& out, const Problem& p, int solves, int iterations, double seconds) {
  const gas::GasBalance b = p.gas->flow()->balance();
  char line[512];
  std::snprintf(line, sizeof line,
                "  gas: %s\n"
                "    %d solve(s), %d outer iterations, %.3f s; mass in %.5g kg/s, out %.5g kg/s (%.1e relative); "
                "pressure drop %.4g Pa\n"
                "    enthalpy in %.4g W, out %.4g W, to particles %.4g W, to walls %.4g W (%.1e relative)\n",
                p.gas->description().c_str(), solves, iterations, seconds, b.mass_in, b.mass_out, b.mass_relative,
                b.pressure_drop, b.enthalpy_in, b.enthalpy_out, b.to_particles, b.to_walls, b.enthalpy_relative);
  out << line;
}

// A scene without particles: one steady solve; the outputs are staged only after it.
void run_steady(Problem& problem, const std::string& out_dir, const RunInfo& info, bool tty, bool quiet,
                std::ostream& out) {
  const RunResult r = solve(problem);
  if (tty) std::fprintf(stderr, "\n");
  Cooperative staged;
  OutputDir dir(out_dir, run_outputs(problem.scene));
  write_summary_json(dir.file("summary.json"), problem, r, info);
  write_cells_csv(dir.file("cells.csv"), problem);
  write_cells_vtk(dir.file("cells.vtk"), problem);
  commit_outputs([&] { dir.commit(); });
  if (!quiet) {
    // A gas-only scene (no radiation model) has no radiation table to show.
    if (problem.radiation->radiates() || !problem.gas->flows()) print_result(out, problem, r);
    else out << "granrad: " << (problem.scene.title.empty() ? problem.scene.source : problem.scene.title) << "\n";
    if (problem.gas->flows()) print_gas(out, problem, 1, r.gas.iterations, r.gas.seconds);
    out << "  wrote " << dir.target().string() << "/{summary.json, cells.csv, cells.vtk}\n";
  }
}

void print_transient(std::ostream& out, const Problem& problem, const TransientResult& tr) {
  char b[400];
  std::size_t n = 0;
  for (const auto& ps : problem.particles) n += ps.size();
  std::snprintf(b, sizeof b,
                "  particles: %zu, %d steps to t = %.4g s%s; last-window mean surface T %.2f K\n"
                "  heat to particles (last window): radiation %.3f W, convection %.3f W (gained %.3f, lost %.3f)\n"
                "  outlet: %zu particles, surface T %.2f +- %.2f K\n",
                n, tr.steps, tr.time, tr.steady ? " (steady)" : "", tr.last_window_mean_T, tr.heat_window.rad,
                tr.heat_window.conv, tr.heat_window.conv_gain, tr.heat_window.conv_loss, tr.outlet_count,
                tr.outlet_mean_T, tr.outlet_std_T);
  out << b;
  const PhaseSeconds& ph = tr.phases;
  std::snprintf(b, sizeof b,
                "  time loop: %.1f s (gas %.1f, particles %.1f, radiation %.1f, geometry %.1f, motion %.1f, contacts %.1f, "
                "other %.1f)\n",
                tr.seconds, ph.gas, ph.particles, ph.radiation, ph.geometry, ph.motion, ph.contacts, ph.other);
  out << b;
}

// A scene with particles: the time loop, with its progress line and particle snapshots.
void run_particles(Problem& problem, const std::string& out_dir, const RunInfo& info, bool tty, bool quiet,
                   std::ostream& out) {
  // Snapshots are written during the loop: the staging directory exists from here on, and a
  // signal is honoured after the step it arrives in.
  Cooperative staged;
  OutputDir dir(out_dir, run_outputs(problem.scene));
  TransientHooks hooks;
  if (!tty && !quiet) {
    // Not a terminal (a log file, a batch job): a line every 30 s of wall time instead of the
    // updated line, so that a long run's log shows it is alive and how far it got.
    auto last = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
    hooks.progress = [last](double t, double end, double meanT) {
      const auto now = std::chrono::steady_clock::now();
      if (now - *last < std::chrono::seconds(30)) return;
      *last = now;
      std::fprintf(stderr, "  t = %.4g s of at most %.4g s, mean particle surface T %.2f K\n", t, end, meanT);
    };
  }
  if (tty) {
    auto last = std::make_shared<std::chrono::steady_clock::time_point>();
    hooks.progress = [last](double t, double end, double meanT) {
      const auto now = std::chrono::steady_clock::now();
      if (now - *last < std::chrono::milliseconds(200) && t < end) return;
      *last = now;
      std::fprintf(stderr, "\r  t = %.4g s of %.4g s (%3.0f %%), mean particle surface T %.2f K   ", t, end, 100 * t / end, meanT);
    };
  }
  hooks.progress = [show = hooks.progress](double t, double end, double meanT) {
    poll_interrupt();
    if (show) show(t, end, meanT);
  };
  Problem* pp = &problem;
  hooks.snapshot = [pp, &dir](double t) { write_particles_csv(dir.file(snapshot_name(t)), *pp); };
  const TransientResult tr = run_transient(problem, hooks);
  if (tty) std::fprintf(stderr, "\n");
  const RunResult r = summarize(problem, tr.radiation);
  write_summary_json(dir.file("summary.json"), problem, r, info, &tr);
  write_cells_csv(dir.file("cells.csv"), problem);
  write_cells_vtk(dir.file("cells.vtk"), problem);
  write_particles_csv(dir.file("particles.csv"), problem);
  write_particles_vtk(dir.file("particles.vtk"), problem);
  commit_outputs([&] { dir.commit(); });
  if (!quiet) {
    if (problem.radiation->radiates()) print_result(out, problem, r);
    print_transient(out, problem, tr);
    if (problem.gas->flows()) {
      print_gas(out, problem, tr.gas.solves, tr.gas.iterations, tr.gas.seconds);
      char line[256];
      if (tr.gas.fallbacks > 0 || tr.gas.energy_updates > 0) {
        std::snprintf(line, sizeof line, "    %d fallback(s) to a transient window; %d energy update(s), %.3f s\n",
                      tr.gas.fallbacks, tr.gas.energy_updates, tr.gas.energy_seconds);
        out << line;
      }
    }
    out << "  wrote " << dir.target().string() << "/{summary.json, cells.csv, cells.vtk, particles.csv, particles.vtk}\n";
  }
}

// The scene's sizes against their limits and the memory budget (budget.hpp).
budget::MemoryEstimate checked_estimate(const Scene& scene) {
  const budget::MemoryEstimate e = budget::estimate_memory(scene);
  budget::check_memory(scene, e);
  return e;
}

// `granrad run [SCENE.toml] --out DIR`: the scene's backend and threads, possibly overridden.
// Order: the scene and its budget, then the output location, then the computation.
int run(const std::string& scene_file, const std::string& out_dir, const std::string& kernels, int threads, bool quiet,
        std::ostream& out) {
  Scene scene = scene_file.empty() ? default_scene() : load_scene_file(scene_file);
  if (!kernels.empty()) scene.backend = enum_named<Backend>(kernels);  // CLI11 checked the name
  if (threads > 0) scene.threads = threads;
  checked_estimate(scene);
  OutputDir::check(out_dir, run_outputs(scene));
  register_kernels();
  const int nthreads = scene.backend == Backend::reference ? 1 : set_kernel_threads(scene.threads);
  const bool tty = !quiet && ::isatty(::fileno(stderr));
  // The solvers' callbacks also poll for a signal (a no-op until outputs are staged).
  // A time loop prints its own progress line; the radiation iterations would garble it.
  const bool show_iterations = tty && !scene.transient();
  std::function<void(int, double)> progress = [show_iterations](int it, double res) {
    poll_interrupt();
    if (show_iterations) std::fprintf(stderr, "\r  radiation: iteration %d, residual %.3e   ", it, res);
  };
  std::function<void(const gas::ResidualRecord&)> gas_progress = [show_iterations](const gas::ResidualRecord& r) {
    poll_interrupt();
    if (show_iterations && r.iteration % 10 == 0)
      std::fprintf(stderr, "\r  gas: outer iteration %d, residuals momentum %.2e, mass %.2e, enthalpy %.2e   ",
                   r.iteration, r.momentum, r.mass, r.enthalpy);
  };
  auto problem = assemble(scene, progress, gas_progress);
  const RunInfo info{to_string(scene.backend), nthreads, version_string()};
  if (scene.transient())
    run_particles(*problem, out_dir, info, tty, quiet, out);
  else
    run_steady(*problem, out_dir, info, tty, quiet, out);
  return 0;
}

// `granrad pack PACK.toml --out packing.csv`: settle a DEM bed (docs/packing.md); writes the
// packing and, beside it, <stem>_contacts.csv, both moved into place only when complete.
int pack(const std::string& pack_file, const std::string& out_file, bool quiet, std::ostream& out) {
  const dem::PackSpec spec = dem::load_pack_file(pack_file);
  if (out_file.empty())
    throw InputError("command line", "--out", "is empty: give the packing CSV to write (e.g. packing.csv)");
  const std::filesystem::path target = std::filesystem::absolute(out_file);
  if (target.filename().empty() || target.filename() == "." || target.filename() == "..")
    throw InputError(out_file, "--out", "must name a file (packing.csv)");
  const std::string name = target.filename().string();
  const std::string contacts = target.stem().string() + "_contacts.csv";
  // The time step follows from the material and the drop height: the step count is known
  // before settling (the lattice of count spheres is all the system allocates).
  {
    const dem::DemSystem probe(spec);
    const double steps = spec.max_time / probe.dt();
    if (!(steps <= limits::max_pack_steps))
      throw InputError(pack_file, "settle.max_time",
                       "max_time / dt = " + show(spec.max_time) + " s / " + show(probe.dt()) + " s = " + show(steps) +
                           " steps (at most " + show(limits::max_pack_steps) +
                           "); lower settle.max_time or settle.steps_per_contact");
  }
  OutputDir::check(target.parent_path(), {name, contacts});
  register_kernels();  // [settle] backend = "openmp" comes from the kernels
  const auto t0 = std::chrono::steady_clock::now();
  const dem::Bed bed = dem::settle(spec);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const dem::BedStats st = dem::bed_stats(spec, bed);
  Cooperative staged;
  OutputDir dir(target.parent_path(), {name, contacts});
  std::ostringstream c;
  c.precision(6);
  c << "DEM packing: " << (spec.title.empty() ? pack_file : spec.title) << "\n"
    << bed.size() << " spheres of r = " << spec.radius << " m, seed " << spec.seed
    << (spec.thin_to > 0 ? ", thinned from " + std::to_string(spec.count) + " (thin_seed " + std::to_string(spec.thin_seed) + ")" : "")
    << "\nsettled: t = " << bed.time << " s, " << bed.steps << " steps of " << bed.dt << " s, translational kinetic energy per particle "
    << bed.ke_final << " m g R\nheight " << st.height << " m, porosity " << st.porosity << ", mean coordination "
    << st.mean_coordination << "\nmade by granrad pack " << GRANRAD_VERSION << " (" << GRANRAD_GIT << ")";
  dem::write_packing_csv(dir.file(name).string(), bed, c.str());
  dem::write_contacts_csv(dir.file(contacts).string(), bed);
  commit_outputs([&] { dir.commit(); });
  if (!quiet) {
    out << "granrad pack: " << bed.size() << " spheres settled in " << bed.time << " s simulated (" << bed.steps
        << " steps, dt " << bed.dt << " s; " << secs << " s wall)\n"
        << "  height " << st.height << " m, porosity " << st.porosity << ", mean coordination " << st.mean_coordination
        << ", contacts " << st.pair_contacts << " pair + " << st.wall_contacts << " wall, overlap mean "
        << st.mean_overlap << " m, max " << st.max_overlap << " m\n"
        << "  wrote " << (dir.target() / name).string() << " and " << contacts << "\n";
  }
  return 0;
}


// Six comma-separated finite numbers "xmin,ymin,zmin,xmax,ymax,zmax" with min < max per axis.
Box parse_box_option(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double d = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(d))
      throw InputError("command line", option, "'" + item + "' is not a finite number (want xmin,ymin,zmin,xmax,ymax,zmax)");
    v.push_back(d);
  }
  if (v.size() != 6) throw InputError("command line", option, "needs 6 numbers xmin,ymin,zmin,xmax,ymax,zmax");
  Box b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = v[std::size_t(a)];
    b.hi[a] = v[std::size_t(a) + 3];
    if (!(b.lo[a] < b.hi[a])) throw InputError("command line", option, std::string("min >= max along ") + char('x' + a));
  }
  return b;
}

struct StatsOptions {
  std::string packing, box, periodic, region, out, per_particle;
  double gap = 0;
  bool quiet = false;
  bool out_given = false, per_particle_given = false;  // given, possibly as ""
};

// Output files staged per target directory (one OutputDir each: two in one directory would
// share one staging directory), all moved into place by commit().
class StagedFiles {
 public:
  // The target path of `file` (InputError on `option` unless it names a file).
  static std::filesystem::path target_of(const std::string& file, const std::string& option) {
    if (file.empty()) throw InputError("command line", option, "is empty: give a file name");
    const std::filesystem::path target = std::filesystem::absolute(file).lexically_normal();
    if (target.filename().empty() || target.filename() == "." || target.filename() == "..")
      throw InputError(file, option, "must name a file");
    return target;
  }
  // Before computing: can `file` be written (its directory, no directory in its place)?
  static void check(const std::string& file, const std::string& option) {
    const auto target = target_of(file, option);
    OutputDir::check(target.parent_path(), {target.filename().string()}, option);
  }
  // The staged path for `file`.
  std::filesystem::path stage(const std::string& file, const std::string& option) {
    const std::filesystem::path target = target_of(file, option);
    const std::filesystem::path parent = target.parent_path();
    for (auto& d : dirs_)
      if (d->target() == parent) return d->file(target.filename().string());
    dirs_.push_back(std::make_unique<OutputDir>(parent, std::vector<std::string>{target.filename().string()}, option));
    return dirs_.back()->file(target.filename().string());
  }
  // Every directory's places are checked before any directory is committed (a failed move
  // in one directory is undone there; one already committed stays: docs/reliability.md).
  void commit() {
    for (auto& d : dirs_) d->verify();
    for (auto& d : dirs_) d->commit();
  }
  const std::vector<std::unique_ptr<OutputDir>>& dirs() const { return dirs_; }

 private:
  std::vector<std::unique_ptr<OutputDir>> dirs_;
};

packing::StatsBox stats_box(const Box& box, const std::string& periodic) {
  packing::StatsBox sb;
  sb.lo = box.lo;
  sb.hi = box.hi;
  for (char ch : periodic) {
    if (ch < 'x' || ch > 'z') throw InputError("command line", "--periodic", "axes are letters from x, y, z (e.g. x or xy)");
    sb.periodic[std::size_t(ch - 'x')] = true;
  }
  return sb;
}

void print_stats(std::ostream& out, const StatsOptions& o, const packing::StatsRun& run, const packing::PowerCells& cells,
                 const packing::PackingStats& st, const StagedFiles& files) {
  char b[600];
  std::snprintf(b, sizeof b,
                "granrad stats: %s: N = %zu (%zu in the region), box %s%s\n"
                "  porosity of the region %.6f (power cells, whole box: %.6f)\n"
                "  mean coordination %.4f (contacts: overlap > -gap, gap = %g m; %zu wall contacts)\n"
                "  local porosity mean %.6f std %.6f min %.6f max %.6f; faces mean %.3f; %zu hidden\n"
                "  cell volumes sum to the box within %.2e; %.3f s (power cells %.3f s)\n",
                o.packing.c_str(), run.n, st.n_region, o.box.c_str(), o.periodic.empty() ? "" : (", periodic " + o.periodic).c_str(),
                st.porosity_region, cells.porosity, st.coordination, o.gap, st.sum_wall, st.local_porosity.mean,
                st.local_porosity.std, st.local_porosity.min, st.local_porosity.max, st.faces.mean, cells.n_hidden,
                cells.volume_error, run.seconds_total, run.seconds_power_cells);
  out << b;
  for (auto& d : files.dirs()) out << "  wrote into " << d->target().string() << "\n";
}

// `granrad stats PACKING.csv --box ...`: power-cell (radical Voronoi) statistics, porosity and
// coordination of a packing (docs/packing_stats.md). Nothing is written unless everything succeeded.
int stats(const StatsOptions& o, std::ostream& out) {
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  packing::StatsRun run;
  run.box = parse_box_option(o.box, "--box");
  run.region = o.region.empty() ? run.box : parse_box_option(o.region, "--region");
  for (int a = 0; a < 3; ++a)
    if (run.region.lo[a] < run.box.lo[a] || run.region.hi[a] > run.box.hi[a])
      throw InputError("command line", "--region",
                       std::string("must lie inside --box; along ") + char('x' + a) + " it is [" +
                           show(run.region.lo[a]) + ", " + show(run.region.hi[a]) + "], the box [" +
                           show(run.box.lo[a]) + ", " + show(run.box.hi[a]) + "]");
  if (!(o.gap >= 0.0) || !std::isfinite(o.gap)) throw InputError("command line", "--gap", "must be a finite number >= 0");
  const packing::StatsBox sb = stats_box(run.box, o.periodic);
  // The outputs' places, before computing.
  if (o.out_given) StagedFiles::check(o.out, "--out");
  if (o.per_particle_given) StagedFiles::check(o.per_particle, "--per-particle");
  if (o.out_given && o.per_particle_given &&
      StagedFiles::target_of(o.out, "--out") == StagedFiles::target_of(o.per_particle, "--per-particle"))
    throw InputError("command line", "--per-particle", "names the same file as --out");
  const packing::PackedSpheres s = packing::spheres_in_box(read_packing_csv(o.packing), sb, o.packing);
  const packing::PowerCells cells = packing::power_cells(s.size(), s.x.data(), s.y.data(), s.z.data(), s.r.data(), sb);
  run.seconds_power_cells = seconds();
  const packing::PackingStats st = packing::packing_stats(s, cells, sb, run.region, o.gap);
  run.seconds_total = seconds();
  run.packing = o.packing;
  run.version = version_string();
  run.periodic = o.periodic;
  run.gap = o.gap;
  run.n = s.size();

  Cooperative staged;
  StagedFiles files;
  if (o.out_given) {
    std::ofstream f(files.stage(o.out, "--out"));
    packing::write_packing_stats_json(f, run, cells, st);
    if (!f) throw InputError(o.out, "--out", "cannot write");
  }
  if (o.per_particle_given) {
    std::ofstream f(files.stage(o.per_particle, "--per-particle"));
    packing::write_per_particle_csv(f, s, cells, st);
    if (!f) throw InputError(o.per_particle, "--per-particle", "cannot write");
  }
  commit_outputs([&] { files.commit(); });
  if (!o.quiet) print_stats(out, o, run, cells, st, files);
  return 0;
}

// The values of every subcommand's options, and the subcommands (set when chosen).
struct Options {
  std::string scene_file, out_dir, kernels, check_file, pack_file, pack_out;
  int threads = 0;
  bool quiet = false;
  StatsOptions stats;
};
struct Commands {
  CLI::App *run = nullptr, *check = nullptr, *scene = nullptr, *pack = nullptr, *stats = nullptr;
};

Commands add_commands(CLI::App& app, Options& o) {
  Commands c;
  c.run = app.add_subcommand("run", "run a scene (the embedded default scene if none is given)");
  c.run->add_option("scene", o.scene_file, "scene file (TOML, docs/scenes.md)")->check(CLI::ExistingFile);
  c.run->add_option("--out", o.out_dir, "output directory (created if missing)")->required();
  c.run->add_option("--kernels", o.kernels, "backend: reference or openmp (overrides the scene)")
      ->check(CLI::IsMember(enum_names<Backend>()));
  c.run->add_option("--threads", o.threads, "OpenMP threads for the openmp backend")->check(CLI::Range(1, 256));
  c.run->add_flag("--quiet,-q", o.quiet, "print nothing on success");
  c.check = app.add_subcommand("check", "validate a scene file and write nothing");
  c.check->add_option("scene", o.check_file, "scene file (TOML)")->required()->check(CLI::ExistingFile);
  c.scene = app.add_subcommand("scene", "print the embedded default scene (data/scenes/default.toml)");
  c.pack = app.add_subcommand("pack", "settle a DEM packing (PACK.toml, docs/packing.md) and write its CSV");
  c.pack->add_option("pack", o.pack_file, "packing spec (TOML)")->required()->check(CLI::ExistingFile);
  c.pack->add_option("--out", o.pack_out, "packing CSV to write (contacts go to <stem>_contacts.csv beside it)")->required();
  c.pack->add_flag("--quiet,-q", o.quiet, "print nothing on success");
  StatsOptions& so = o.stats;
  c.stats = app.add_subcommand("stats", "power-cell statistics, porosity and coordination of a packing CSV (docs/packing_stats.md)");
  c.stats->add_option("packing", so.packing, "packing CSV (x, y, z, r [, id, T])")->required()->check(CLI::ExistingFile);
  c.stats->add_option("--box", so.box, "box xmin,ymin,zmin,xmax,ymax,zmax [m]")->required();
  c.stats->add_option("--periodic", so.periodic, "periodic axes as letters (x, xy, ...)");
  c.stats->add_option("--region", so.region, "region xmin,ymin,zmin,xmax,ymax,zmax [m] (default: the box)");
  c.stats->add_option("--gap", so.gap, "contact criterion overlap > -gap [m] (default 0)");
  c.stats->add_option("--out", so.out, "write the statistics as JSON to this file");
  c.stats->add_option("--per-particle", so.per_particle, "write per-particle values as CSV to this file");
  c.stats->add_flag("--quiet,-q", so.quiet, "print nothing on success");
  return c;
}

// The chosen subcommand; bad input and failed solves become one line on `err` and status 1.
int dispatch(const Commands& c, const Options& o, std::ostream& out, std::ostream& err) {
  const SignalScope signals;
  try {
    if (*c.run) return run(o.scene_file, o.out_dir, o.kernels, o.threads, o.quiet, out);
    if (*c.check) {
      const Scene s = load_scene_file(o.check_file);
      const budget::MemoryEstimate e = checked_estimate(s);
      out << o.check_file << ": valid scene (" << s.faces[0].size() - 1 << " x " << s.faces[1].size() - 1 << " x "
          << s.faces[2].size() - 1 << " cells, radiation " << s.radiation_model << "); memory estimate "
          << budget::show_bytes(e.total) << " (budget " << budget::show_bytes(e.budget) << ")\n";
      for (const auto& t : e.terms)
        if (t.bytes >= 0.01 * e.total) out << "  " << t.what << ": " << budget::show_bytes(t.bytes) << "\n";
      return 0;
    }
    if (*c.pack) return pack(o.pack_file, o.pack_out, o.quiet, out);
    if (*c.stats) {
      StatsOptions so = o.stats;
      so.out_given = c.stats->count("--out") > 0;
      so.per_particle_given = c.stats->count("--per-particle") > 0;
      return stats(so, out);
    }
    if (*c.scene) {
      out << default_scene_text();
      return 0;
    }
  } catch (const Interrupted& e) {
    err << "granrad: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const InputError& e) {
    err << "granrad: error: " << e.what() << "\n";
    return 1;
  } catch (const SolverError& e) {
    err << "granrad: stopped: " << with_likely_keys(e.what()) << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    err << "granrad: error: out of memory (the estimate of `granrad check` was too low for this input; "
           "docs/reliability.md)\n";
    return 1;
  } catch (const std::exception& e) {
    err << "granrad: error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

}  // namespace

int granrad_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"granrad: heat transfer in moving granular beds with thermal radiation (DEM-CFD, DOM)"};
  app.set_version_flag("--version", version_string());
  app.require_subcommand(1);
  Options o;
  const Commands c = add_commands(app, o);

  std::vector<std::string> rev(args.rbegin(), args.rend());
  if (!rev.empty()) rev.pop_back();  // program name
  if (!rev.empty() && !rev.back().empty() && rev.back()[0] != '-' && rev.back() != "run" && rev.back() != "check" &&
      rev.back() != "scene" && rev.back() != "pack" && rev.back() != "stats") {
    err << "granrad: unknown subcommand '" << rev.back() << "'; valid: run, check, scene, pack, stats (see granrad --help)\n";
    return 2;
  }
  try {
    app.parse(rev);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForVersion&) {
    out << version_string() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      out << app.help(e.get_name().empty() ? "" : e.get_name());
      return 0;
    }
    err << "granrad: " << e.what() << "\n";
    return 2;
  }
  return dispatch(c, o, out, err);
}

}  // namespace granrad
