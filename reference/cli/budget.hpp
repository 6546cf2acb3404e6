#pragma once
// The memory a run will need, estimated from the scene before anything is assembled, and the
// checks of the sizes and the budget (docs/reliability.md, "The memory estimate"). Used by
// `granrad run` (before assembling) and `granrad check` (which prints the estimate).
//
// The estimate is a sum of terms, each bytes per unit measured on Release runs of this code
// (peak resident set, /usr/bin/time) and rounded up:
//   cells              200 B per cell (the mesh, the cell fields, outputs)         measured 70-130 B
//   dom                9 B per cell and direction (I_[d * ncell + c] and the walls)  measured 8.7 B
//   p1                 600 B per cell (the sparse matrix, the CG vectors)           measured 480 B
//   porous gas         2000 B per cell (fields, matrices, factorisation)           measured ~1100 B
//   particles          16 B per shell plus 600 B per sphere                        measured 15.6 B per shell
//   contacts           800 B per sphere (neighbour lists, ~12 candidates each)
//   mc_spheres         64 B per exchange factor, at most min(S^2, S rays) of them (S surfaces)
// plus 16 MiB for the program itself. The budget is min(limits::max_memory_bytes,
// limits::memory_fraction x physical memory).
// Units: bytes.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "reference/core/error.hpp"
#include "reference/core/format.hpp"
#include "reference/radiation/dom_options.hpp"
#include "reference/radiation/mc_spheres.hpp"
#include "reference/scene/limits.hpp"
#include "reference/scene/scene.hpp"

namespace granrad::budget {

struct MemoryTerm {
  std::string what;  // "dom: 48 directions"
  std::string key;   // the scene key that sets its size
  double bytes = 0;  // [bytes]
};
struct MemoryEstimate {
  std::vector<MemoryTerm> terms;
  double total = 0;   // [bytes]
  double budget = 0;  // [bytes]
};

// "12.3 MiB", "4.50 GiB".
inline std::string show_bytes(double b) {
  char s[64];
  if (b >= double(1ull << 30))
    std::snprintf(s, sizeof s, "%.2f GiB", b / double(1ull << 30));
  else
    std::snprintf(s, sizeof s, "%.1f MiB", b / double(1ull << 20));
  return s;
}

// The budget: the fixed limit, or less on a machine with less memory.
inline double memory_budget() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  double b = limits::max_memory_bytes;
  if (pages > 0 && page > 0) b = std::min(b, limits::memory_fraction * double(pages) * double(page));
  return b;
}

// The DOM's directions; InputError for n_theta or n_phi beyond their limit (they are read by
// the radiation family with lower bounds only).
inline double dom_directions(const Scene& s, const DomOptions& d, std::string& key) {
  if (d.quadrature == DomQuadrature::levelsymmetric) {
    key = "radiation.order";
    return double(d.sn_order) * (d.sn_order + 2);
  }
  for (auto [name, v] : {std::pair<const char*, int>{"radiation.n_theta", d.n_theta}, {"radiation.n_phi", d.n_phi}})
    if (v > limits::max_fvdom_bands)
      throw InputError(s.source, name,
                       "at most " + std::to_string(limits::max_fvdom_bands) + ", got " + std::to_string(v) + " (" +
                           show(4.0 * d.n_theta * d.n_phi) + " directions)");
  key = d.n_theta >= d.n_phi ? "radiation.n_theta" : "radiation.n_phi";
  return 4.0 * d.n_theta * d.n_phi;
}

inline MemoryEstimate estimate_memory(const Scene& s) {
  MemoryEstimate e;
  const double nx = double(s.faces[0].size() - 1), ny = double(s.faces[1].size() - 1),
               nz = double(s.faces[2].size() - 1);
  const double cells = nx * ny * nz, wall_faces = 2 * (nx * ny + ny * nz + nx * nz);
  e.terms.push_back({"program", "", 16.0 * (1 << 20)});
  e.terms.push_back({"cells: " + show(cells), "mesh", 200 * cells});
  double spheres = 0;
  for (std::size_t k = 0; k < s.particles.size(); ++k) {
    const auto& ps = s.particles[k];
    const double n = double(ps.spheres.size());
    spheres += n;
    const std::string set = "particles[" + std::to_string(k) + "]";
    const double shells = 16.0 * n * ps.n_shell, rest = 600 * n;
    e.terms.push_back(
        {"particles: set '" + ps.name + "', " + show(n) + " spheres of " + std::to_string(ps.n_shell) + " shells",
         shells > rest ? set + ".n_shell" : set + (ps.packing.empty() ? ".spheres" : ".packing"), shells + rest});
  }
  if (s.contact.model != ContactModel::none) e.terms.push_back({"contacts", "contact.model", 800 * spheres});
  if (s.radiation_model == "dom") {
    std::string key;
    const double ndir = dom_directions(s, dom_options(s), key);
    e.terms.push_back(
        {"dom: " + show(ndir) + " directions x " + show(cells) + " cells", key, 9 * ndir * (cells + wall_faces)});
  } else if (s.radiation_model == "p1") {
    e.terms.push_back({"p1: " + show(cells) + " cells", "mesh", 600 * cells});
  } else if (s.radiation_model == "mc_spheres") {
    if (const auto* m = dynamic_cast<const McOptions*>(s.radiation_options.get())) {
      const double surfaces = spheres + wall_faces;
      const double rays = std::max(double(m->rays_per_sphere), double(m->rays_per_face));
      e.terms.push_back({"mc_spheres: " + show(surfaces) + " surfaces",
                         rays < surfaces ? "radiation.rays_per_sphere" : "mesh",
                         64 * surfaces * std::min(surfaces, rays)});
    }
  }
  if (s.gas.flows()) e.terms.push_back({"porous gas: " + show(cells) + " cells", "gas.model", 2000 * cells});
  for (const auto& t : e.terms) e.total += t.bytes;
  e.budget = memory_budget();
  return e;
}

// InputError naming the key of the largest term when the estimate exceeds the budget.
inline void check_memory(const Scene& s, const MemoryEstimate& e) {
  if (e.total <= e.budget) return;
  const MemoryTerm* big = &e.terms.front();
  for (const auto& t : e.terms)
    if (t.bytes > big->bytes) big = &t;
  throw InputError(s.source, big->key,
                   "the run would need about " + show_bytes(e.total) + " of memory (the largest part: " + big->what +
                       ", " + show_bytes(big->bytes) + "); the budget is " + show_bytes(e.budget) +
                       " (docs/reliability.md)");
}

}  // namespace granrad::budget
