#include "kernels/contact/contact_conduction_omp.hpp"

#include <omp.h>

#include <algorithm>
#include <utility>

namespace granrad {

ContactConductionOmp::ContactConductionOmp(ContactList contacts) : ContactConduction(std::move(contacts)) {
  const ContactList& c = contacts_;
  const std::size_t np = c.n_particles, rows = np + c.n_walls;
  auto row_of = [np](int j) { return j >= 0 ? std::size_t(j) : np + std::size_t(ContactList::wall_index(j)); };

  // CSR by a counting sort that scans the contacts in list order, so each row's entries come in
  // increasing contact index (the reference's accumulation order).
  std::vector<std::size_t> start(rows + 1, 0);
  for (std::size_t k = 0; k < c.size(); ++k) {
    ++start[std::size_t(c.i[k]) + 1];
    ++start[row_of(c.j[k]) + 1];
  }
  for (std::size_t r = 0; r < rows; ++r) start[r + 1] += start[r];
  std::vector<std::size_t> csr_contact(start[rows]);
  std::vector<std::int32_t> csr_other(start[rows]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < c.size(); ++k) {
      const std::size_t ri = std::size_t(c.i[k]), rj = row_of(c.j[k]);
      csr_contact[fill[ri]] = k, csr_other[fill[ri]++] = c.j[k];  // i's other side: particle j or wall ref
      csr_contact[fill[rj]] = k, csr_other[fill[rj]++] = c.i[k];
    }
  }
  auto len = [&start](std::size_t r) { return start[r + 1] - start[r]; };

  // Row order: particle rows, then wall rows, each padded to whole chunks (so no chunk mixes the
  // two). Within each: the rows with contacts, sorted longest first within windows of
  // consecutive rows (stable: ties keep the original, spatial, order), padded to whole chunks;
  // then the rows without contacts, in chunks of length 0 (exactly 0, nothing read).
  auto append_rows = [&](std::size_t first, std::size_t last) {
    auto pad = [this] {
      while (lane_row_.size() % lanes != 0) lane_row_.push_back(no_row);
    };
    const std::size_t begin = lane_row_.size();
    for (std::size_t r = first; r < last; ++r)
      if (len(r) > 0) lane_row_.push_back(std::uint32_t(r));
    for (std::size_t w = begin; w < lane_row_.size(); w += window)
      std::stable_sort(lane_row_.begin() + std::ptrdiff_t(w),
                       lane_row_.begin() + std::ptrdiff_t(std::min(lane_row_.size(), w + window)),
                       [&](std::uint32_t a, std::uint32_t b) { return len(a) > len(b); });
    pad();
    for (std::size_t r = first; r < last; ++r)
      if (len(r) == 0) lane_row_.push_back(std::uint32_t(r));
    pad();
  };
  append_rows(0, np);
  particle_chunks_ = lane_row_.size() / lanes;
  append_rows(np, rows);
  const std::size_t chunks = lane_row_.size() / lanes;

  chunk_start_.assign(chunks + 1, 0);
  for (std::size_t ch = 0; ch < chunks; ++ch) {
    std::size_t longest = 0;
    for (int l = 0; l < lanes; ++l) {
      const std::uint32_t r = lane_row_[ch * lanes + std::size_t(l)];
      if (r != no_row) longest = std::max(longest, len(r));
    }
    chunk_start_[ch + 1] = chunk_start_[ch] + longest * lanes;
  }
  H_.assign(chunk_start_[chunks], 0.0);
  other_.assign(chunk_start_[chunks], 0);
  slot_contact_.assign(chunk_start_[chunks], -1);
  for (std::size_t ch = 0; ch < chunks; ++ch) {
    const std::size_t L = (chunk_start_[ch + 1] - chunk_start_[ch]) / lanes;
    for (int l = 0; l < lanes; ++l) {
      const std::uint32_t r = lane_row_[ch * lanes + std::size_t(l)];
      // A pad reads the row's own temperature (difference exactly 0). An unused lane reads
      // particle 0, which exists whenever the chunk has a slot (every contact has a particle i).
      const std::int32_t self = r == no_row ? 0 : r < np ? std::int32_t(r) : ContactList::wall_ref(int(r - np));
      for (std::size_t e = 0; e < L; ++e) {
        const std::size_t slot = chunk_start_[ch] + e * lanes + std::size_t(l);
        if (r != no_row && e < len(r)) {
          H_[slot] = c.H[csr_contact[start[r] + e]];
          slot_contact_[slot] = std::int64_t(csr_contact[start[r] + e]);
          other_[slot] = csr_other[start[r] + e];
        } else {
          other_[slot] = self;  // H stays 0
        }
      }
    }
  }
}

