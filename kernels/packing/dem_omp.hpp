#pragma once
// OpenMP DEM force loop (issue 4, item 8): DemSystem with its hot batch, compute_forces() (contact
// detection + force accumulation), run over threads. The contact formulas are the reference's
// (reference/packing/dem_formulas.hpp, through DemSystem::wall_contact / pair_contact); only the
// loops change.
//
// Method: a per-particle gather over the reference's cell list. Particle i (threads take
// contiguous blocks of i, static schedule) sums its own force and torque, so no two threads write
// the same particle. Every pair is evaluated from both of its sides, each time through
// pair_contact(min, max) with the same inputs, so both sides see the bitwise same force; only the
// lower index stores the new tangential spring (key min (N + 6) + max), so each spring is written
// once and the old springs are only read. The terms of particle i are added in the reference's
// order (gravity; the pairs (p, i), p < i, in increasing p; i's walls; the pairs (i, j), j > i,
// in the reference's cell order), so the forces, the springs and hence the whole trajectory are
// bitwise equal to the reference at any thread count (tested in
// verification/equivalence/dem_equivalence_test.cpp). The price is that every contact is
// evaluated twice (docs/performance.md).
#include "reference/packing/dem.hpp"

namespace granrad::dem {

class DemSystemOmp : public DemSystem {
 public:
  // threads > 0: that many OpenMP threads for the force loop; 0: the OpenMP default.
  explicit DemSystemOmp(const PackSpec& spec, int threads = 0);
  // Continue from the state of another system (positions, velocities, spins, springs, time).
  DemSystemOmp(const DemSystem& state, int threads);
  int threads() const { return threads_; }

 protected:
  void compute_forces(std::vector<V3>& F, std::vector<V3>& T, std::vector<Spring>& next) override;

 private:
  int threads_;
};

}  // namespace granrad::dem
