// green_function(): the method for the environment (deep water or finite depth).
#include "nami/bem/green_function.hpp"

#include "nami/bem/deep_water_green.hpp"
#include "nami/bem/finite_depth_green.hpp"
#include "nami/core/check.hpp"

namespace nami::bem {

WavePartPair GreenFunction::wave_part_pair(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  const WavePart forward = wave_part(x, xi), backward = wave_part(xi, x);
  return {forward.value, forward.gradient, backward.gradient};
}

std::unique_ptr<GreenFunction> green_function(double omega, const Environment& env) {
  env.validate();
  check::positive(omega, "omega", "rad/s");
  if (env.is_deep()) return std::make_unique<DeepWaterGreenFunction>(omega, env.g);
  return std::make_unique<FiniteDepthGreenFunction>(omega, env);
}

}  // namespace nami::bem
