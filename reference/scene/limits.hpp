#pragma once
// The input limits of granrad (docs/reliability.md, "Limits"): every size an input file or the
// command line controls, and the magnitudes whose powers the model takes, are checked against
// these before anything is allocated or solved. They are sized for the reference machine
// (2 cores, 24 GiB) with a margin, and generous against every scene, packing and PACK file in
// the repository (the largest: 5000 spheres, about 10^5 cells, 48 directions).
// Units: bytes, counts, K, m as named.
#include <cstddef>

namespace granrad::limits {

// ---- files ----
// A scene or PACK file is a few kB; 64 MiB still holds 10^6 inline spheres.
inline constexpr std::size_t max_toml_bytes = std::size_t(64) << 20;  // [bytes]
// A packing CSV of max_particles rows at ~100 bytes a row.
inline constexpr std::size_t max_csv_bytes = std::size_t(1) << 30;  // [bytes]
// Nesting of TOML keys and values (dotted-key parts, tables in tables, arrays in arrays): the
// TOML parser recurses once per level, and a file 10^5 levels deep overflows the stack; the
// deepest key of a scene has 4 parts (boundaries.xmin.patch[0].min).
inline constexpr int max_toml_depth = 64;

// ---- sizes ----
inline constexpr int max_axis_cells = 1000000;  // cells along one mesh axis
// Cells in all: 2e7 cells with the paper's 48 directions need ~9.6 GB (docs/reliability.md).
inline constexpr double max_total_cells = 2e7;
inline constexpr int max_fvdom_bands = 256;     // radiation.n_theta and radiation.n_phi
inline constexpr double max_particles = 1e7;    // spheres of all sets (and per packing CSV)
inline constexpr int max_output_times = 10000;  // time.output_times (one file each)
inline constexpr double max_time_steps = 1e8;   // time.end / time.dt
// `granrad pack`: spheres dropped, cells of the neighbour grid (box / sphere diameter per axis;
// a box in mm with radii in m needs ~10^12), and time steps (settle.max_time / dt).
inline constexpr int max_pack_count = 1000000;
inline constexpr double max_pack_grid_cells = 1e7;
inline constexpr double max_pack_steps = 1e9;
inline constexpr int max_settle_steps = 100000000;  // settle.steps
inline constexpr int max_steps_per_contact = 100000;
// The memory a run may need (estimate of reference/cli/budget.hpp): at most this much, and at
// most memory_fraction of the machine's physical memory.
inline constexpr double max_memory_bytes = 20.0 * (1ull << 30);  // [bytes]
inline constexpr double memory_fraction = 0.8;

// ---- magnitudes (physical plausibility; powers that overflow or underflow a double) ----
inline constexpr double max_temperature = 1e5;  // [K]: sigma T^4 = 5.7e12 W/m^2
inline constexpr double max_coordinate = 1e18;  // [m]: |x| of any coordinate (squared in distances)
inline constexpr double min_length = 1e-9;      // [m]: extents of the domain, sphere radii
inline constexpr double max_magnitude = 1e30;   // any other positive coefficient
inline constexpr double min_magnitude = 1e-30;

}  // namespace granrad::limits
