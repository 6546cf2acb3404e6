#include "reference/driver/problem.hpp"

#include <cmath>

#include "reference/core/constants.hpp"
#include "reference/particles/shell_registry.hpp"
#include "reference/radiation/registry.hpp"

namespace granrad {

std::unique_ptr<Problem> assemble(const Scene& scene, std::function<void(int, double)> progress) {
  auto p = std::make_unique<Problem>();
  p->scene = scene;
  p->mesh = Mesh(scene.faces);
  p->boundaries = make_radiation_boundaries(p->mesh, scene.boundaries);
  const Mesh& m = p->mesh;
  p->temperature.assign(m.cells(), scene.medium.temperature);
  p->absorption.assign(m.cells(), scene.medium.absorption);
  for (int k = 0; k < m.n(2); ++k)
    for (int j = 0; j < m.n(1); ++j)
      for (int i = 0; i < m.n(0); ++i) {
        const std::size_t c = m.index(i, j, k);
        const std::array<double, 3> x{m.centre(0, i), m.centre(1, j), m.centre(2, k)};
        for (const auto& r : scene.medium.regions)
          if (r.box.contains(x)) {
            p->absorption[c] = r.absorption;
            p->temperature[c] = r.temperature;
          }
      }
  p->emission.resize(m.cells());
  for (std::size_t c = 0; c < m.cells(); ++c) {
    const double T = p->temperature[c];
    p->emission[c] = 4.0 * p->absorption[c] * sigma_sb * T * T * T * T;  // grey medium: E = 4 a sigma T^4
  }
  RadiationSetup setup{&p->mesh, &p->boundaries, scene.dom, std::move(progress)};
  p->radiation = make_radiation_model(scene.radiation_model, scene.backend, setup);
  p->a_total = p->absorption;
  p->E_total = p->emission;
  // Particles: only when the scene has them.
  long long next_id = 0;
  for (const auto& spec : scene.particles)
    for (const auto& sp : spec.spheres) next_id = std::max(next_id, sp.id + 1);
  for (const auto& spec : scene.particles) {
    ParticleSet ps;
    ps.name = spec.name;
    ps.material = spec.material;
    ps.n_shell = spec.n_shell;
    ps.resize(spec.spheres.size());
    for (std::size_t i = 0; i < spec.spheres.size(); ++i) {
      const auto& sp = spec.spheres[i];
      ps.id[i] = sp.id >= 0 ? sp.id : next_id++;
      ps.x[i] = sp.x;
      ps.y[i] = sp.y;
      ps.z[i] = sp.z;
      ps.r[i] = sp.r;
      const double T0 = std::isfinite(sp.T) ? sp.T : spec.temperature;
      for (int k = 0; k < ps.n_shell; ++k) ps.T[i * ps.n_shell + k] = T0;
    }
    p->particles.push_back(std::move(ps));
    const TimeScheme ts = spec.scheme == "crank_nicolson" ? TimeScheme::crank_nicolson : TimeScheme::backward_euler;
    p->shells.push_back(make_shell_conduction(scene.backend, spec.material, spec.n_shell, ts));
  }
  if (!p->particles.empty()) {
    p->coupling = std::make_unique<ParticleCoupling>(p->mesh);
    p->coupling->update_geometry(p->particles);
  }
  if (scene.contact.model != "none") {
    p->contact = std::make_unique<ContactCoupling>(p->scene, p->particles);
    p->contact->rebuild(p->particles);
  }
  if (scene.gas.present) {  // convection or the contacts' gas layer use it
    p->gas.assign(m.cells(), scene.gas.state);
    for (int k = 0; k < m.n(2); ++k)
      for (int j = 0; j < m.n(1); ++j)
        for (int i = 0; i < m.n(0); ++i) {
          const std::array<double, 3> x{m.centre(0, i), m.centre(1, j), m.centre(2, k)};
          for (const auto& r : scene.gas.regions)
            if (r.box.contains(x)) p->gas[m.index(i, j, k)] = r.state;
        }
  }
  return p;
}

RunResult solve(Problem& p) {
  return summarize(p, p.radiation->solve(p.a_total, p.E_total));
}

RunResult summarize(const Problem& p, const RadiationStats& stats) {
  RunResult r;
  r.radiation = stats;
  r.radiation_description = p.radiation->description();
  const Mesh& m = p.mesh;
  EnergyBalance& e = r.energy;
  for (int side = 0; side < n_sides; ++side) {
    auto& w = r.walls[side];
    const auto& bs = p.boundaries.sides[side];
    w.kind = bs.kind;
    w.area = m.side_area(side);
    const auto ab = Mesh::side_axes(side);
    double Qin = 0, Qout = 0;
    for (int ib = 0; ib < m.n(ab[1]); ++ib)
      for (int ia = 0; ia < m.n(ab[0]); ++ia) {
        const std::size_t f = ia + std::size_t(m.n(ab[0])) * ib;
        const double A = m.face_area(side, ia, ib);
        Qin += p.radiation->q_in(side)[f] * A;
        Qout += p.radiation->q_out(side)[f] * A;
        if (bs.kind == BoundaryKind::wall && p.scene.radiation_model != "none") {
          const double T = bs.T[f];
          e.emitted += bs.eps[f] * sigma_sb * T * T * T * T * A;
        }
      }
    w.q_in = Qin / w.area;
    w.q_out = Qout / w.area;
    w.Q_net = Qin - Qout;
    w.q_net = w.Q_net / w.area;
    e.walls_net += w.Q_net;
  }
  if (p.scene.radiation_model != "none") {
    const auto& G = p.radiation->G();
    for (int k = 0; k < m.n(2); ++k)
      for (int j = 0; j < m.n(1); ++j)
        for (int i = 0; i < m.n(0); ++i) {
          const std::size_t c = m.index(i, j, k);
          const double V = m.volume(i, j, k);
          e.emitted += p.E_total[c] * V;
          e.medium_net += (p.a_total[c] * G[c] - p.E_total[c]) * V;
        }
  }
  e.residual = e.walls_net + e.medium_net;
  e.relative = e.emitted > 0 ? e.residual / e.emitted : 0.0;
  return r;
}

}  // namespace granrad
