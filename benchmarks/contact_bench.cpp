// Contact conduction throughput: contacts per second of ContactConduction::heat_rates() for the
// reference (reference/contact/contact_network, serial scatter over contacts) and the OpenMP
// kernel (kernels/contact/contact_conduction_omp, CSR gather over particles) at 1 and 2 threads,
// side by side in one run.
//
// Cases: seeded random networks of 5000 particles / 15000 contacts and (unless --quick) 50000 /
// 150000 (3 walls, ~5% wall contacts; random indices, i.e. no locality: a pessimistic memory
// pattern compared with a spatially sorted packing). Every timed run calls heat_rates()
// `calls` times (calls chosen so a run is 1.5e8 contact evaluations) on the same inputs. The
// kernel's CSR is built once, outside the timing (setup cost, like the contact search).
//
// Method: one untimed warm-up run per configuration, then `--repeats` rounds, each timing every
// configuration once (interleaved). Reported: the best (minimum) time of the rounds.
//   contacts_per_s = contacts * calls / seconds
//   speedup        = contacts_per_s / contacts_per_s of the reference, same case
//   error          = max |Q - Q_ref| / max |Q_ref| over particles (expected 0: bitwise)
// CSV rows on stdout; progress on stderr only when stderr is a terminal.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "kernels/contact/contact_conduction_omp.hpp"
#include "kernels/register.hpp"
#include "reference/contact/contact_network.hpp"

namespace {

constexpr double evaluations_per_run = 1.5e8;
constexpr std::size_t n_walls = 3;

struct Network {
  granrad::ContactList list;
  std::vector<double> T, Tw;
};

Network make_network(std::size_t n, std::size_t m) {
  using granrad::ContactList;
  std::mt19937 gen(20261213u + unsigned(n));
  std::uniform_int_distribution<int> pd(0, int(n) - 1), wd(0, int(n_walls) - 1), wall(0, 19);
  std::uniform_real_distribution<double> rd(0.002, 0.03), dd(1e-7, 2e-5), Td(300.0, 1300.0);
  Network net;
  net.list.n_particles = n;
  net.list.n_walls = n_walls;
  std::vector<double> R(n), k(n, 30.0), kw(n_walls, 15.0);
  for (double& r : R) r = rd(gen);
  for (std::size_t c = 0; c < m; ++c) {
    const int i = pd(gen);
    const bool to_wall = wall(gen) == 0;
    int j = to_wall ? ContactList::wall_ref(wd(gen)) : pd(gen);
    if (j == i) j = (i + 1) % int(n);
    const double Ri = R[std::size_t(i)];
    net.list.add(i, j, dd(gen), to_wall ? Ri : Ri * R[std::size_t(j)] / (Ri + R[std::size_t(j)]));
  }
  granrad::ContactConductanceModel model;
  model.k_gas = 0.06;
  granrad::set_conductances(net.list, k.data(), kw.data(), model);
  net.T.resize(n);
  net.Tw.resize(n_walls);
  for (double& t : net.T) t = Td(gen);
  for (double& t : net.Tw) t = Td(gen);
  return net;
}

struct Config {
  std::string backend;
  int threads;
};

struct Row {
  Config cfg;
  int threads_in_force = 1;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> Q;
};

double timed_run(const granrad::ContactConduction& model, const Network& net, int calls, Row& row) {
  row.threads_in_force = row.cfg.backend == "reference" ? 1 : granrad::set_kernel_threads(row.cfg.threads);
  std::vector<double> Q(net.list.n_particles), Qw(n_walls);
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < calls; ++s) model.heat_rates(net.T.data(), net.Tw.data(), Q.data(), Qw.data());
  const auto t1 = std::chrono::steady_clock::now();
  row.Q = std::move(Q);
  return std::chrono::duration<double>(t1 - t0).count();
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& ref) {
  if (a.size() != ref.size()) return std::numeric_limits<double>::infinity();
  double scale = 0.0, d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, std::abs(ref[i]));
    d = std::max(d, std::abs(a[i] - ref[i]));
  }
  return scale > 0 ? d / scale : d;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Contact conduction throughput, reference vs OpenMP kernel (CSV on stdout)"};
  int repeats = 5;
  bool quick = false;
  app.add_option("--repeats", repeats, "timed rounds per configuration (best of N is reported)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--quick", quick, "only the 5000-particle case");
  CLI11_PARSE(app, argc, argv);
  const bool tty = isatty(STDERR_FILENO) != 0;

  try {
    std::vector<std::pair<std::size_t, std::size_t>> sizes = {{5000, 15000}};
    if (!quick) sizes.push_back({50000, 150000});
    const std::vector<Config> configs = {{"reference", 1}, {"openmp", 1}, {"openmp", 2}};
    std::printf("case,backend,threads,contacts,seconds,contacts_per_s,speedup,error,git\n");
    for (const auto& [n, m] : sizes) {
      const Network net = make_network(n, m);
      const int calls = std::max(1, int(std::lround(evaluations_per_run / double(m))));
      const std::string name = "random_" + std::to_string(n) + "p_" + std::to_string(m) + "c";
      const granrad::ContactConduction ref(net.list);
      const granrad::ContactConductionOmp omp(net.list);
      std::vector<Row> rows(configs.size());
      auto model_of = [&](const Config& c) -> const granrad::ContactConduction& {
        return c.backend == "reference" ? ref : static_cast<const granrad::ContactConduction&>(omp);
      };
      for (std::size_t k = 0; k < configs.size(); ++k) {
        rows[k].cfg = configs[k];
        if (tty) std::fprintf(stderr, "%s: warm-up %s/%d\n", name.c_str(), configs[k].backend.c_str(), configs[k].threads);
        timed_run(model_of(configs[k]), net, calls, rows[k]);
      }
      for (int r = 0; r < repeats; ++r)
        for (std::size_t k = 0; k < configs.size(); ++k) {
          const double t = timed_run(model_of(configs[k]), net, calls, rows[k]);
          rows[k].best = std::min(rows[k].best, t);
          if (tty)
            std::fprintf(stderr, "%s: round %d/%d %s/%d %.4f s\n", name.c_str(), r + 1, repeats,
                         configs[k].backend.c_str(), configs[k].threads, t);
        }
      const double work = double(m) * calls;
      const double ref_cps = work / rows[0].best;
      for (const Row& w : rows) {
        const double cps = work / w.best;
        std::printf("%s,%s,%d,%zu,%.6f,%.4e,%.3f,%.3e,%s\n", name.c_str(), w.cfg.backend.c_str(), w.threads_in_force,
                    m, w.best, cps, cps / ref_cps, max_rel_diff(w.Q, rows[0].Q), GRANRAD_GIT);
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "contact_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
