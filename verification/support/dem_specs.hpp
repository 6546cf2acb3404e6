#pragma once
// The DEM tests' soft material (test_dem, test_dem_equivalence): E = 5 MPa so that a bed
// settles in seconds, not minutes (the Hertz contact time, hence the step, scales as E^(-2/5)).
#include <cstdint>

#include "reference/packing/dem.hpp"

namespace granrad::testing {

// count spheres of R = 5 mm dropped into a width x width x 0.2 m box (no periodic axis).
inline dem::PackSpec soft_spec(int count, double width, std::uint64_t seed = 7) {
  dem::PackSpec s;
  s.lo = {0, 0, 0};
  s.hi = {width, width, 0.2};
  s.count = count;
  s.radius = 0.005;
  s.material = {2500, 5e6, 0.3, 0.5, 0.5};
  s.seed = seed;
  s.ke_threshold = 1e-6;
  s.settle_steps = 500;
  s.max_time = 5;
  return s;
}

}  // namespace granrad::testing
