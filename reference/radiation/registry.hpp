#pragma once
// The registry of radiation models, keyed by the scene keyword (radiation.model) and the
// backend (kernels.backend). The reference registers its models itself; the kernels library
// adds its variants through granrad::register_kernels() (kernels/register.hpp). A model with
// no kernel runs its reference form on every backend.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "reference/radiation/radiation_model.hpp"

namespace granrad {

using RadiationFactory = std::function<std::unique_ptr<RadiationModel>(const RadiationSetup&)>;

const std::vector<std::string>& radiation_model_names();  // valid radiation.model values
const std::vector<std::string>& backend_names();          // valid kernels.backend values

void register_radiation_model(const std::string& model, const std::string& backend, RadiationFactory f);
// Throws SolverError if the backend has no variant of the model and the model has kernels.
std::unique_ptr<RadiationModel> make_radiation_model(const std::string& model, const std::string& backend,
                                                     const RadiationSetup& setup);

}  // namespace granrad
