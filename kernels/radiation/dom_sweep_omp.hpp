#pragma once
// OpenMP twin of reference/radiation/dom_sweep: the same iteration and the same formulas
// (dom_formulas.hpp via DomSweep::sweep_direction), with the hot batch threaded:
// - sweep_all: directions are independent within an iteration (Jacobi boundary update), so
//   they are distributed over threads (static schedule); each writes only its own I_d.
// - accumulate_G: cells are distributed over threads; each cell still sums its directions in
//   index order, so G is bitwise the reference's at any thread count.
#include "reference/radiation/dom_sweep.hpp"

namespace granrad {

class DomSweepOmp final : public DomSweep {
 public:
  using DomSweep::DomSweep;
  std::string description() const override;

 protected:
  void sweep_all(const double* a, const double* E) override;
  void accumulate_G() override;
};

}  // namespace granrad
