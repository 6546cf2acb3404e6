// DEM throughput: steps per second of DemSystem::step() for the serial reference
// (reference/packing/dem, scatter over pairs i < j) and the OpenMP kernel
// (kernels/packing/dem_omp, per-particle gather, every contact evaluated from both sides) at 1
// and 2 threads, side by side in one run.
//
// Cases (5000 spheres of the dense moving bed, data/packings/dense_5000.toml):
//  - settled: the generated bed data/packings/dense_5000.csv (about 3 contacts per sphere), at
//    rest, started with zero velocities and no tangential springs (skipped if the CSV is missing);
//  - drop: the initial lattice of the same spec after `--drop-steps` steps (spheres in flight,
//    the lowest layers landed).
// Every timed run copies the same starting state and runs `--steps` steps.
//
// Method: one untimed warm-up run per configuration, then `--repeats` rounds, each timing every
// configuration once (interleaved). Reported: the best (minimum) time of the rounds.
//   steps_per_s = steps / seconds
//   speedup     = steps_per_s / steps_per_s of the reference, same case
//   error       = max |x - x_ref| / R over spheres after the run (expected 0: bitwise equal)
// CSV rows on stdout; progress on stderr only when stderr is a terminal.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "kernels/packing/dem_omp.hpp"
#include "reference/particles/particle_set.hpp"

using namespace granrad::dem;

namespace {

struct Config {
  std::string backend;
  int threads;
};

struct Row {
  Config cfg;
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::array<double, 3>> x;
};

double timed_run(const DemSystem& start, int steps, Row& row) {
  std::unique_ptr<DemSystem> sys = row.cfg.backend == "reference" ? std::make_unique<DemSystem>(start)
                                                                   : std::make_unique<DemSystemOmp>(start, row.cfg.threads);
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) sys->step();
  const auto t1 = std::chrono::steady_clock::now();
  row.x.resize(sys->size());
  for (std::size_t p = 0; p < sys->size(); ++p) row.x[p] = sys->position(p);
  return std::chrono::duration<double>(t1 - t0).count();
}

double max_diff(const std::vector<std::array<double, 3>>& a, const std::vector<std::array<double, 3>>& ref, double R) {
  if (a.size() != ref.size()) return std::numeric_limits<double>::infinity();
  double d = 0;
  for (std::size_t p = 0; p < a.size(); ++p)
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a[p][k] - ref[p][k]));
  return d / R;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"DEM steps per second, reference vs OpenMP kernel (CSV on stdout)"};
  int repeats = 3, steps = 200, drop_steps = 20000;
  std::string pack = std::string(GRANRAD_SOURCE_DIR) + "/data/packings/dense_5000.toml";
  std::string bed = std::string(GRANRAD_SOURCE_DIR) + "/data/packings/dense_5000.csv";
  app.add_option("--repeats", repeats, "timed rounds per configuration (best of N is reported)")->check(CLI::PositiveNumber);
  app.add_option("--steps", steps, "DEM steps per timed run")->check(CLI::PositiveNumber);
  app.add_option("--drop-steps", drop_steps, "reference steps before timing the drop case (0: skip the case)");
  app.add_option("--pack", pack, "PACK.toml of the bed");
  app.add_option("--bed", bed, "settled packing CSV for the settled case (skipped if missing)");
  CLI11_PARSE(app, argc, argv);
  const bool tty = isatty(STDERR_FILENO) != 0;

  try {
    const PackSpec spec = load_pack_file(pack);
    std::vector<std::pair<std::string, DemSystem>> cases;
    if (std::filesystem::exists(bed)) {
      DemSystem sys(spec);
      std::vector<std::array<double, 3>> x, v;
      for (const auto& p : granrad::read_packing_csv(bed)) {
        x.push_back({p.x, p.y, p.z});
        v.push_back({0, 0, 0});
      }
      sys.set_particles(x, v);
      cases.emplace_back("settled_" + std::to_string(x.size()), sys);
    }
    if (drop_steps > 0) {
      DemSystemOmp sys(spec, 2);  // bitwise the reference's trajectory, faster
      for (int s = 0; s < drop_steps; ++s) sys.step();
      cases.emplace_back("drop_" + std::to_string(sys.size()), DemSystem(sys));
    }
    const std::vector<Config> configs = {{"reference", 1}, {"openmp", 1}, {"openmp", 2}};
    std::printf("case,backend,threads,particles,steps,seconds,steps_per_s,speedup,error,git\n");
    for (const auto& [name, start] : cases) {
      std::vector<Row> rows(configs.size());
      for (std::size_t k = 0; k < configs.size(); ++k) {
        rows[k].cfg = configs[k];
        if (tty) std::fprintf(stderr, "%s: warm-up %s/%d\n", name.c_str(), configs[k].backend.c_str(), configs[k].threads);
        timed_run(start, steps, rows[k]);
      }
      for (int r = 0; r < repeats; ++r)
        for (std::size_t k = 0; k < configs.size(); ++k) {
          const double t = timed_run(start, steps, rows[k]);
          rows[k].best = std::min(rows[k].best, t);
          if (tty)
            std::fprintf(stderr, "%s: round %d/%d %s/%d %.4f s\n", name.c_str(), r + 1, repeats,
                         configs[k].backend.c_str(), configs[k].threads, t);
        }
      const double ref_sps = steps / rows[0].best;
      for (const Row& w : rows) {
        const double sps = steps / w.best;
        std::printf("%s,%s,%d,%zu,%d,%.6f,%.4e,%.3f,%.3e,%s\n", name.c_str(), w.cfg.backend.c_str(), w.cfg.threads,
                    start.size(), steps, w.best, sps, sps / ref_sps, max_diff(w.x, rows[0].x, spec.radius), GRANRAD_GIT);
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
