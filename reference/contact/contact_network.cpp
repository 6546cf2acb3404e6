#include "reference/contact/contact_network.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "reference/contact/contact_formulas.hpp"

namespace granrad {

void ContactList::add(int pi, int pj, double overlap, double r_star) {
  i.push_back(pi);
  j.push_back(pj);
  delta.push_back(overlap);
  r_eff.push_back(r_star);
  a.push_back(contact::hertz_radius_from_overlap(r_star, overlap));
  H.push_back(0.0);
}

void ContactList::validate() const {
  const std::size_t n = i.size();
  if (j.size() != n || delta.size() != n || r_eff.size() != n || a.size() != n || H.size() != n)
    throw std::invalid_argument("ContactList: arrays of different sizes");
  for (std::size_t c = 0; c < n; ++c) {
    const std::string where = "ContactList: contact " + std::to_string(c);
    if (i[c] < 0 || std::size_t(i[c]) >= n_particles) throw std::invalid_argument(where + ": particle i out of range");
    if (j[c] >= 0) {
      if (std::size_t(j[c]) >= n_particles) throw std::invalid_argument(where + ": particle j out of range");
      if (j[c] == i[c]) throw std::invalid_argument(where + ": a particle in contact with itself");
    } else if (std::size_t(wall_index(j[c])) >= n_walls) {
      throw std::invalid_argument(where + ": wall out of range");
    }
    if (!(H[c] >= 0.0) || !std::isfinite(H[c])) throw std::invalid_argument(where + ": conductance negative or not finite");
  }
}

ContactList find_contacts(std::size_t n, const double* x, const double* y, const double* z, const double* r,
                          const std::vector<PlaneWall>& walls, const ContactSearch& search) {
  ContactList list;
  list.n_particles = n;
  list.n_walls = walls.size();
  const double* coord[3] = {x, y, z};
  const double tol = search.gap_tolerance;
  const bool seam = search.seam_axis >= 0 && search.seam_axis < 3;
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q = p + 1; q < n; ++q) {
      if (seam) {
        const double* s = coord[search.seam_axis];
        if ((s[p] < search.seam_position) != (s[q] < search.seam_position)) continue;
      }
      const double dx = x[q] - x[p], dy = y[q] - y[p], dz = z[q] - z[p];
      const double overlap = r[p] + r[q] - std::sqrt(dx * dx + dy * dy + dz * dz);
      if (overlap > -tol) list.add(int(p), int(q), overlap, contact::effective_radius(r[p], r[q]));
    }
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const PlaneWall& wall = walls[w];
      if (wall.axis < 0 || wall.axis > 2 || (wall.side != 1 && wall.side != -1))
        throw std::invalid_argument("find_contacts: wall " + std::to_string(w) + ": axis 0..2 and side +-1");
      const double dist = (coord[wall.axis][p] - wall.position) * wall.side;  // centre to plane
      const double overlap = r[p] - dist;
      if (overlap > -tol) list.add(int(p), ContactList::wall_ref(int(w)), overlap, contact::wall_effective_radius(r[p]));
    }
  return list;
}

void set_conductances(ContactList& contacts, const double* k_particle, const double* k_wall,
                      const ContactConductanceModel& model) {
  if (model.k_gas > 0.0 && !(model.l_min > 0.0)) throw std::invalid_argument("set_conductances: l_min must be > 0");
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const int j = contacts.j[c];
    const double kj = j >= 0 ? k_particle[j] : k_wall[ContactList::wall_index(j)];
    const double kh = contact::harmonic_mean(k_particle[contacts.i[c]], kj);
    const double a = contacts.a[c], rs = contacts.r_eff[c];
    double H = model.solid ? contact::solid_conductance(kh, a) : 0.0;
    const double h0 = contacts.delta[c] < 0.0 ? -contacts.delta[c] : 0.0;
    H += contact::gas_gap_conductance(model.k_gas, rs, a, h0, model.r_out_factor * rs, model.l_min);
    contacts.H[c] = H;
  }
}

ContactConduction::ContactConduction(ContactList contacts) : contacts_(std::move(contacts)) { contacts_.validate(); }

void ContactConduction::update_conductances(const std::vector<double>& H) {
  if (H.size() != contacts_.size()) throw std::invalid_argument("update_conductances: one conductance per contact expected");
  for (double h : H)
    if (!(h >= 0.0) || !std::isfinite(h)) throw std::invalid_argument("update_conductances: conductances must be finite and >= 0");
  contacts_.H = H;
}

void ContactConduction::heat_rates(const double* T_p, const double* T_wall, double* Q, double* Q_wall) const {
  const ContactList& c = contacts_;
  for (std::size_t p = 0; p < c.n_particles; ++p) Q[p] = 0.0;
  if (Q_wall)
    for (std::size_t w = 0; w < c.n_walls; ++w) Q_wall[w] = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const int i = c.i[k], j = c.j[k];
    const double Tj = j >= 0 ? T_p[j] : T_wall[ContactList::wall_index(j)];
    const double q = c.H[k] * (Tj - T_p[i]);  // into i from j [W]
    Q[i] += q;
    if (j >= 0)
      Q[j] -= q;
    else if (Q_wall)
      Q_wall[ContactList::wall_index(j)] -= q;
  }
}

}  // namespace granrad
