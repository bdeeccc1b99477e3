// A 2-D section's coefficients against nami's region-matching rectangle of the same half beam b (test_section's deep
// water and test_finite_depth_section's finite depth compare the same way).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "nami_testing.hpp"

namespace rectangle_comparison {

// Rectangle frame: x = ship y, Surge = Sway, Heave = Heave, Pitch = -Roll; beta = 0 is wave_direction +pi/2. The main
// terms (sway and heave A and B, roll A) within `tolerance` relative. Roll damping and the couplings pass through zero
// over frequency: they are compared on the scale of the radiation impedance |omega A + i B| of the modes involved; the
// roll moment likewise on |F_sway| b. `label` names the case in failures.
template <class Section, class Rectangle>
void expect_section_near_rectangle(const Section& r, const Rectangle& ref, double omega, double b, double tolerance,
                                   const std::string& label) {
  using nami::testing::near_relative;
  const double sign[3] = {1.0, 1.0, -1.0};
  double impedance[3];
  for (int i = 0; i < 3; ++i) impedance[i] = std::hypot(omega * ref.added_mass[i][i], ref.radiation_damping[i][i]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double s = sign[i] * sign[j];
      const bool main = i == j && i < 2;
      const double scale = main ? 0.0 : tolerance * std::sqrt(impedance[i] * impedance[j]);
      EXPECT_TRUE(near_relative(r.added_mass[i][j], s * ref.added_mass[i][j], tolerance, i == j ? 0.0 : scale / omega))
          << i << j << label;
      EXPECT_TRUE(near_relative(r.radiation_damping[i][j], s * ref.radiation_damping[i][j], tolerance, scale)) << i << j << label;
    }
  for (int i = 0; i < 3; ++i) {
    const auto ref_x = sign[i] * ref.excitation[0][i];
    const double scale = i < 2 ? std::abs(ref_x) : std::abs(ref.excitation[0][0]) * b;
    EXPECT_LT(std::abs(r.excitation[0][i] - ref_x), tolerance * scale) << i << label;
  }
}

}  // namespace rectangle_comparison
