#include "reference/radiation/registry.hpp"

#include <map>

#include "reference/core/error.hpp"
#include "reference/radiation/dom_sweep.hpp"
#include "reference/radiation/none.hpp"

namespace granrad {

namespace {
using Key = std::pair<std::string, std::string>;
std::map<Key, RadiationFactory>& table() {
  static std::map<Key, RadiationFactory> t = {
      {{"none", "reference"}, [](const RadiationSetup& s) { return std::make_unique<NoRadiation>(s); }},
      {{"dom", "reference"}, [](const RadiationSetup& s) { return std::make_unique<DomSweep>(s); }},
  };
  return t;
}
}  // namespace

const std::vector<std::string>& radiation_model_names() {
  static const std::vector<std::string> n = {"dom", "none"};
  return n;
}
const std::vector<std::string>& backend_names() {
  static const std::vector<std::string> n = {"reference", "openmp"};
  return n;
}

void register_radiation_model(const std::string& model, const std::string& backend, RadiationFactory f) {
  table()[{model, backend}] = std::move(f);
}

std::unique_ptr<RadiationModel> make_radiation_model(const std::string& model, const std::string& backend,
                                                     const RadiationSetup& setup) {
  auto& t = table();
  if (auto it = t.find({model, backend}); it != t.end()) return it->second(setup);
  bool has_kernels = false;
  for (const auto& [k, f] : t) has_kernels = has_kernels || (k.first == model && k.second != "reference");
  if (backend != "reference" && has_kernels)
    throw SolverError("radiation", "no '" + backend + "' variant of model '" + model + "' is registered");
  if (auto it = t.find({model, "reference"}); it != t.end()) return it->second(setup);
  throw SolverError("radiation", "unknown radiation model '" + model + "'");
}

}  // namespace granrad
