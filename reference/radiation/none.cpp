#include "reference/radiation/none.hpp"

namespace granrad {

RadiationStats NoRadiation::solve(const std::vector<double>&, const std::vector<double>&) {
  RadiationStats st;
  st.iterations = 0;
  st.converged = true;
  return st;
}

}  // namespace granrad
