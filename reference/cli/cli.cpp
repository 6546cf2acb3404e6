#include "reference/cli/cli.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <memory>
#include <numbers>
#include <iomanip>
#include <sstream>
#include <unistd.h>

#include "kernels/register.hpp"
#include "reference/core/error.hpp"
#include "reference/driver/problem.hpp"
#include "reference/driver/transient.hpp"
#include "reference/io/output_dir.hpp"
#include "reference/io/writers.hpp"
#include "reference/contact/neighbour_search.hpp"
#include "reference/coupling/sphere_box.hpp"
#include "reference/io/json.hpp"
#include "reference/packing/dem.hpp"
#include "reference/packing/voronoi.hpp"
#include "reference/particles/particle_set.hpp"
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
  register_kernels();  // [settle] backend = "openmp" comes from the kernels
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
};

// `granrad stats PACKING.csv --box ...`: power-cell (radical Voronoi) statistics, porosity and
// coordination of a packing (docs/packing_stats.md). Nothing is written unless everything succeeded.
int stats(const StatsOptions& o, std::ostream& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const Box box = parse_box_option(o.box, "--box");
  const Box region = o.region.empty() ? box : parse_box_option(o.region, "--region");
  if (!(o.gap >= 0.0) || !std::isfinite(o.gap)) throw InputError("command line", "--gap", "must be a finite number >= 0");
  packing::StatsBox sb;
  sb.lo = box.lo;
  sb.hi = box.hi;
  for (char ch : o.periodic) {
    if (ch < 'x' || ch > 'z') throw InputError("command line", "--periodic", "axes are letters from x, y, z (e.g. x or xy)");
    sb.periodic[std::size_t(ch - 'x')] = true;
  }
  const std::vector<SphereRecord> rec = read_packing_csv(o.packing);
  const std::size_t n = rec.size();
  std::vector<double> x(n), y(n), z(n), r(n);
  double rmax = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    x[p] = rec[p].x;
    y[p] = rec[p].y;
    z[p] = rec[p].z;
    r[p] = rec[p].r;
    rmax = std::max(rmax, r[p]);
    double* c[3] = {&x[p], &y[p], &z[p]};
    for (int a = 0; a < 3; ++a)
      if (sb.periodic[std::size_t(a)]) {  // wrap into [lo, hi)
        const double L = box.hi[a] - box.lo[a];
        *c[a] = box.lo[a] + std::fmod(*c[a] - box.lo[a], L);
        if (*c[a] < box.lo[a]) *c[a] += L;
        if (*c[a] >= box.hi[a]) *c[a] = box.lo[a];
      } else if (*c[a] < box.lo[a] || *c[a] > box.hi[a])
        throw InputError(o.packing, "", "row " + std::to_string(rec[p].row) +
                                            ": sphere centre outside the box (--box) along " + char('x' + a));
  }
  for (int a = 0; a < 3; ++a)
    if (sb.periodic[std::size_t(a)] && box.hi[a] - box.lo[a] < 4.0 * rmax)
      throw InputError("command line", "--periodic", std::string("box shorter than two diameters along ") + char('x' + a));
  const packing::PowerCells cells = packing::power_cells(n, x.data(), y.data(), z.data(), r.data(), sb);
  const double t_cells = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Contacts (overlap > -gap) over the spheres and their images along periodic axes (originals
  // first); plane walls on the non-periodic sides of the box. A contact with an image counts for
  // the original end only; each such physical contact appears twice (once from each end).
  std::vector<std::array<double, 3>> shifts{{0, 0, 0}};
  for (int a = 0; a < 3; ++a) {
    if (!sb.periodic[std::size_t(a)]) continue;
    const std::size_t m = shifts.size();
    for (std::size_t k = 0; k < m; ++k)
      for (int sgn : {-1, 1}) {
        auto t = shifts[k];
        t[std::size_t(a)] = sgn * (box.hi[a] - box.lo[a]);
        shifts.push_back(t);
      }
  }
  std::vector<double> ex, ey, ez, er;
  for (const auto& s : shifts)
    for (std::size_t p = 0; p < n; ++p) {
      ex.push_back(x[p] + s[0]);
      ey.push_back(y[p] + s[1]);
      ez.push_back(z[p] + s[2]);
      er.push_back(r[p]);
    }
  std::vector<PlaneWall> walls;
  for (int a = 0; a < 3; ++a)
    if (!sb.periodic[std::size_t(a)]) {
      walls.push_back({a, box.lo[a], +1});
      walls.push_back({a, box.hi[a], -1});
    }
  ContactSearch cs;
  cs.gap_tolerance = o.gap;
  const ContactList cl = find_contacts_fast(ex.size(), ex.data(), ey.data(), ez.data(), er.data(), walls, cs);
  std::vector<int> contacts(n, 0), wall_contacts(n, 0);
  for (std::size_t c = 0; c < cl.size(); ++c) {
    const std::size_t i = std::size_t(cl.i[c]);
    if (i >= n) continue;  // between images
    if (cl.j[c] < 0) {
      ++wall_contacts[i];
      continue;
    }
    const std::size_t j = std::size_t(cl.j[c]);
    ++contacts[i];
    if (j < n) ++contacts[j];
  }
  // Region: the particles whose centres lie in it; its porosity from the exact sphere-box
  // overlaps (images included along periodic axes), minus the lens of every overlapping pair
  // whose contact-circle centre (wrapped along periodic axes) lies in the region (half-open),
  // which the sphere-box sum counts twice (docs/packing_stats.md).
  double lens = 0.0;
  for (std::size_t c = 0; c < cl.size(); ++c) {
    const std::size_t i = std::size_t(cl.i[c]);
    if (i >= n || cl.j[c] < 0 || !(cl.delta[c] > 0.0)) continue;
    const std::size_t j = std::size_t(cl.j[c]);
    if (j >= n && i > j % n) continue;  // the same physical contact seen from the other end
    const double dx = ex[j] - ex[i], dy = ey[j] - ey[i], dz = ez[j] - ez[i];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz), r1 = er[i], r2 = er[j];
    double v;
    if (d <= std::abs(r1 - r2)) {  // one inside the other: the smaller sphere
      const double rs = std::min(r1, r2);
      v = 4.0 / 3.0 * std::numbers::pi * rs * rs * rs;
    } else {  // two caps (lens of two spheres, e.g. MathWorld "Sphere-Sphere Intersection")
      const double t = r1 + r2 - d;
      v = std::numbers::pi * t * t * (d * d + 2 * d * r2 - 3 * r2 * r2 + 2 * d * r1 + 6 * r1 * r2 - 3 * r1 * r1) / (12 * d);
    }
    const double h1 = d > 0.0 ? (d * d + r1 * r1 - r2 * r2) / (2 * d * d) : 0.0;  // circle centre, fraction of d
    double cc[3] = {ex[i] + h1 * dx, ey[i] + h1 * dy, ez[i] + h1 * dz};
    bool inside = true;
    for (int a = 0; a < 3; ++a) {
      if (sb.periodic[std::size_t(a)]) {  // wrap into [lo, hi)
        const double L = box.hi[a] - box.lo[a];
        cc[a] = box.lo[a] + std::fmod(cc[a] - box.lo[a], L);
        if (cc[a] < box.lo[a]) cc[a] += L;
        if (cc[a] >= box.hi[a]) cc[a] = box.lo[a];  // lo - tiny + L rounds to hi
      }
      inside = inside && cc[a] >= region.lo[a] && cc[a] < region.hi[a];
    }
    if (inside) lens += v;
  }
  std::vector<char> in_region(n, 0);
  double solid = -lens;
  std::size_t n_region = 0, sum_contacts = 0, sum_wall = 0;
  for (std::size_t p = 0; p < n; ++p) {
    for (const auto& s : shifts) solid += sphere_box_volume({x[p] + s[0], y[p] + s[1], z[p] + s[2]}, r[p], region);
    in_region[p] = region.contains({x[p], y[p], z[p]});
    if (!in_region[p]) continue;
    ++n_region;
    sum_contacts += std::size_t(contacts[p]);
    sum_wall += std::size_t(wall_contacts[p]);
  }
  double v_region = 1.0;
  for (int a = 0; a < 3; ++a) v_region *= region.hi[a] - region.lo[a];
  const double porosity_region = 1.0 - solid / v_region;
  std::vector<char> sel(n);
  for (std::size_t p = 0; p < n; ++p) sel[p] = in_region[p] && !cells.hidden[p];
  const packing::Summary lp = packing::summarize(cells.local_porosity, sel);
  const packing::Summary cv = packing::summarize(cells.cell_volume, sel);
  std::vector<double> fv(cells.faces.begin(), cells.faces.end());
  const packing::Summary fs = packing::summarize(fv, sel);
  const double coordination = n_region > 0 ? double(sum_contacts) / double(n_region) : 0.0;
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Outputs, staged (one staging directory per target directory), moved into place at the end.
  std::vector<std::unique_ptr<OutputDir>> dirs;
  auto stage = [&](const std::string& file, const std::string& option) {
    const std::filesystem::path target = std::filesystem::absolute(file);
    if (target.filename().empty()) throw InputError(file, option, "must name a file");
    const std::filesystem::path parent = target.parent_path().lexically_normal();
    for (auto& d : dirs)  // one OutputDir per directory (they would share one staging directory)
      if (d->target() == parent) return d->file(target.filename().string());
    dirs.push_back(std::make_unique<OutputDir>(parent));
    return dirs.back()->file(target.filename().string());
  };
  if (!o.out.empty()) {
    std::ofstream f(stage(o.out, "--out"));
    JsonWriter j(f);
    j.begin_object();
    j.value("packing", o.packing);
    j.value("version", std::string(GRANRAD_VERSION) + " (" + GRANRAD_GIT + ")");
    j.begin_object("box");
    j.value("xmin", box.lo[0]); j.value("ymin", box.lo[1]); j.value("zmin", box.lo[2]);
    j.value("xmax", box.hi[0]); j.value("ymax", box.hi[1]); j.value("zmax", box.hi[2]);
    j.value("periodic", o.periodic);
    j.end_object();
    j.begin_object("region");
    j.value("xmin", region.lo[0]); j.value("ymin", region.lo[1]); j.value("zmin", region.lo[2]);
    j.value("xmax", region.hi[0]); j.value("ymax", region.hi[1]); j.value("zmax", region.hi[2]);
    j.end_object();
    j.value("gap_m", o.gap);
    j.value("N", n);
    j.value("N_region", n_region);
    j.value("porosity_region", porosity_region);
    j.value("porosity_box_power_cells", cells.porosity);
    j.value("overlap_lens_volume_m3", lens);
    j.value("mean_coordination", coordination);
    j.value("pair_contacts_per_particle_sum", sum_contacts);
    j.value("wall_contacts", sum_wall);
    auto summary = [&](const std::string& key, const packing::Summary& s) {
      j.begin_object(key);
      j.value("count", s.count); j.value("mean", s.mean); j.value("std", s.std); j.value("min", s.min); j.value("max", s.max);
      j.end_object();
    };
    summary("local_porosity", lp);
    summary("cell_volume_m3", cv);
    summary("faces", fs);
    {  // local porosity of the particles in the region, 20 bins on [0, 1] ("lo-hi": count)
      std::vector<std::size_t> hist(20, 0);
      for (std::size_t p = 0; p < n; ++p)
        if (sel[p]) ++hist[std::min<std::size_t>(19, std::size_t(std::clamp(cells.local_porosity[p], 0.0, 1.0) * 20))];
      j.begin_object("local_porosity_histogram");
      for (std::size_t b = 0; b < hist.size(); ++b) {
        char key[32];
        std::snprintf(key, sizeof key, "%.2f-%.2f", double(b) / 20, double(b + 1) / 20);
        j.value(key, hist[b]);
      }
      j.end_object();
    }
    j.value("hidden", cells.n_hidden);
    j.value("cell_volume_sum_error", cells.volume_error);
    j.value("seconds_power_cells", t_cells);
    j.value("seconds_total", secs);
    j.end_object();
    if (!f) throw InputError(o.out, "--out", "cannot write");
  }
  if (!o.per_particle.empty()) {
    std::ofstream f(stage(o.per_particle, "--per-particle"));
    f << "id,x,y,z,r,cell_volume_m3,solid_volume_m3,local_porosity,faces,wall_faces,contacts,wall_contacts,in_region\n";
    char b[400];
    for (std::size_t p = 0; p < n; ++p) {
      std::snprintf(b, sizeof b, "%lld,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%d,%d,%d,%d,%d\n",
                    rec[p].id >= 0 ? rec[p].id : (long long)p, x[p], y[p], z[p], r[p], cells.cell_volume[p],
                    cells.solid_volume[p], cells.local_porosity[p], cells.faces[p], cells.wall_faces[p], contacts[p],
                    wall_contacts[p], int(in_region[p]));
      f << b;
    }
    if (!f) throw InputError(o.per_particle, "--per-particle", "cannot write");
  }
  for (auto& d : dirs) d->commit();
  if (!o.quiet) {
    char b[600];
    std::snprintf(b, sizeof b,
                  "granrad stats: %s: N = %zu (%zu in the region), box %s%s\n"
                  "  porosity of the region %.6f (power cells, whole box: %.6f)\n"
                  "  mean coordination %.4f (contacts: overlap > -gap, gap = %g m; %zu wall contacts)\n"
                  "  local porosity mean %.6f std %.6f min %.6f max %.6f; faces mean %.3f; %zu hidden\n"
                  "  cell volumes sum to the box within %.2e; %.3f s (power cells %.3f s)\n",
                  o.packing.c_str(), n, n_region, o.box.c_str(), o.periodic.empty() ? "" : (", periodic " + o.periodic).c_str(),
                  porosity_region, cells.porosity, coordination, o.gap, sum_wall, lp.mean, lp.std, lp.min, lp.max, fs.mean,
                  cells.n_hidden, cells.volume_error, secs, t_cells);
    out << b;
    for (auto& d : dirs) out << "  wrote into " << d->target().string() << "\n";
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
  StatsOptions so;
  auto* stats_cmd = app.add_subcommand("stats", "power-cell statistics, porosity and coordination of a packing CSV (docs/packing_stats.md)");
  stats_cmd->add_option("packing", so.packing, "packing CSV (x, y, z, r [, id, T])")->required()->check(CLI::ExistingFile);
  stats_cmd->add_option("--box", so.box, "box xmin,ymin,zmin,xmax,ymax,zmax [m]")->required();
  stats_cmd->add_option("--periodic", so.periodic, "periodic axes as letters (x, xy, ...)");
  stats_cmd->add_option("--region", so.region, "region xmin,ymin,zmin,xmax,ymax,zmax [m] (default: the box)");
  stats_cmd->add_option("--gap", so.gap, "contact criterion overlap > -gap [m] (default 0)");
  stats_cmd->add_option("--out", so.out, "write the statistics as JSON to this file");
  stats_cmd->add_option("--per-particle", so.per_particle, "write per-particle values as CSV to this file");
  stats_cmd->add_flag("--quiet,-q", so.quiet, "print nothing on success");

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
    if (*stats_cmd) return stats(so, out);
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
