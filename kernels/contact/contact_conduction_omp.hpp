#pragma once
// OpenMP twin of reference/contact/contact_network (ContactConduction::heat_rates): a row-centric
// GATHER, so no two threads ever write the same Q (no atomics, no races, no per-thread buffers),
// laid out so that the hot loop streams its operands and runs several independent sums at once.
//
// Rows: one per particle (0..n_particles-1), then one per wall (n_particles + w). A row's sum is
//   Q[row] = (((0 + H_1 (T_o1 - T_self)) + H_2 (T_o2 - T_self)) + ...)
// over the row's contacts in INCREASING contact index, o the other side. That is BITWISE the
// reference's sum: the reference adds, in contact order from 0, +q = H (T_j - T_i) to Q[i] and -q
// to Q[j]; on the j side, Q - H (T_j - T_i) = Q + H (T_i - T_j) exactly (IEEE negation is exact
// and round-to-nearest is symmetric, so H (T_i - T_j) = -(H (T_j - T_i))). Same operands, same
// operations, same order: equal at any thread count, so the 1e-12 relative bound holds
// with all the margin.
//
// Layout (built once, at construction): "sliced ELLPACK". Rows are grouped in chunks of `lanes`
// rows; a chunk stores its entries column-major (entry e of lane 0..lanes-1, then e + 1, ...) and
// is as long as its longest row, shorter rows padded with H = 0 against their own temperature.
// The loop over a chunk then advances `lanes` independent sums per step with one trip count: no
// data-dependent row-end branch (the plain CSR gather mispredicted once per ~3 contacts) and
// `lanes` add chains in flight instead of one. To keep the padding small, rows are sorted by length
// (stable, longest first) within windows of `window` consecutive rows, which keeps the spatial
// locality of a spatially ordered packing. Particle rows and wall rows never share a chunk, so
// without Q_wall the wall chunks are skipped. A wall given per contact (n_walls ~ wall contacts)
// costs one length-1 row, i.e. 1/lanes of a chunk step.
//
// Exactness of the padding: a pad adds 0 * (T_self - T_self) = +0 for a finite T_self, and
// acc + (+0) = acc (acc is never -0: it starts at +0, and only -0 + -0 gives -0). With an infinite
// T_self (a meaningless input) a padded row gives NaN where the reference gives +-inf; rows
// without contacts get exactly 0 whatever their temperature (they sit in chunks of length 0, after
// the rows with contacts; tested).
// FMA caveat: a build with contraction (-march=native) may fuse acc + H d here and not in the
// reference; the difference is then about one rounding per term (~1e-16 of the row's largest
// term), far inside 1e-12 (the equivalence test asserts bitwise equality only without __FMA__).
//
// Schedule: each thread takes a contiguous range of chunks with an equal share of the work
// (entries plus a per-row cost, by binary search over the chunk offsets), so threads stay balanced
// when the rows differ in length (short wall rows all come last). The rows a chunk computes, and
// how, do not depend on the thread count: the result is the same at every thread count. One
// parallel region (one barrier) per call; heat_rates() allocates nothing and writes no member
// (const, reentrant).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "reference/contact/contact_network.hpp"

namespace granrad {

class ContactConductionOmp final : public ContactConduction {
 public:
  static constexpr int lanes = 8;                 // rows per chunk (measured: 8 beat 4, docs/contact.md)
  static constexpr std::size_t window = 256;      // rows sorted by length together

  explicit ContactConductionOmp(ContactList contacts);

  void heat_rates(const double* T_p, const double* T_wall, double* Q, double* Q_wall = nullptr) const override;
  // New values into the slots of the existing layout (no re-build): the time loop changes H
  // every step (k(T)) but the network only when particles re-enter.
  void update_conductances(const std::vector<double>& H) override;

  // Layout statistics (benchmark, docs): padded slots / (2 x contacts) >= 1.
  double padding_ratio() const;

 private:
  static constexpr std::uint32_t no_row = UINT32_MAX;  // an unused lane of the last chunk
  std::vector<std::uint32_t> lane_row_;      // chunk * lanes + lane -> row, or no_row
  std::vector<std::size_t> chunk_start_;     // n_chunks + 1: first slot of each chunk
  std::size_t particle_chunks_ = 0;          // chunks [0, particle_chunks_) hold particle rows
  std::vector<double> H_;                    // per slot: the contact's conductance [W/K] (0: pad)
  std::vector<std::int32_t> other_;          // per slot: particle >= 0, or ContactList::wall_ref(w)
  std::vector<std::int64_t> slot_contact_;   // per slot: its contact index, or -1 for a pad
};

}  // namespace granrad
