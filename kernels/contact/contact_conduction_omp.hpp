#pragma once
// OpenMP twin of reference/contact/contact_network (ContactConduction::heat_rates): a
// particle-centric GATHER over a CSR adjacency, so no two threads ever write the same Q (no
// atomics, no races, no per-thread buffers).
//
// Rows: one per particle (0..n_particles-1), then one per wall (n_particles + w). The entries of a
// row are the row's contacts in INCREASING contact index (built once, at construction, by a
// counting sort that scans the contacts in list order), each storing the contact's conductance H
// and the other side (a particle, or a wall: its temperature from T_wall). A row's sum
//   Q[row] = (((0 + H_1 (T_o1 - T_self)) + H_2 (T_o2 - T_self)) + ...)
// is BITWISE the reference's: the reference adds, in contact order from 0, +q = H (T_j - T_i) to
// Q[i] and -q to Q[j]; on the j side, Q - H (T_j - T_i) = Q + H (T_i - T_j) exactly (IEEE
// negation is exact and round-to-nearest is symmetric, so H (T_i - T_j) = -(H (T_j - T_i))).
// Same operands, same operations, same order: equal at any thread count, so the 1e-12
// relative bound holds with all the margin. The one caveat is floating-point contraction: a build
// with FMA enabled (e.g. -march=native) may fuse acc + H d in one loop and not in the other; the
// results then differ by about one rounding per term (~1e-16 of the row's largest term), still far
// inside 1e-12 (the equivalence test checks the bound always, bitwise equality without __FMA__).
//
// Schedule: one static worksharing loop over rows (one barrier per call; wall rows, which may be
// long, come last). heat_rates() allocates nothing and writes no member (const, reentrant).
#include <vector>

#include "reference/contact/contact_network.hpp"

namespace granrad {

class ContactConductionOmp final : public ContactConduction {
 public:
  explicit ContactConductionOmp(ContactList contacts);

  void heat_rates(const double* T_p, const double* T_wall, double* Q, double* Q_wall = nullptr) const override;

 private:
  struct Entry {
    double H;   // the contact's conductance [W/K]
    int other;  // the other side: particle index >= 0, or ContactList::wall_ref(w) < 0
  };
  std::vector<std::size_t> row_start_;  // n_rows + 1
  std::vector<Entry> entries_;          // row-major, one stream (16 bytes per entry)
};

}  // namespace granrad
