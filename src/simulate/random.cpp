#include "nami/simulate/random.hpp"

#include <cmath>

#include "nami/core/constants.hpp"

namespace nami::simulate {

double SeededRandom::normal() {
  const double u1 = 1.0 - uniform(), u2 = uniform();  // u1 in (0, 1]: log(u1) finite
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(two_pi * u2);
}

}  // namespace nami::simulate
