#include "reference/cli/cli.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <memory>
#include <iomanip>
#include <sstream>
#include <unistd.h>

#include "kernels/register.hpp"
#include "reference/core/error.hpp"
#include "reference/driver/problem.hpp"
#include "reference/driver/transient.hpp"
#include "reference/io/output_dir.hpp"
#include "reference/io/writers.hpp"
#include "reference/scene/embedded.hpp"

namespace granrad {

namespace {

void print_result(std::ostream& out, const Problem& p, const RunResult& r) {
  out << "granrad: " << (p.scene.title.empty() ? p.scene.source : p.scene.title) << "\n";
  out << "  mesh " << p.mesh.n(0) << " x " << p.mesh.n(1) << " x " << p.mesh.n(2) << " = " << p.mesh.cells()
      << " cells; radiation: " << r.radiation_description << "\n";
  out << "  " << r.radiation.iterations << " iteration(s), relative change " << std::setprecision(3)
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

int run(const std::string& scene_file, const std::string& out_dir, const std::string& kernels, int threads, bool quiet,
        std::ostream& out) {
  Scene scene = scene_file.empty() ? default_scene() : load_scene_file(scene_file);
  if (!kernels.empty()) scene.backend = kernels;
  if (threads > 0) scene.threads = threads;
  register_kernels();
  const int nthreads = scene.backend == "reference" ? 1 : set_kernel_threads(scene.threads);
  const bool tty = !quiet && ::isatty(::fileno(stderr));
  std::function<void(int, double)> progress;
  if (tty)
    progress = [](int it, double res) { std::fprintf(stderr, "\r  radiation: iteration %d, relative change of G %.3e   ", it, res); };
  // A time loop prints its own progress line; the radiation iterations would garble it.
  auto problem = assemble(scene, scene.transient() ? std::function<void(int, double)>{} : progress);
  OutputDir dir(out_dir);  // nothing is visible at out_dir until commit()
  const RunInfo info{scene.backend, nthreads, std::string(GRANRAD_VERSION) + " (" + GRANRAD_GIT + ")"};
  if (!scene.transient()) {
    const RunResult r = solve(*problem);
    if (tty) std::fprintf(stderr, "\n");
    write_summary_json(dir.file("summary.json"), *problem, r, info);
    write_cells_csv(dir.file("cells.csv"), *problem);
    write_cells_vtk(dir.file("cells.vtk"), *problem);
    dir.commit();
    if (!quiet) {
      print_result(out, *problem, r);
      out << "  wrote " << dir.target().string() << "/{summary.json, cells.csv, cells.vtk}\n";
    }
    return 0;
  }
  TransientHooks hooks;
  if (tty) {
    auto last = std::make_shared<std::chrono::steady_clock::time_point>();
    hooks.progress = [last](double t, double end, double meanT) {
      const auto now = std::chrono::steady_clock::now();
      if (now - *last < std::chrono::milliseconds(200) && t < end) return;
      *last = now;
      std::fprintf(stderr, "\r  t = %.4g s of %.4g s (%3.0f %%), mean particle surface T %.2f K   ", t, end, 100 * t / end, meanT);
    };
  }
  Problem* pp = problem.get();
  hooks.snapshot = [pp, &dir](double t) {
    char name[64];
    std::snprintf(name, sizeof name, "particles_t%010.3f.csv", t);
    write_particles_csv(dir.file(name), *pp);
  };
  const TransientResult tr = run_transient(*problem, hooks);
  if (tty) std::fprintf(stderr, "\n");
  const RunResult r = summarize(*problem, tr.radiation);
  write_summary_json(dir.file("summary.json"), *problem, r, info, &tr);
  write_cells_csv(dir.file("cells.csv"), *problem);
  write_cells_vtk(dir.file("cells.vtk"), *problem);
  write_particles_csv(dir.file("particles.csv"), *problem);
  write_particles_vtk(dir.file("particles.vtk"), *problem);
  dir.commit();
  if (!quiet) {
    if (scene.radiation_model != "none") print_result(out, *problem, r);
    char b[400];
    std::size_t n = 0;
    for (const auto& ps : problem->particles) n += ps.size();
    std::snprintf(b, sizeof b,
                  "  particles: %zu, %d steps to t = %.4g s%s; last-window mean surface T %.2f K\n"
                  "  heat to particles (last window): radiation %.3f W, convection %.3f W (gained %.3f, lost %.3f)\n"
                  "  outlet: %zu particles, surface T %.2f +- %.2f K\n",
                  n, tr.steps, tr.time, tr.steady ? " (steady)" : "", tr.last_window_mean_T, tr.heat_window.rad,
                  tr.heat_window.conv, tr.heat_window.conv_gain, tr.heat_window.conv_loss, tr.outlet_count,
                  tr.outlet_mean_T, tr.outlet_std_T);
    out << b;
    out << "  wrote " << dir.target().string() << "/{summary.json, cells.csv, cells.vtk, particles.csv, particles.vtk}\n";
  }
  return 0;
}

}  // namespace

int granrad_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"granrad: heat transfer in moving granular beds with thermal radiation (DEM-CFD, DOM)"};
  app.set_version_flag("--version", std::string(GRANRAD_VERSION) + " (" + GRANRAD_GIT + ")");
  app.require_subcommand(1);
  std::string scene_file, out_dir, kernels;
  int threads = 0;
  bool quiet = false;
  auto* run_cmd = app.add_subcommand("run", "run a scene (the embedded default scene if none is given)");
  run_cmd->add_option("scene", scene_file, "scene file (TOML, docs/scenes.md)")->check(CLI::ExistingFile);
  run_cmd->add_option("--out", out_dir, "output directory (created if missing)")->required();
  run_cmd->add_option("--kernels", kernels, "backend: reference or openmp (overrides the scene)")
      ->check(CLI::IsMember({"reference", "openmp"}));
  run_cmd->add_option("--threads", threads, "OpenMP threads for the openmp backend")->check(CLI::Range(1, 256));
  run_cmd->add_flag("--quiet,-q", quiet, "print nothing on success");
  std::string check_file;
  auto* check_cmd = app.add_subcommand("check", "validate a scene file and write nothing");
  check_cmd->add_option("scene", check_file, "scene file (TOML)")->required()->check(CLI::ExistingFile);
  auto* scene_cmd = app.add_subcommand("scene", "print the embedded default scene (data/scenes/default.toml)");

