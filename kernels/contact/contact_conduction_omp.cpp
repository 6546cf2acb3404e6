#include "kernels/contact/contact_conduction_omp.hpp"

#include <utility>

namespace granrad {

ContactConductionOmp::ContactConductionOmp(ContactList contacts) : ContactConduction(std::move(contacts)) {
  const ContactList& c = contacts_;
  const std::size_t np = c.n_particles, rows = np + c.n_walls;
  auto row_of = [np](int j) { return j >= 0 ? std::size_t(j) : np + std::size_t(ContactList::wall_index(j)); };
  row_start_.assign(rows + 1, 0);
  for (std::size_t k = 0; k < c.size(); ++k) {
    ++row_start_[std::size_t(c.i[k]) + 1];
    ++row_start_[row_of(c.j[k]) + 1];
  }
  for (std::size_t r = 0; r < rows; ++r) row_start_[r + 1] += row_start_[r];
  entries_.resize(row_start_[rows]);
  std::vector<std::size_t> fill(row_start_.begin(), row_start_.end() - 1);
  for (std::size_t k = 0; k < c.size(); ++k) {  // list order: each row's entries by increasing k
    const std::size_t ri = std::size_t(c.i[k]), rj = row_of(c.j[k]);
    entries_[fill[ri]++] = Entry{c.H[k], c.j[k]};  // the other side of i: particle j or wall ref
    entries_[fill[rj]++] = Entry{c.H[k], c.i[k]};
  }
}

void ContactConductionOmp::heat_rates(const double* T_p, const double* T_wall, double* Q, double* Q_wall) const {
  const std::size_t np = contacts_.n_particles, nw = contacts_.n_walls;
  const long rows = long(np + (Q_wall ? nw : 0));
  const std::size_t* const start = row_start_.data();
  const Entry* const entry = entries_.data();
  // One worksharing loop (one barrier per call). Wall references (other < 0) are rare and
  // predictable; wall rows (r >= np) come last.
#pragma omp parallel for schedule(static)
  for (long r = 0; r < rows; ++r) {
    const double Ts = std::size_t(r) < np ? T_p[r] : T_wall[std::size_t(r) - np];
    double acc = 0.0;
    for (std::size_t e = start[r]; e < start[r + 1]; ++e) {
      const int o = entry[e].other;
      const double To = o >= 0 ? T_p[o] : T_wall[ContactList::wall_index(o)];
      acc += entry[e].H * (To - Ts);
    }
    if (std::size_t(r) < np)
      Q[r] = acc;
    else
      Q_wall[std::size_t(r) - np] = acc;
  }
}

}  // namespace granrad