void ContactConductionOmp::update_conductances(const std::vector<double>& H) {
  ContactConduction::update_conductances(H);  // validates and keeps the list's copy
  const std::int64_t n = std::int64_t(H_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < n; ++s) {
    const std::int64_t c = slot_contact_[std::size_t(s)];
    if (c >= 0) H_[std::size_t(s)] = contacts_.H[std::size_t(c)];
  }
}

double ContactConductionOmp::padding_ratio() const {
  const std::size_t entries = 2 * contacts_.size();
  return entries > 0 ? double(H_.size()) / double(entries) : 1.0;
}

void ContactConductionOmp::heat_rates(const double* T_p, const double* T_wall, double* Q, double* Q_wall) const {
  const std::size_t np = contacts_.n_particles;
  const std::size_t chunks = Q_wall ? chunk_start_.size() - 1 : particle_chunks_;
  const std::uint32_t* const lane_row = lane_row_.data();
  const std::size_t* const chunk_start = chunk_start_.data();
  const double* const H = H_.data();
  const std::int32_t* const other = other_.data();
  // Work before chunk ch: its slots plus one unit per row (the row's own load and store).
  auto cost = [chunk_start](std::size_t ch) { return chunk_start[ch] + ch * lanes; };
  const std::size_t total = cost(chunks);

#pragma omp parallel
  {
    // This thread's chunks: [first chunk with cost >= share t, first with cost >= share t + 1).
    const std::size_t nth = std::size_t(omp_get_num_threads()), t = std::size_t(omp_get_thread_num());
    auto first_at = [&](std::size_t target) {
      std::size_t lo = 0, hi = chunks;
      while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (cost(mid) < target) lo = mid + 1;
        else hi = mid;
      }
      return lo;
    };
    const std::size_t begin = first_at(total / nth * t + total % nth * t / nth);
    const std::size_t end = t + 1 == nth ? chunks : first_at(total / nth * (t + 1) + total % nth * (t + 1) / nth);

    for (std::size_t ch = begin; ch < end; ++ch) {
      const std::uint32_t* const rows = lane_row + ch * lanes;
      double Ts[lanes], acc[lanes];
      for (int l = 0; l < lanes; ++l) {
        const std::uint32_t r = rows[l];
        Ts[l] = r < np ? T_p[r] : r != no_row ? T_wall[r - np] : 0.0;
        acc[l] = 0.0;
      }
      const std::size_t s_end = chunk_start[ch + 1];
      for (std::size_t s = chunk_start[ch]; s < s_end; s += lanes)
        for (int l = 0; l < lanes; ++l) {
          // Select the array, then index: a conditional move rather than a branch on the rare,
          // unpredictably placed wall entry.
          const std::int32_t o = other[s + std::size_t(l)];
          const double* const T = o >= 0 ? T_p : T_wall;
          const std::size_t idx = std::size_t(o >= 0 ? o : ContactList::wall_index(o));
          acc[l] += H[s + std::size_t(l)] * (T[idx] - Ts[l]);
        }
      for (int l = 0; l < lanes; ++l) {
        const std::uint32_t r = rows[l];
        if (r < np)
          Q[r] = acc[l];
        else if (r != no_row)
          Q_wall[r - np] = acc[l];
      }
    }
  }
}

}  // namespace granrad
