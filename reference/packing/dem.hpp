#pragma once
// Soft-sphere DEM packing generator (issue 4): equal spheres dropped under gravity into a box
// with plane walls (optionally periodic axes), run until the bed is at rest; then positions,
// radii and the contact list. Serial and deterministic: the same spec and seed give the same
// bed bit for bit. Formulas and the rest criterion: docs/packing.md.
//
// Contact model (sphere-sphere and sphere-wall, the wall of the spheres' material, flat):
//  - normal: Hertz F_e = K delta^(3/2), K = (4/3) E* sqrt(R*) (shared/spec/exact.md), with the
//    damping of Tsuji, Tanaka & Ishida (Powder Technol. 71 (1992) 239):
//    F_n = K delta^(3/2) + alpha sqrt(m* K) delta^(1/4) d(delta)/dt, clamped at F_n >= 0.
//    With this form the restitution coefficient depends on alpha only (not on the impact
//    velocity); alpha(e) is found by integrating the dimensionless contact ODE
//    (tsuji_alpha()), not from a fitted table.
//  - tangential: linear spring-dashpot with Coulomb cap (Cundall & Strack, Geotechnique 29
//    (1979) 47): F_t = -k_t xi - gamma_t v_t, |F_t| <= mu F_n (spring reset to the cap on
//    slip), k_t = (2/7) dF_e/ddelta at delta_ref = 1e-3 R*, gamma_t = 2 zeta sqrt(m* k_t),
//    zeta = -ln e / sqrt(pi^2 + ln^2 e).
//  - integration: symplectic (semi-implicit) Euler for positions and rotations; time step
//    dt = t_c / steps_per_contact with the Hertz contact time
//    t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5) at the largest impact speed v = sqrt(2 g H_drop).
// The contact force formulas live in dem_formulas.hpp, shared with the OpenMP kernel
// (kernels/packing/dem_omp.hpp), which overrides only DemSystem::compute_forces().
#include <array>
#include <functional>
#include <memory>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "reference/packing/dem_formulas.hpp"

