#include "reference/packing/dem.hpp"

#include <algorithm>
#include <map>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <sstream>

#include <toml++/toml.h>

#include "reference/core/error.hpp"
#include "reference/scene/toml_reader.hpp"

namespace granrad::dem {

namespace {

constexpr double pi = 3.14159265358979323846;

std::string show(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// splitmix64: a fixed, portable generator (std distributions differ between libraries).
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  std::uint64_t below(std::uint64_t n) { return next() % n; }
};

int axis_of(const TomlTable& t, const std::string& key, const std::string& v) {
  require_choice(t, key, v, {"x", "y", "z"});
  return v[0] - 'x';
}

double e_star(const DemMaterial& m) { return m.young / (2 * (1 - m.poisson * m.poisson)); }

}  // namespace

// ---------------------------------------------------------------- contact model pieces

double tsuji_restitution(double alpha) {
  // xi'' = -max(0, xi^(3/2) + alpha xi^(1/4) xi'), xi(0) = 0, xi'(0) = 1 (units m* = K = v_in = 1);
  // the scaling delta = c xi, t = s tau leaves alpha unchanged, so e depends on alpha only.
  auto acc = [alpha](double x, double v) {
    const double xp = std::max(x, 0.0);
    return -std::max(0.0, xp * std::sqrt(xp) + alpha * std::sqrt(std::sqrt(xp)) * v);
  };
  const double h = 2e-4;
  double x = 0, v = 1;
  for (int n = 0; n < 1000000; ++n) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (n > 0 && xn <= 0) return -vn;  // the force vanishes at xi = 0: v is continuous there
    x = xn;
    v = vn;
  }
  return 0;
}

