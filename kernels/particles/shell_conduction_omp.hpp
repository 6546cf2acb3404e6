#pragma once
// OpenMP twin of reference/particles/shell_conduction: the same per-particle arithmetic
// (shell_formulas.hpp, shell::step_particle), with the particles distributed over threads
// (static schedule). Particles are independent, each thread has its own scratch, and every
// particle's result depends only on its own inputs, so T and Q_eff are bitwise the reference's
// at any thread count.
//
// Scratch: one block of 4 n_shell doubles per thread, padded to a multiple of 64 bytes plus one
// 64-byte line (so neighbouring blocks never share a cache line, whatever the alignment of the
// vector's storage), allocated at construction for
// omp_get_max_threads() threads. step() allocates nothing unless the thread count has grown
// beyond every earlier call's (then the scratch grows once).
#include <vector>

#include "reference/particles/shell_conduction.hpp"

namespace granrad {

class ShellConductionOmp final : public ShellConduction {
 public:
  ShellConductionOmp(const Material& material, int n_shell, TimeScheme scheme);

  void step(double dt, std::size_t n, const double* R, const double* Q0, const double* H, double* T,
            double* Qeff) override;

 private:
  void reserve_threads(int threads);

  std::size_t stride_ = 0;  // doubles per thread block (4 n_shell rounded up to a multiple of 8, + 8)
  std::vector<double> thread_scratch_;
};

}  // namespace granrad