namespace granrad::dem {

struct DemMaterial {
  double density = 0;      // [kg/m3]
  double young = 0;        // E [Pa]
  double poisson = 0;      // nu [-]
  double restitution = 0;  // e in (0, 1]
  double friction = 0;     // mu >= 0 (sphere-sphere and sphere-wall)
};

struct PackSpec {
  std::string source;                 // file name (messages)
  std::string title;
  std::array<double, 3> lo{}, hi{};   // box [m]
  std::array<bool, 3> periodic{};     // periodic axes (no walls there)
  int up = 2;                         // gravity along -up; floor at lo[up], no ceiling
  double gravity = 9.81;              // [m/s2]
  int count = 0;
  double radius = 0;                  // [m]
  DemMaterial material;
  std::uint64_t seed = 1;
  // Rest criterion: mean translational kinetic energy per particle below ke_threshold * m g R
  // for settle_steps consecutive steps (rotation is left out: spin about a contact normal
  // meets no resistance in this model and does not move the bed).
  double ke_threshold = 1e-6;
  int settle_steps = 2000;
  double max_time = 20;               // [s] give up (error) after this simulated time
  int steps_per_contact = 50;         // dt = t_c / steps_per_contact
  double drop_height = 0;             // top of the initial lattice above the floor; 0: automatic
  int thin_to = -1;                   // keep this many spheres after settling (-1: all)
  std::uint64_t thin_seed = 1;
  // Force-loop backend ([settle] backend, threads): "reference" (serial, this file) or "openmp"
  // (kernels/packing/dem_omp.hpp). Both give the same bed bit for bit (same arithmetic, same
  // summation order); threads = 0: the OpenMP default.
  std::string backend = "reference";
  int threads = 0;
};

// Read a PACK.toml (docs/packing.md), strictly (unused keys are errors).
PackSpec parse_pack_text(const std::string& text, const std::string& source_name);
PackSpec load_pack_file(const std::string& path);

// Tsuji damping coefficient alpha giving restitution e for the Hertz + delta^(1/4) dashpot,
// with the force clamped at zero (solved by bisection over the dimensionless contact ODE).
double tsuji_alpha(double e);
// Restitution of that model for a given alpha (the dimensionless ODE, RK4).
double tsuji_restitution(double alpha);
// Hertz contact duration of an undamped impact at relative normal speed v.
double hertz_contact_time(double m_eff, double r_eff, double e_eff, double v);

struct Contact {
  int i = 0, j = 0;         // j < 0: wall -1 xmin, -2 xmax, -3 ymin, -4 ymax, -5 zmin, -6 zmax
  double overlap = 0;       // delta [m]
  double normal_force = 0;  // elastic Hertz force K delta^(3/2) [N]
};
const char* wall_name(int j);  // "xmin" for -1, ..., "" for j >= 0

struct Bed {
  std::vector<double> x, y, z, r;
  std::vector<Contact> contacts;
  double time = 0;       // simulated time [s]
  long long steps = 0;
  double dt = 0;
  double ke_final = 0;   // mean translational kinetic energy per particle / (m g R) at the end
  bool settled = false;
  std::size_t size() const { return r.size(); }
};

// The simulation, steppable for tests. step() = compute_forces() (the hot batch: cell list,
// contact detection, force and torque accumulation, new tangential springs), then symplectic
// Euler. A kernel overrides compute_forces() only, using the protected pieces below.
class DemSystem {
 public:
  explicit DemSystem(const PackSpec& spec);  // lattice with seeded jitter
  virtual ~DemSystem() = default;
  DemSystem(const DemSystem&) = default;
  DemSystem& operator=(const DemSystem&) = default;
  // Replace the particles (tests): positions, velocities, equal radius of the spec.
  void set_particles(const std::vector<std::array<double, 3>>& pos, const std::vector<std::array<double, 3>>& vel);
  // Move one sphere (tests: a round-off-sized perturbation); its velocity and springs are kept.
  void set_position(std::size_t p, const std::array<double, 3>& x) { x_[p] = x; }
  void step();
  std::size_t size() const { return x_.size(); }
  double dt() const { return dt_; }
  void set_dt(double dt) { dt_ = dt; }
  double time() const { return time_; }
  long long steps() const { return steps_; }
  double mass() const { return mass_; }
  double alpha() const { return alpha_; }
  std::array<double, 3> position(std::size_t p) const { return {x_[p][0], x_[p][1], x_[p][2]}; }
  std::array<double, 3> velocity(std::size_t p) const { return {v_[p][0], v_[p][1], v_[p][2]}; }
  std::array<double, 3> spin(std::size_t p) const { return {w_[p][0], w_[p][1], w_[p][2]}; }
  double kinetic_energy() const;    // translation + rotation [J]
  double translational_energy() const;  // translation only [J] (the rest criterion)
  double potential_energy() const;  // gravity (from the floor) + Hertz elastic + tangential springs [J]
  std::vector<Contact> contacts() const;  // current contacts (elastic normal force)
  std::size_t spring_count() const { return springs_.size(); }  // tangential springs in force
  const PackSpec& spec() const { return spec_; }

 protected:
  struct Spring {
    long long key;  // i (N + 6) + j for a pair i < j, i (N + 6) + N + w for wall w = 0..5 of sphere i
    V3 xi;          // [m]
  };
  // The cell list: cells of edge >= 2R over the box (the up axis up to the highest sphere);
  // particles listed per cell in index order.
  struct Cells {
    std::array<int, 3> n{};
    std::array<double, 3> lo{}, h{};
    std::vector<int> start, items;
    int index(const std::array<int, 3>& c) const { return (c[0] * n[1] + c[1]) * n[2] + c[2]; }
    std::array<int, 3> cell_of(const V3& p) const;
  };
  // The hot batch. F and T come in sized N and zero; on return they hold gravity + contact
  // forces and the contact torques; `next` holds the springs of the contacts now in force,
  // sorted by key. The reference visits particles i in index order; for each: its walls
  // (axis, then min before max), then the pairs j > i in the neighbour cells in increasing
  // cell index, each pair's force added to j and subtracted from i.
  virtual void compute_forces(std::vector<V3>& F, std::vector<V3>& T, std::vector<Spring>& next);