  std::vector<std::string> rev(args.rbegin(), args.rend());
  if (!rev.empty()) rev.pop_back();  // program name
  if (!rev.empty() && !rev.back().empty() && rev.back()[0] != '-' && rev.back() != "run" && rev.back() != "check" &&
      rev.back() != "scene") {
    err << "granrad: unknown subcommand '" << rev.back() << "'; valid: run, check, scene (see granrad --help)\n";
    return 2;
  }
  try {
    app.parse(rev);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForVersion&) {
    out << std::string(GRANRAD_VERSION) + " (" + GRANRAD_GIT + ")" << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      out << app.help(e.get_name().empty() ? "" : e.get_name());
      return 0;
    }
    err << "granrad: " << e.what() << "\n";
    return 2;
  }
  try {
    if (*run_cmd) return run(scene_file, out_dir, kernels, threads, quiet, out);
    if (*check_cmd) {
      const Scene s = load_scene_file(check_file);
      out << check_file << ": valid scene (" << s.faces[0].size() - 1 << " x " << s.faces[1].size() - 1 << " x "
          << s.faces[2].size() - 1 << " cells, radiation " << s.radiation_model << ")\n";
      return 0;
    }
    if (*scene_cmd) {
      out << default_scene_text();
      return 0;
    }
  } catch (const InputError& e) {
    err << "granrad: error: " << e.what() << "\n";
    return 1;
  } catch (const SolverError& e) {
    err << "granrad: stopped: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "granrad: error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

}  // namespace granrad
