#pragma once
// The options of the discrete ordinates model (radiation.model = "dom", Eqs. 11-21): the
// quadrature, the spatial scheme and the iteration control, read from the scene's [radiation]
// table by read_dom_options (keys and defaults: docs/scenes.md). The scene keeps them in its
// ModelOptions slot (reference/scene/model_options.hpp); DomSweep's factory downcasts.
#include <array>

#include "reference/core/enum_names.hpp"
#include "reference/scene/model_options.hpp"
#include "reference/scene/scene.hpp"
#include "reference/scene/toml_reader.hpp"

namespace granrad {

enum class DomQuadrature { fvdom, levelsymmetric };  // radiation.quadrature
enum class DomScheme { step };                       // radiation.scheme (Eq. 15)
// radiation.boundary_solver: how the wall radiosities and symmetry-plane intensities are made
// consistent with the field (dom_sweep.hpp): GMRES on the linear boundary system, or the plain
// fixed-point (source) iteration.
enum class DomBoundarySolver { gmres, fixed_point };
template <> struct EnumNames<DomQuadrature> { static constexpr std::array<const char*, 2> names{"fvdom", "levelsymmetric"}; };
template <> struct EnumNames<DomScheme> { static constexpr std::array<const char*, 1> names{"step"}; };
template <> struct EnumNames<DomBoundarySolver> {
  static constexpr std::array<const char*, 2> names{"gmres", "fixed_point"};
};

struct DomOptions final : ModelOptions {
  DomQuadrature quadrature = DomQuadrature::fvdom;
  int n_theta = 4;                   // fvdom: polar bands over [0, pi] (even)
  int n_phi = 3;                     // fvdom: azimuthal bands per quadrant
  int polar_axis = 2;                // fvdom: 0 x, 1 y, 2 z (OpenFOAM: z)
  int sn_order = 8;                  // levelsymmetric: N of S_N (2, 4, 6, 8)
  DomScheme scheme = DomScheme::step;  // spatial scheme of Eq. 15
  DomBoundarySolver boundary_solver = DomBoundarySolver::gmres;
  double tolerance = 1e-8;           // relative change of G between iterations (a bound on it: gmres)
  int max_iterations = 1000;         // sweeps of all directions per solve
};

// The DOM's keys of a [radiation] table (InputError naming the file and the key); the keys of
// the other quadrature are left unread, so finish() rejects them.
DomOptions read_dom_options(const TomlTable& radiation);

// For scenes built in code: makes the scene's radiation model "dom" and returns its options to
// set (a fresh copy of the DOM options it had, else the defaults; copies of the scene made
// before keep theirs).
DomOptions& use_dom(Scene& scene);
// The DOM options of a scene whose model is "dom"; throws SolverError otherwise.
const DomOptions& dom_options(const Scene& scene);

}  // namespace granrad
