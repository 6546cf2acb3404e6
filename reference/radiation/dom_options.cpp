// The DOM's scene keys (dom_options.hpp).
#include "reference/radiation/dom_options.hpp"

#include <memory>
#include <string>

#include "reference/core/error.hpp"

namespace granrad {

DomOptions read_dom_options(const TomlTable& r) {
  DomOptions d;
  d.quadrature = get_choice(r, "quadrature", d.quadrature);
  if (d.quadrature == DomQuadrature::fvdom) {
    d.n_theta = require_at_least(r, "n_theta", r.get_int("n_theta", d.n_theta), 2);
    if (d.n_theta % 2) r.fail("n_theta", "must be even (so that the polar bands split at the equator)");
    d.n_phi = require_at_least(r, "n_phi", r.get_int("n_phi", d.n_phi), 1);
    const std::string ax = r.get_string("polar_axis", "z");
    require_choice(r, "polar_axis", ax, {"x", "y", "z"});
    d.polar_axis = ax == "x" ? 0 : ax == "y" ? 1 : 2;
  } else {
    d.sn_order = r.get_int("order", d.sn_order);
    if (d.sn_order != 2 && d.sn_order != 4 && d.sn_order != 6 && d.sn_order != 8)
      r.fail("order", "level-symmetric order must be 2, 4, 6 or 8, got " + std::to_string(d.sn_order));
  }
  d.scheme = get_choice(r, "scheme", d.scheme);
  d.boundary_solver = get_choice(r, "boundary_solver", d.boundary_solver);
  d.tolerance = require_positive(r, "tolerance", r.get_double("tolerance", d.tolerance));
  d.max_iterations = require_at_least(r, "max_iterations", r.get_int("max_iterations", d.max_iterations), 1);
  return d;
}

DomOptions& use_dom(Scene& scene) {
  auto d = std::make_shared<DomOptions>();
  if (const auto* old = dynamic_cast<const DomOptions*>(scene.radiation_options.get())) *d = *old;
  scene.radiation_model = "dom";
  scene.radiation_options = d;
  return *d;
}

const DomOptions& dom_options(const Scene& scene) {
  const auto* d = dynamic_cast<const DomOptions*>(scene.radiation_options.get());
  if (!d) throw SolverError("radiation", "the scene's radiation model '" + scene.radiation_model + "' has no DOM options");
  return *d;
}

}  // namespace granrad