double tsuji_alpha(double e) {
  if (!(e > 0 && e <= 1)) throw SolverError("dem", "restitution must be in (0, 1], got " + show(e));
  if (e == 1) return 0;
  double lo = 0, hi = 1;
  while (tsuji_restitution(hi) > e) hi *= 2;
  for (int it = 0; it < 60 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (tsuji_restitution(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double hertz_contact_time(double m_eff, double r_eff, double e_eff, double v) {
  // t_c = 3.2145 (m*/K)^(2/5) v^(-1/5), K = (4/3) E* sqrt(R*), i.e. 2.868 (m*^2/(R* E*^2 v))^(1/5).
  const double K = 4.0 / 3.0 * e_eff * std::sqrt(r_eff);
  return 3.2145 * std::pow(m_eff / K, 0.4) * std::pow(v, -0.2);
}

const char* wall_name(int j) {
  static const char* names[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  return j < 0 && j >= -6 ? names[-j - 1] : "";
}

// ---------------------------------------------------------------- PACK.toml

PackSpec parse_pack_text(const std::string& text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(source_name, "",
                     "TOML syntax error at line " + std::to_string(b.line) + ", column " + std::to_string(b.column) +
                         ": " + std::string(e.description()));
  }
  PackSpec s;
  s.source = source_name;
  TomlTable top(root, source_name, "");
  s.title = top.get_string("title", "");
  s.count = require_at_least(top, "count", top.get_int("count"), 1);
  s.radius = require_positive(top, "radius", top.get_double("radius"));
  s.seed = std::uint64_t(require_at_least(top, "seed", top.get_int("seed"), 0));
  s.up = axis_of(top, "up", top.get_string("up", "z"));
  s.gravity = require_positive(top, "gravity", top.get_double("gravity", s.gravity));
  if (top.has("thin_to")) {
    s.thin_to = require_at_least(top, "thin_to", top.get_int("thin_to"), 1);
    if (s.thin_to > s.count)
      top.fail("thin_to", "cannot keep " + std::to_string(s.thin_to) + " of " + std::to_string(s.count) + " spheres");
    s.thin_seed = std::uint64_t(require_at_least(top, "thin_seed", top.get_int("thin_seed", 1), 0));
  } else if (top.has("thin_seed")) {
    top.fail("thin_seed", "is used only with thin_to");
  }
  {
    const TomlTable b = top.get_table("box");
    const V3 lo = b.get_vec3("min"), hi = b.get_vec3("max");
    const std::string per = b.get_string("periodic", "");
    for (char c : per) {
      if (c < 'x' || c > 'z') b.fail("periodic", "axes are letters x, y, z (e.g. \"x\" or \"xy\"), got \"" + per + "\"");
      if (s.periodic[c - 'x']) b.fail("periodic", "axis " + std::string(1, c) + " given twice");
      s.periodic[c - 'x'] = true;
    }
    for (int a = 0; a < 3; ++a) {
      if (!(hi[a] > lo[a])) b.fail("max", "must exceed min along " + std::string(1, char('x' + a)));
      if (hi[a] - lo[a] < 2 * s.radius * (s.periodic[a] ? 3 : 1))
        b.fail("max", "the box is narrower along " + std::string(1, char('x' + a)) + " than " +
                          (s.periodic[a] ? "three sphere diameters (periodic axis)" : "one sphere diameter"));
    }
    if (s.periodic[s.up]) b.fail("periodic", "the up axis (gravity) cannot be periodic");
    s.lo = lo;
    s.hi = hi;
    b.finish();
  }
  {
    const TomlTable m = top.get_table("material");
    s.material.density = require_positive(m, "density", m.get_double("density"));
    s.material.young = require_positive(m, "young", m.get_double("young"));
    s.material.poisson = m.get_double("poisson");
    if (!(s.material.poisson >= 0 && s.material.poisson < 0.5))
      m.fail("poisson", "Poisson ratio must be in [0, 0.5), got " + show(s.material.poisson));
    s.material.restitution = m.get_double("restitution");
    if (!(s.material.restitution >= 0.05 && s.material.restitution <= 1))
      m.fail("restitution", "must be in [0.05, 1], got " + show(s.material.restitution));
    s.material.friction = require_nonnegative(m, "friction", m.get_double("friction"));
    m.finish();
  }
  if (top.has("settle")) {
    const TomlTable t = top.get_table("settle");
    s.ke_threshold = require_positive(t, "kinetic_energy", t.get_double("kinetic_energy", s.ke_threshold));
    s.settle_steps = require_at_least(t, "steps", t.get_int("steps", s.settle_steps), 1);
    s.max_time = require_positive(t, "max_time", t.get_double("max_time", s.max_time));
    s.steps_per_contact = require_at_least(t, "steps_per_contact", t.get_int("steps_per_contact", s.steps_per_contact), 10);
    s.backend = t.get_string("backend", s.backend);
    require_choice(t, "backend", s.backend, {"reference", "openmp"});
    if (t.has("threads")) {
      if (s.backend != "openmp") t.fail("threads", "is used only with backend = \"openmp\"");
      s.threads = require_at_least(t, "threads", t.get_int("threads"), 1);
    }
    t.finish();
  }
  top.finish();
  return s;
}

PackSpec load_pack_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the packing file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_pack_text(ss.str(), path);
}

// ---------------------------------------------------------------- the simulation

DemSystem::DemSystem(const PackSpec& spec) : spec_(spec) {
  const double R = spec.radius;
  const DemMaterial& mat = spec.material;
  mass_ = mat.density * 4.0 / 3.0 * pi * R * R * R;
  inertia_ = 0.4 * mass_ * R * R;
  const double Es = e_star(mat);
  alpha_ = tsuji_alpha(mat.restitution);
  const double le = std::log(mat.restitution);
  const double zeta = mat.restitution < 1 ? -le / std::sqrt(pi * pi + le * le) : 0.0;
  // One contact type: R* and m* (pair: R/2, m/2; flat wall of the same material: R, m).
  auto law = [&](double r_eff, double m_eff) {
    ContactLaw c;
    c.K = 4.0 / 3.0 * Es * std::sqrt(r_eff);
    c.m_eff = m_eff;
    c.kt = 2.0 / 7.0 * 1.5 * c.K * std::sqrt(1e-3 * r_eff);  // (2/7) dF_e/ddelta at delta_ref = 1e-3 R*
    c.gt = 2 * zeta * std::sqrt(m_eff * c.kt);
    c.alpha = alpha_;
    c.mu = mat.friction;
    return c;
  };
  pp_ = law(R / 2, mass_ / 2);
  pw_ = law(R, mass_);

  // Lattice with seeded jitter: spacing 2.2 R (gap 0.2 R), jitter +-0.05 R per coordinate.
  Rng rng{spec.seed};
  const double sp = 2.2 * R;
  const int up = spec.up;
  const int a1 = (up + 1) % 3, a2 = (up + 2) % 3;
  auto sites = [&](int a, std::vector<double>& c) {
    const double L = spec.hi[a] - spec.lo[a];
    if (spec.periodic[a]) {
      const int n = std::max(1, int(std::floor(L / sp)));
      for (int k = 0; k < n; ++k) c.push_back(spec.lo[a] + (k + 0.5) * L / n);
    } else {
      const int n = std::max(1, int(std::floor((L - 2.2 * R) / sp)) + 1);
      const double used = (n - 1) * sp;
      for (int k = 0; k < n; ++k) c.push_back(spec.lo[a] + 0.5 * (L - used) + k * sp);
    }
  };
  std::vector<double> c1, c2;
  sites(a1, c1);
  sites(a2, c2);
  for (int layer = 0; int(x_.size()) < spec.count; ++layer)
    for (double p1 : c1)
      for (double p2 : c2) {
        if (int(x_.size()) == spec.count) break;
        V3 p{};
        p[up] = spec.lo[up] + 1.1 * R + layer * sp;
        p[a1] = p1;
        p[a2] = p2;
        for (int a = 0; a < 3; ++a) p[a] += 0.05 * R * (2 * rng.uniform() - 1);
        x_.push_back(p);
      }
  v_.assign(x_.size(), V3{});
  w_.assign(x_.size(), V3{});
  double top = 0;
  for (const auto& p : x_) top = std::max(top, p[up] - spec.lo[up]);
  const double vmax = std::sqrt(2 * spec.gravity * std::max(top, R)) + 1e-9;
  const double tc = std::min(hertz_contact_time(mass_ / 2, R / 2, Es, vmax), hertz_contact_time(mass_, R, Es, vmax));
  dt_ = tc / spec.steps_per_contact;
}

void DemSystem::set_particles(const std::vector<V3>& pos, const std::vector<V3>& vel) {
  x_ = pos;
  v_ = vel;
  w_.assign(x_.size(), V3{});
  springs_.clear();
}

void DemSystem::min_image(V3& d) const {
  for (int a = 0; a < 3; ++a)
    if (spec_.periodic[a]) {
      const double L = spec_.hi[a] - spec_.lo[a];
      d[a] -= L * std::round(d[a] / L);
    }
}

std::array<int, 3> DemSystem::Cells::cell_of(const V3& p) const {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) c[a] = std::clamp(int(std::floor((p[a] - lo[a]) / h[a])), 0, n[a] - 1);
  return c;
}

DemSystem::Cells DemSystem::build_cells() const {
  const std::size_t N = x_.size();
  const double R = spec_.radius;
  const int up = spec_.up;
  Cells cl;
  double top = spec_.hi[up];
  for (const auto& p : x_) top = std::max(top, p[up] + R);
  for (int a = 0; a < 3; ++a) {
    cl.lo[a] = spec_.lo[a];
    const double L = (a == up ? top : spec_.hi[a]) - spec_.lo[a];
    cl.n[a] = std::max(1, int(std::floor(L / (2 * R))));
    cl.h[a] = L / cl.n[a];
  }
  const int ncell = cl.n[0] * cl.n[1] * cl.n[2];
  cl.start.assign(ncell + 1, 0);
  std::vector<int> cell(N);
  for (std::size_t p = 0; p < N; ++p) cl.start[(cell[p] = cl.index(cl.cell_of(x_[p]))) + 1]++;
  for (int c = 0; c < ncell; ++c) cl.start[c + 1] += cl.start[c];
  cl.items.resize(N);
  std::vector<int> fill(cl.start.begin(), cl.start.end() - 1);
  for (std::size_t p = 0; p < N; ++p) cl.items[fill[cell[p]]++] = int(p);
  return cl;
}

int DemSystem::neighbour_cells(const Cells& cl, const V3& p, int nb[27]) const {
  const auto ci = cl.cell_of(p);
  int nn = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        std::array<int, 3> c{ci[0] + dx, ci[1] + dy, ci[2] + dz};
        bool ok = true;
        for (int a = 0; a < 3; ++a) {
          if (spec_.periodic[a]) c[a] = (c[a] % cl.n[a] + cl.n[a]) % cl.n[a];
          else if (c[a] < 0 || c[a] >= cl.n[a]) ok = false;
        }
        if (ok) nb[nn++] = cl.index(c);
      }
  std::sort(nb, nb + nn);
  return int(std::unique(nb, nb + nn) - nb);  // a periodic axis of < 3 cells wraps onto itself
}

V3 DemSystem::gravity_force() const {
  V3 g{};
  g[spec_.up] = -mass_ * spec_.gravity;
  return g;
}

V3 DemSystem::old_spring(long long key) const {
  auto it = std::lower_bound(springs_.begin(), springs_.end(), key,
                             [](const Spring& s, long long k) { return s.key < k; });
  return it != springs_.end() && it->key == key ? it->xi : V3{};
}

bool DemSystem::wall_contact(std::size_t i, int w, V3& f, V3& t, Spring& s) const {
  const int a = w / 2, side = w % 2;
  if (spec_.periodic[a] || (a == spec_.up && side == 1)) return false;  // no wall; no ceiling
  const double R = spec_.radius;
  const double delta = side == 0 ? R - (x_[i][a] - spec_.lo[a]) : R - (spec_.hi[a] - x_[i][a]);
  if (delta <= 0) return false;
  V3 n{};
  n[a] = side == 0 ? 1.0 : -1.0;  // from the wall into the sphere
  const V3 vc = wall_contact_velocity(v_[i], w_[i], n, R);
  const long long N = (long long)x_.size();
  s.key = (long long)i * (N + 6) + N + w;
  s.xi = old_spring(s.key);
  f = contact_force(pw_, n, delta, vc, s.xi, dt_);
  t = contact_torque(n, R, f);
  return true;
}

bool DemSystem::pair_contact(std::size_t i, std::size_t j, V3& f, V3& t, Spring& s) const {
  const double R = spec_.radius;
  V3 d = sub(x_[j], x_[i]);
  min_image(d);
  const double dist = std::sqrt(dot(d, d));
  const double delta = 2 * R - dist;
  if (delta <= 0 || dist == 0) return false;
  const V3 n = scale(d, 1.0 / dist);
  const V3 vr = pair_relative_velocity(v_[i], v_[j], w_[i], w_[j], n, R);
  s.key = (long long)i * ((long long)x_.size() + 6) + (long long)j;
  s.xi = old_spring(s.key);
  f = contact_force(pp_, n, delta, vr, s.xi, dt_);
  t = contact_torque(n, R, f);
  return true;
}

void DemSystem::compute_forces(std::vector<V3>& F, std::vector<V3>& T, std::vector<Spring>& next) {
  const std::size_t N = x_.size();
  const Cells cl = build_cells();
  const V3 g = gravity_force();
  for (std::size_t p = 0; p < N; ++p) F[p] = g;
  next.reserve(springs_.size() + 16);
  V3 f, t;
  Spring s;
  for (std::size_t i = 0; i < N; ++i) {
    for (int w = 0; w < 6; ++w)
      if (wall_contact(i, w, f, t, s)) {
        for (int b = 0; b < 3; ++b) {
          F[i][b] += f[b];
          T[i][b] += t[b];
        }
        next.push_back(s);
      }
    int nb[27];
    const int nn = neighbour_cells(cl, x_[i], nb);
    for (int k = 0; k < nn; ++k)
      for (int q = cl.start[nb[k]]; q < cl.start[nb[k] + 1]; ++q) {
        const std::size_t j = std::size_t(cl.items[q]);
        if (j <= i || !pair_contact(i, j, f, t, s)) continue;
        for (int b = 0; b < 3; ++b) {
          F[j][b] += f[b];
          F[i][b] -= f[b];
          T[i][b] += t[b];
          T[j][b] += t[b];
        }
        next.push_back(s);
      }
  }
  std::sort(next.begin(), next.end(), [](const Spring& a, const Spring& b) { return a.key < b.key; });
}

void DemSystem::step() {
  const std::size_t N = x_.size();
  const double dt = dt_;
  std::vector<V3> F(N, V3{}), T(N, V3{});
  std::vector<Spring> next;
  compute_forces(F, T, next);
  springs_ = std::move(next);
  // Symplectic Euler.
  for (std::size_t p = 0; p < N; ++p)
    for (int a = 0; a < 3; ++a) {
      v_[p][a] += F[p][a] / mass_ * dt;
      w_[p][a] += T[p][a] / inertia_ * dt;
      x_[p][a] += v_[p][a] * dt;
      if (spec_.periodic[a]) {
        const double L = spec_.hi[a] - spec_.lo[a];
        if (x_[p][a] < spec_.lo[a]) x_[p][a] += L;
        else if (x_[p][a] >= spec_.hi[a]) x_[p][a] -= L;
      }
    }
  time_ += dt;
  ++steps_;
}

double DemSystem::kinetic_energy() const {
  double e = 0;
  for (std::size_t p = 0; p < x_.size(); ++p) e += 0.5 * mass_ * dot(v_[p], v_[p]) + 0.5 * inertia_ * dot(w_[p], w_[p]);
  return e;
}

double DemSystem::translational_energy() const {
  double e = 0;
  for (std::size_t p = 0; p < x_.size(); ++p) e += 0.5 * mass_ * dot(v_[p], v_[p]);
  return e;
}

std::vector<Contact> DemSystem::contacts() const {
  std::vector<Contact> out;
  const std::size_t N = x_.size();
  const double R = spec_.radius;
  for (std::size_t i = 0; i < N; ++i) {
    for (int a = 0; a < 3; ++a) {
      if (spec_.periodic[a]) continue;
      for (int side = 0; side < 2; ++side) {
        if (a == spec_.up && side == 1) continue;
        const double delta = side == 0 ? R - (x_[i][a] - spec_.lo[a]) : R - (spec_.hi[a] - x_[i][a]);
        if (delta > 0) out.push_back({int(i), -(2 * a + side) - 1, delta, pw_.K * delta * std::sqrt(delta)});
      }
    }
    for (std::size_t j = i + 1; j < N; ++j) {  // O(N^2): called once at the end
      V3 d = sub(x_[j], x_[i]);
      min_image(d);
      const double delta = 2 * R - std::sqrt(dot(d, d));
      if (delta > 0) out.push_back({int(i), int(j), delta, pp_.K * delta * std::sqrt(delta)});
    }
  }
  return out;
}

double DemSystem::potential_energy() const {
  double e = 0;
  for (const auto& p : x_) e += mass_ * spec_.gravity * (p[spec_.up] - spec_.lo[spec_.up]);
  for (const auto& c : contacts()) e += 0.4 * c.normal_force * c.overlap;  // (2/5) K delta^(5/2)
  const long long N = (long long)x_.size();
  for (const auto& s : springs_) {
    const bool wall = s.key % (N + 6) >= N;
    e += 0.5 * (wall ? pw_.kt : pp_.kt) * dot(s.xi, s.xi);
  }
  return e;
}

namespace {
std::map<std::string, DemFactory>& dem_backends() {
  static std::map<std::string, DemFactory> t = {
      {"reference", [](const PackSpec& s) { return std::make_unique<DemSystem>(s); }}};
  return t;
}
}  // namespace

void register_dem_backend(const std::string& backend, DemFactory f) { dem_backends()[backend] = std::move(f); }

std::unique_ptr<DemSystem> make_dem_system(const PackSpec& spec) {
  const auto& t = dem_backends();
  const auto it = t.find(spec.backend);
  if (it == t.end()) {
    std::string names;
    for (const auto& [k, v] : t) names += (names.empty() ? "" : ", ") + k;
    throw InputError(spec.source, "settle.backend",
                     "backend \"" + spec.backend + "\" is not registered in this program (registered: " + names + ")");
  }
  return it->second(spec);
}

Bed settle(const PackSpec& spec) {
  const auto sys = make_dem_system(spec);
  return settle(spec, *sys);
}

Bed settle(const PackSpec& spec, DemSystem& sys, const std::function<void(const DemSystem&, double)>& progress,
           long long every) {
  const double R = spec.radius;
  const double unit = sys.mass() * spec.gravity * R;
  double top = 0;
  for (std::size_t p = 0; p < sys.size(); ++p) top = std::max(top, sys.position(p)[spec.up] - spec.lo[spec.up]);
  const double t_fall = std::sqrt(2 * top / spec.gravity);  // the top layer reaches the floor
  int quiet = 0;
  double ke = 0;
  while (true) {
    sys.step();
    ke = sys.translational_energy() / double(sys.size()) / unit;
    quiet = sys.time() > t_fall && ke < spec.ke_threshold ? quiet + 1 : 0;
    if (progress && every > 0 && sys.steps() % every == 0) progress(sys, ke);
    if (quiet >= spec.settle_steps) break;
    if (sys.time() > spec.max_time) {
      std::ostringstream m;
      m << "the bed did not come to rest within max_time = " << spec.max_time << " s (translational kinetic energy per particle "
        << ke << " m g R, criterion " << spec.ke_threshold << "); raise settle.max_time or lower the restitution";
      throw SolverError("dem", m.str());
    }
  }
  Bed bed;
  for (std::size_t p = 0; p < sys.size(); ++p) {
    const auto x = sys.position(p);
    if (x[spec.up] + R > spec.hi[spec.up] + 1e-9 * (spec.hi[spec.up] - spec.lo[spec.up]))
      throw SolverError("dem", "the settled bed overflows the box: sphere " + std::to_string(p) + " reaches " +
                                   show(x[spec.up] + R) + " m along the up axis, the box ends at " +
                                   show(spec.hi[spec.up]) + " m (fewer spheres or a taller box)");
    bed.x.push_back(x[0]);
    bed.y.push_back(x[1]);
    bed.z.push_back(x[2]);
    bed.r.push_back(R);
  }
  bed.contacts = sys.contacts();
  bed.time = sys.time();
  bed.steps = sys.steps();
  bed.dt = sys.dt();
  bed.ke_final = ke;
  bed.settled = true;
  if (spec.thin_to > 0 && spec.thin_to < spec.count) {
    Bed t = thin(bed, spec.thin_to, spec.thin_seed);
    return t;
  }
  return bed;
}

Bed thin(const Bed& bed, int keep, std::uint64_t seed) {
  const int n = int(bed.size());
  if (keep < 0 || keep > n) throw SolverError("dem", "cannot keep " + std::to_string(keep) + " of " + std::to_string(n) + " spheres");
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  Rng rng{seed};
  for (int k = n - 1; k > 0; --k) std::swap(idx[k], idx[rng.below(std::uint64_t(k) + 1)]);  // Fisher-Yates
  idx.resize(keep);
  std::sort(idx.begin(), idx.end());
  std::vector<int> renum(n, -1);
  Bed out = bed;
  out.x.clear();
  out.y.clear();
  out.z.clear();
  out.r.clear();
  out.contacts.clear();
  for (int k = 0; k < keep; ++k) {
    const int p = idx[k];
    renum[p] = k;
    out.x.push_back(bed.x[p]);
    out.y.push_back(bed.y[p]);
    out.z.push_back(bed.z[p]);
    out.r.push_back(bed.r[p]);
  }
  for (const auto& c : bed.contacts) {
    if (renum[c.i] < 0 || (c.j >= 0 && renum[c.j] < 0)) continue;
    Contact d = c;
    d.i = renum[c.i];
    if (c.j >= 0) d.j = renum[c.j];
    out.contacts.push_back(d);
  }
  return out;
}

void write_packing_csv(const std::string& path, const Bed& bed, const std::string& comment) {
  std::ofstream o(path, std::ios::binary);
  if (!o) throw InputError(path, "", "cannot write the packing file");
  std::istringstream c(comment);
  for (std::string line; std::getline(c, line);) o << "# " << line << "\n";
  o << "id,x,y,z,r\n";
  char b[200];
  for (std::size_t p = 0; p < bed.size(); ++p) {
    std::snprintf(b, sizeof b, "%zu,%.12g,%.12g,%.12g,%.12g\n", p, bed.x[p], bed.y[p], bed.z[p], bed.r[p]);
    o << b;
  }
  if (!o) throw InputError(path, "", "write failed");
}

void write_contacts_csv(const std::string& path, const Bed& bed) {
  std::ofstream o(path, std::ios::binary);
  if (!o) throw InputError(path, "", "cannot write the contacts file");
  o << "# contacts of the settled bed: j < 0 is a wall (-1 xmin ... -6 zmax); normal_force_N is the elastic Hertz force\n";
  o << "i,j,overlap_m,normal_force_N,wall\n";
  char b[200];
  for (const auto& c : bed.contacts) {
    std::snprintf(b, sizeof b, "%d,%d,%.9e,%.9e,%s\n", c.i, c.j, c.overlap, c.normal_force, wall_name(c.j));
    o << b;
  }
  if (!o) throw InputError(path, "", "write failed");
}

BedStats bed_stats(const PackSpec& spec, const Bed& bed) {
  BedStats s;
  const int up = spec.up;
  double top = spec.lo[up];
  double vol = 0;
  for (std::size_t p = 0; p < bed.size(); ++p) {
    const double x[3] = {bed.x[p], bed.y[p], bed.z[p]};
    top = std::max(top, x[up] + bed.r[p]);
    vol += 4.0 / 3.0 * pi * bed.r[p] * bed.r[p] * bed.r[p];
  }
  s.height = top - spec.lo[up];
  double area = 1;
  for (int a = 0; a < 3; ++a)
    if (a != up) area *= spec.hi[a] - spec.lo[a];
  s.porosity = 1 - vol / (area * s.height);
  double sum = 0;
  for (const auto& c : bed.contacts) {
    (c.j >= 0 ? s.pair_contacts : s.wall_contacts)++;
    sum += c.overlap;
    s.max_overlap = std::max(s.max_overlap, c.overlap);
  }
  if (!bed.contacts.empty()) s.mean_overlap = sum / double(bed.contacts.size());
  if (bed.size()) s.mean_coordination = 2.0 * double(s.pair_contacts) / double(bed.size());
  return s;
}

double slab_porosity(const PackSpec& spec, const Bed& bed, double lo, double hi) {
  const int up = spec.up;
  double area = 1;
  for (int a = 0; a < 3; ++a)
    if (a != up) area *= spec.hi[a] - spec.lo[a];
  // Volume of a sphere of radius r below the plane at height h above its lowest point
  // (0 <= h <= 2r): the cap pi h^2 (3 r - h) / 3.
  auto below = [](double r, double h) {
    h = std::clamp(h, 0.0, 2 * r);
    return pi * h * h * (3 * r - h) / 3;
  };
  double vol = 0;
  for (std::size_t p = 0; p < bed.size(); ++p) {
    const double x[3] = {bed.x[p], bed.y[p], bed.z[p]};
    const double r = bed.r[p], bottom = x[up] - r;
    vol += below(r, hi - bottom) - below(r, lo - bottom);
  }
  return 1 - vol / (area * (hi - lo));
}

}  // namespace granrad::dem
