// Reference and kernels stay equal (issue 4): the OpenMP contact-conduction kernel
// (kernels/contact/contact_conduction_omp, a particle-centric gather over a CSR adjacency) gives
// the reference's heat rates (particles and walls) to 1e-12 relative on seeded random contact
// networks, for 1 and 2 threads, and is deterministic at a fixed thread count. By construction it
// is bitwise equal (each row sums the same terms H (T_other - T_self) in the reference's contact
// order; see the kernel's header), so without FMA contraction the checks also assert exact
// equality.
#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "kernels/contact/contact_conduction_omp.hpp"
#include "reference/contact/contact_network.hpp"

using namespace granrad;

namespace {

struct Network {
  ContactList list;
  std::vector<double> T, Tw;
};

// n particles, m contacts (about 1 in 20 with one of n_walls walls), random Hertzian contacts with
// the model's conductances (two materials, gas layer), random temperatures.
Network random_network(std::size_t n, std::size_t m, std::size_t n_walls, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> pd(0, int(n) - 1), wd(0, int(n_walls) - 1), wall(0, 19);
  std::uniform_real_distribution<double> rd(0.002, 0.03), dd(-2e-6, 2e-5), kd(1.0, 150.0), Td(300.0, 1300.0);
  Network net;
  net.list.n_particles = n;
  net.list.n_walls = n_walls;
  std::vector<double> R(n), k(n), kw(n_walls);
  for (std::size_t p = 0; p < n; ++p) R[p] = rd(gen), k[p] = kd(gen);
  for (double& v : kw) v = kd(gen);
  for (std::size_t c = 0; c < m; ++c) {
    const int i = pd(gen);
    const bool to_wall = n_walls > 0 && wall(gen) == 0;
    int j = to_wall ? ContactList::wall_ref(wd(gen)) : pd(gen);
    if (j == i) j = (i + 1) % int(n);
    const double rs = to_wall ? R[std::size_t(i)] : R[std::size_t(i)] * R[std::size_t(j)] / (R[std::size_t(i)] + R[std::size_t(j)]);
    net.list.add(i, j, dd(gen), rs);
  }
  ContactConductanceModel model;
  model.k_gas = 0.06;
  set_conductances(net.list, k.data(), kw.data(), model);
  net.T.resize(n);
  net.Tw.resize(n_walls);
  for (double& t : net.T) t = Td(gen);
  for (double& t : net.Tw) t = Td(gen);
  return net;
}

// max |a - b| / max |b| (relative to the largest heat rate).
double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double scale = 0, d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, std::abs(b[i]));
    d = std::max(d, std::abs(a[i] - b[i]));
  }
  return scale > 0 ? d / scale : d;
}

#ifdef __FMA__
constexpr bool expect_bitwise = false;  // contraction may differ between the two loops
#else
constexpr bool expect_bitwise = true;
#endif

}  // namespace

TEST_CASE("openmp contact kernel equals the reference", "[equivalence][contact]") {
  const int threads = GENERATE(1, 2);
  const std::size_t n_walls = GENERATE(std::size_t(0), std::size_t(3));
  INFO(threads << " thread(s), " << n_walls << " walls");
  const Network net = random_network(5000, 15000, n_walls, 2024u + unsigned(n_walls));
  ContactConduction ref(net.list);
  std::vector<double> Qr(5000), Qwr(n_walls), Qk(5000, -1.0), Qwk(n_walls, -1.0);
  ref.heat_rates(net.T.data(), net.Tw.data(), Qr.data(), Qwr.data());
  omp_set_num_threads(threads);
  ContactConductionOmp omp(net.list);
  omp.heat_rates(net.T.data(), net.Tw.data(), Qk.data(), Qwk.data());
  CHECK(max_rel_diff(Qk, Qr) <= 1e-12);
  if (n_walls > 0) CHECK(max_rel_diff(Qwk, Qwr) <= 1e-12);
  if (expect_bitwise) {
    CHECK(Qk == Qr);
    CHECK(Qwk == Qwr);
  }
  // Without the wall output the particle rates are unchanged.
  std::vector<double> Qn(5000);
  omp.heat_rates(net.T.data(), net.Tw.data(), Qn.data());
  CHECK(Qn == Qk);
  // Energy: particles + walls sum to zero to round-off (walls present).
  if (n_walls > 0) {
    double s = 0, mag = 0;
    for (double q : Qk) s += q, mag += std::abs(q);
    for (double q : Qwk) s += q, mag += std::abs(q);
    CHECK(std::abs(s) <= 1e-13 * mag);
  }
}

TEST_CASE("openmp contact kernel: particles without contacts, an empty network", "[equivalence][contact]") {
  omp_set_num_threads(2);
  ContactList empty;
  empty.n_particles = 7;
  ContactConductionOmp k(empty);
  std::vector<double> T(7, 500.0), Q(7, 1.0);
  k.heat_rates(T.data(), nullptr, Q.data());
  CHECK(Q == std::vector<double>(7, 0.0));
  const Network net = random_network(1000, 300, 1, 5);  // many isolated particles
  ContactConduction ref(net.list);
  ContactConductionOmp omp(net.list);
  std::vector<double> Qr(1000), Qk(1000, 9.0), Qwr(1), Qwk(1);
  ref.heat_rates(net.T.data(), net.Tw.data(), Qr.data(), Qwr.data());
  omp.heat_rates(net.T.data(), net.Tw.data(), Qk.data(), Qwk.data());
  CHECK(max_rel_diff(Qk, Qr) <= 1e-12);
  CHECK(max_rel_diff(Qwk, Qwr) <= 1e-12);
}

TEST_CASE("openmp contact kernel is deterministic at a fixed thread count", "[equivalence][contact]") {
  const Network net = random_network(5000, 15000, 2, 99);
  omp_set_num_threads(2);
  ContactConductionOmp k1(net.list), k2(net.list);
  std::vector<double> a(5000), b(5000), aw(2), bw(2);
  k1.heat_rates(net.T.data(), net.Tw.data(), a.data(), aw.data());
  k2.heat_rates(net.T.data(), net.Tw.data(), b.data(), bw.data());
  CHECK(a == b);  // bitwise
  CHECK(aw == bw);
  k1.heat_rates(net.T.data(), net.Tw.data(), b.data(), bw.data());  // repeated call, same object
  CHECK(a == b);
  CHECK(aw == bw);
  omp_set_num_threads(1);
  k1.heat_rates(net.T.data(), net.Tw.data(), b.data(), bw.data());  // and across thread counts
  CHECK(a == b);
}