  // Pieces shared with kernels (each reads the state only; no side effects).
  Cells build_cells() const;
  // The distinct neighbour cells of the cell holding p (itself included), in increasing index;
  // returns their count (at most 27).
  int neighbour_cells(const Cells& cl, const V3& p, int nb[27]) const;
  V3 gravity_force() const;
  // Contact of sphere i with wall w = 2 axis + side (no ceiling): false if none; else the
  // force f on the sphere, its torque t and the new spring.
  bool wall_contact(std::size_t i, int w, V3& f, V3& t, Spring& s) const;
  // Contact of spheres i < j: false if none; else the force f on j (-f acts on i), the torque t
  // on both, and the new spring (key of (i, j)).
  bool pair_contact(std::size_t i, std::size_t j, V3& f, V3& t, Spring& s) const;
  V3 old_spring(long long key) const;  // the spring of the last step, 0 if the contact is new
  void min_image(V3& d) const;

  PackSpec spec_;
  double mass_, inertia_, alpha_, dt_;
  ContactLaw pp_, pw_;  // sphere-sphere, sphere-wall
  double time_ = 0;
  long long steps_ = 0;
  std::vector<V3> x_, v_, w_;
  std::vector<Spring> springs_;  // tangential springs of the last step, sorted by key
};

// Backends of the DEM force loop, keyed by [settle] backend: "reference" (DemSystem) is
// registered here, "openmp" (DemSystemOmp) by granrad::register_kernels().
using DemFactory = std::function<std::unique_ptr<DemSystem>(const PackSpec&)>;
void register_dem_backend(const std::string& backend, DemFactory f);
// The system of spec.backend; an InputError on settle.backend naming the registered ones.
std::unique_ptr<DemSystem> make_dem_system(const PackSpec& spec);

// Run the spec to rest (SolverError if max_time passes first), thin if asked, with the force
// loop of spec.backend (make_dem_system).
Bed settle(const PackSpec& spec);
// The same on a given system (built from spec, not yet stepped); `progress`, if set, is called
// every `every` steps with the system and the current mean translational kinetic energy per
// particle in m g R (long runs: benchmarks and scripts).
Bed settle(const PackSpec& spec, DemSystem& sys, const std::function<void(const DemSystem&, double)>& progress = {},
           long long every = 10000);
// Seeded random removal down to `keep` spheres (order of the survivors kept; contacts of
// removed spheres dropped, survivors renumbered).
Bed thin(const Bed& bed, int keep, std::uint64_t seed);

// Write packing.csv (header id,x,y,z,r, '#' comment lines first) and the contact list
// (i,j,overlap_m,normal_force_N,wall).
void write_packing_csv(const std::string& path, const Bed& bed, const std::string& comment);
void write_contacts_csv(const std::string& path, const Bed& bed);

// Bed statistics for docs: height of the top of the bed, porosity below that height, mean
// coordination number (sphere-sphere contacts only), contact counts, overlaps.
struct BedStats {
  double height = 0, porosity = 0, mean_coordination = 0, mean_overlap = 0, max_overlap = 0;
  std::size_t pair_contacts = 0, wall_contacts = 0;
};
BedStats bed_stats(const PackSpec& spec, const Bed& bed);
// Porosity of the slab lo <= x[up] <= hi across the whole box section: 1 - (sphere volume inside
// the slab, exact spherical caps) / (section area (hi - lo)). Spheres are taken whole across
// periodic boundaries (the section wraps); the parts of spheres overlapping a side wall
// (delta ~ 1e-5 R) count as inside.
double slab_porosity(const PackSpec& spec, const Bed& bed, double lo, double hi);

}  // namespace granrad::dem
