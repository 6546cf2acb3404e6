#include "reference/cli/cli.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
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
#include "reference/packing/dem.hpp"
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

// `granrad pack PACK.toml --out packing.csv`: settle a DEM bed (docs/packing.md); writes the
// packing and, beside it, <stem>_contacts.csv, both moved into place only when complete.
int pack(const std::string& pack_file, const std::string& out_file, bool quiet, std::ostream& out) {
  const dem::PackSpec spec = dem::load_pack_file(pack_file);
  const std::filesystem::path target = std::filesystem::absolute(out_file);
  if (target.filename().empty()) throw InputError(out_file, "--out", "must name a file (packing.csv)");
  const std::string name = target.filename().string();
  const std::string contacts = target.stem().string() + "_contacts.csv";
  const auto t0 = std::chrono::steady_clock::now();
  const dem::Bed bed = dem::settle(spec);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const dem::BedStats st = dem::bed_stats(spec, bed);
  OutputDir dir(target.parent_path());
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
  dir.commit();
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
  std::string pack_file, pack_out;
  auto* pack_cmd = app.add_subcommand("pack", "settle a DEM packing (PACK.toml, docs/packing.md) and write its CSV");
  pack_cmd->add_option("pack", pack_file, "packing spec (TOML)")->required()->check(CLI::ExistingFile);
  pack_cmd->add_option("--out", pack_out, "packing CSV to write (contacts go to <stem>_contacts.csv beside it)")->required();
  pack_cmd->add_flag("--quiet,-q", quiet, "print nothing on success");

  std::vector<std::string> rev(args.rbegin(), args.rend());
  if (!rev.empty()) rev.pop_back();  // program name
  if (!rev.empty() && !rev.back().empty() && rev.back()[0] != '-' && rev.back() != "run" && rev.back() != "check" &&
      rev.back() != "scene" && rev.back() != "pack") {
    err << "granrad: unknown subcommand '" << rev.back() << "'; valid: run, check, scene, pack (see granrad --help)\n";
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
    if (*pack_cmd) return pack(pack_file, pack_out, quiet, out);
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
