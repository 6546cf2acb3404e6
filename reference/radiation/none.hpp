#pragma once
// The `none` radiation model: no radiative transfer. G and all wall fluxes stay zero; a
// scene without radiation builds nothing else of the radiation family.
#include "reference/radiation/radiation_model.hpp"

namespace granrad {

class NoRadiation final : public RadiationModel {
 public:
  explicit NoRadiation(const RadiationSetup& s) : RadiationModel(*s.mesh) {}
  std::string description() const override { return "none"; }
  RadiationStats solve(const std::vector<double>&, const std::vector<double>&) override;
};

}  // namespace granrad
