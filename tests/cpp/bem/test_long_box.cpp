// A long box in beam seas against the 2-D region matching per unit length, extrapolated in 1/L (issue 10; the
// converged study is bench/bem_long_box.py, docs/verification.md "Issue 10: the long box against the 2-D region
// matching, and panel grading"). Coarse here: 0.5 m panels, L = 10 and 20 m, no lid, one frequency, the added masses only:
// the damping's end effects oscillate with k L (the ends' radiated waves) and need longer boxes than a test affords.
#include <cmath>

#include "nami/bem/body_mesh.hpp"
#include "nami/bem/solver.hpp"
#include "nami/core/constants.hpp"
#include "nami/hydro/rectangle.hpp"
#include "nami_testing.hpp"

namespace nami::bem {
namespace test_long_box {

constexpr double beam = 2.0, draft = 1.0, depth = 4.0;

struct PerLength {
  double sway_added_mass, heave_added_mass, sway_damping, heave_damping;  // [kg/m], [kg/s/m]
};

// The box of length L [m] along x, waves towards +y, totals divided by L.
PerLength box_per_length(double length, double omega, const Environment& env, SelfTerm self_term = SelfTerm::flux) {
  const auto mesh = mesh_shape("box:" + std::to_string(length) + "," + std::to_string(beam) + "," + std::to_string(draft), 0.5, 1.0);
  const std::vector<double> omegas{omega}, headings{0.5 * pi};
  SolverOptions options;
  options.lid = LidMode::off;
  options.self_term = self_term;  // kB/2 = 0.5 lies far below the box's first irregular frequency (K = 1.713 /m)
  const auto r = solve(mesh, omegas, headings, env, options).frequencies.at(0);
  return {r.added_mass(1, 1) / length, r.added_mass(2, 2) / length, r.radiation_damping(1, 1) / length,
          r.radiation_damping(2, 2) / length};
}

// c0 of c0 + c1 / L through (L1, v1), (L2, v2).
double in_inverse_length(double l1, double v1, double l2, double v2) { return (l2 * v2 - l1 * v1) / (l2 - l1); }

TEST(LongBox, PerUnitLengthExtrapolatedInInverseLengthTendsToTheSection) {
  const Environment env{9.81, 1025.0, depth};
  const double k = 0.5 / (0.5 * beam);  // k B / 2 = 0.5
  const double omega = std::sqrt(env.g * k * std::tanh(k * depth));
  const auto section = hydro::RectangleSolver({0.5 * beam, draft}, env).solve(omega);  // 2-D "Surge" is the box's sway
  const auto shorter = box_per_length(10.0, omega, env), longer = box_per_length(20.0, omega, env);
  const auto shorter_flat = box_per_length(10.0, omega, env, SelfTerm::flat), longer_flat = box_per_length(20.0, omega, env, SelfTerm::flat);
  struct Case {
    const char* name;
    double l10, l20, l10_flat, l20_flat, two_d, bound;
  };
  // Bounds: the errors measured with these 0.5 m graded panels (0.43 % and 0.23 %) plus a tenth.
  const Case cases[] = {{"A22", shorter.sway_added_mass, longer.sway_added_mass, shorter_flat.sway_added_mass, longer_flat.sway_added_mass,
                         section.added_mass[0][0], 0.0048},
                        {"A33", shorter.heave_added_mass, longer.heave_added_mass, shorter_flat.heave_added_mass, longer_flat.heave_added_mass,
                         section.added_mass[1][1], 0.0026}};
  for (const auto& c : cases) {
    const double raw = std::abs(c.l20 / c.two_d - 1);
    const double extrapolated = std::abs(in_inverse_length(10.0, c.l10, 20.0, c.l20) / c.two_d - 1);
    // The ends add a fixed amount, so the totals per length are off by ~ 1/L (here A22 +5.9 %, A33 +1.6 % at L = 20 m);
    // removing that term must take most of it away...
    EXPECT_LT(extrapolated, 0.5 * raw) << c.name;
    // ...down to the coarse mesh's own error and the ends' oscillating share (bench/bem_long_box_extrapolated.py).
    EXPECT_LT(extrapolated, c.bound) << c.name;
    // Extrapolating in 1/L^2 leaves part of the ends' share (4.1 % and 1.2 %).
    const double squared = std::abs((400.0 * c.l20 - 100.0 * c.l10) / 300.0 / c.two_d - 1);
    EXPECT_GT(squared, 2 * extrapolated) << c.name;
    // The classical flat self term on the same panels: 2.8 % and 5.4 % (its first-order error at the box's edges).
    const double flat = std::abs(in_inverse_length(10.0, c.l10_flat, 20.0, c.l20_flat) / c.two_d - 1);
    EXPECT_GT(flat, 4 * extrapolated) << c.name;
  }
}

}  // namespace test_long_box
}  // namespace nami::bem
