// 2-D sections in water of finite depth: the Green function's own conditions (free surface, sea bed, reciprocity,
// outgoing waves of the finite-depth wavenumber), the rectangle against nami's region matching (Nagasaki 1982) in the
// same depth within 0.5 %, and the deep-water limit.
#include <gtest/gtest.h>

#include <cmath>

#include "nami/core/constants.hpp"
#include "nami/core/error.hpp"
#include "nami/hydro/rectangle.hpp"
#include "nami/ship/section.hpp"
#include "nami/waves/dispersion.hpp"
#include "nami_testing.hpp"
#include "rectangle_comparison.hpp"
#include "ship/detail/finite_depth_section_green.hpp"
#include "ship/detail/green_function_2d.hpp"

namespace test_finite_depth_section {

using namespace nami::ship;
using nami::testing::near_relative;
using Complex = std::complex<double>;

// G and dG/dz_q, dG/dy_q in finite depth: the deep-water function's (ln r + ln r' + W) plus the correction.
struct GreenAndGradient {
  Complex g, dy_q, dz_q;
};
GreenAndGradient green(double K, double h, double yp, double zp, double yq, double zq) {
  const auto W = detail::green_remainder(K, yp, zp, yq, zq);
  const auto D = detail::FiniteDepthCorrection(K, h)(yp, zp, yq, zq);
  const double r2 = (yp - yq) * (yp - yq) + (zp - zq) * (zp - zq), ri2 = (yp - yq) * (yp - yq) + (zp + zq) * (zp + zq);
  GreenAndGradient out;
  out.g = detail::finite_depth_green_function(K, h, yp, zp, yq, zq);
  // d/dq of ln r = -(p - q) / r^2; of ln r' (q' = (y_q, -z_q)): -(y_p - y_q)/r'^2 in y, +(z_p + z_q)/r'^2 in z.
  out.dy_q = -(yp - yq) / r2 - (yp - yq) / ri2 + W.dy_q + D.dy_q;
  out.dz_q = -(zp - zq) / r2 + (zp + zq) / ri2 + W.dz_q + D.dz_q;
  return out;
}

TEST(FiniteDepthGreen, SurfaceBedReciprocityAndRadiation) {
  const double h = 2.0;
  for (double K : {0.2, 0.8, 3.0}) {
    // dG/dz_q = K G on the free surface z_q = 0 (reciprocity puts the condition on either point).
    const auto s = green(K, h, -0.7, -0.4, 0.3, 0.0);
    EXPECT_LT(std::abs(s.dz_q - K * s.g), 1e-9 * std::abs(K * s.g)) << K;
    // dG/dz_q = 0 on the sea bed z_q = -h.
    const auto b = green(K, h, -0.7, -0.4, 0.3, -h);
    EXPECT_LT(std::abs(b.dz_q), 1e-9 * std::abs(b.g)) << K;
    // G(p, q) = G(q, p).
    const Complex g1 = detail::finite_depth_green_function(K, h, 0.4, -0.3, -0.2, -1.1);
    const Complex g2 = detail::finite_depth_green_function(K, h, -0.2, -1.1, 0.4, -0.3);
    EXPECT_LT(std::abs(g1 - g2), 1e-11 * std::abs(g1)) << K;
    // Far away only the propagating mode is left: G(y + dy) / G(y) = e^{i k0 dy}, k0 tanh k0 h = K (the evanescent
    // modes decay as e^{-pi |y| / h}: < 1e-20 at |y| = 15 h).
    const double k0 = nami::waves::wavenumber(std::sqrt(K), h, 1.0), y = 15.0 * h, dy = 0.37;
    const Complex far1 = detail::finite_depth_green_function(K, h, y, -0.5, 0.0, -0.2);
    const Complex far2 = detail::finite_depth_green_function(K, h, y + dy, -0.5, 0.0, -0.2);
    EXPECT_LT(std::abs(far2 / far1 - std::exp(Complex(0.0, k0 * dy))), 1e-8) << K;
    // ... with the amplitude of the wave term, -2 pi i cosh k0(z_p + h) cosh k0(z_q + h) / (sinh k0h cosh k0h + k0h).
    const double amplitude = 2.0 * nami::pi * std::cosh(k0 * (h - 0.5)) * std::cosh(k0 * (h - 0.2)) / (std::sinh(k0 * h) * std::cosh(k0 * h) + k0 * h);
    EXPECT_TRUE(near_relative(std::abs(far1), amplitude, 1e-8)) << K;
  }
}

// The rectangle (half beam b, draft d) in depth h by region matching (Galerkin, converged to 1e-7) and by the section
// solver; rectangle frame: x = ship y, Surge = Sway, Heave = Heave, Pitch = -Roll; beta = 0 is wave_direction +pi/2.
void expect_rectangle_matches_region_matching(double b, double d, double h, double kb, double tolerance) {
  const nami::Environment env{9.81, 1025.0, h};
  const double k0 = kb / b, omega = std::sqrt(9.81 * k0 * std::tanh(k0 * h));
  nami::hydro::SolverOptions ro;
  ro.tolerance = 1e-7;
  const auto ref = nami::hydro::RectangleSolver({b, d}, env, ro).solve(omega);
  SectionOptions options;
  options.min_panels = 48;
  const auto r = SectionSolver(rectangle_offsets(b, d, 1, 1), env, options).solve(omega);
  const std::string label = " kb " + std::to_string(kb) + " h " + std::to_string(h);
  rectangle_comparison::expect_section_near_rectangle(r, ref, omega, b, tolerance, label);
  for (int i = 0; i < 3; ++i) {  // Haskind's exciting forces equal the pressure integration's, on the same scale
    const double scale = i < 2 ? std::abs(ref.excitation[0][i]) : std::abs(ref.excitation[0][0]) * b;
    EXPECT_LT(std::abs(r.haskind_excitation[0][i] - r.excitation[0][i]), tolerance * scale) << i << label;
  }
}

TEST(FiniteDepthSection, RectangleMatchesRegionMatching) {
#ifdef NAMI_SANITIZE_BUILD
  expect_rectangle_matches_region_matching(1.0, 0.5, 1.0, 1.0, 5e-3);
#else
  // 48 panels on the half contour: within 0.4 % for k0 b <= 2 (bench/ship_section_finite_depth.py: the whole table of
  // gaps and frequencies, second-order convergence to < 0.3 % at 96 panels).
  expect_rectangle_matches_region_matching(1.0, 0.5, 1.0, 1.0, 5e-3);  // gap h - d = d
  expect_rectangle_matches_region_matching(1.0, 0.5, 2.5, 2.0, 5e-3);  // gap 4 d
#endif
}

TEST(FiniteDepthSection, DeepWaterLimitAndErrors) {
  // In deep enough water the finite-depth solution tends to the deep-water one (algebraically in d/h for the added
  // mass, see test_section.cpp; here h = 40 d).
  const auto off = semicircle_offsets(1.0, 16);
  SectionOptions options;
  options.min_panels = 16;  // the same discretization on both sides: the difference is the depth's
  const double omega = std::sqrt(9.81);  // Ka = 1
  const auto deep = SectionSolver(off, nami::Environment{9.81, 1025.0, nami::infinite_depth}, options).solve(omega);
  const auto fd = SectionSolver(off, nami::Environment{9.81, 1025.0, 40.0}, options).solve(omega);
  EXPECT_TRUE(near_relative(fd.added_mass[1][1], deep.added_mass[1][1], 5e-3));
  EXPECT_TRUE(near_relative(fd.radiation_damping[1][1], deep.radiation_damping[1][1], 5e-3));
  EXPECT_TRUE(near_relative(fd.added_mass[0][0], deep.added_mass[0][0], 5e-3));
  EXPECT_TRUE(near_relative(std::abs(fd.excitation[0][1]), std::abs(deep.excitation[0][1]), 5e-3));
  // heave_radiation (the symmetric half problem) equals solve() in finite depth too.
  const SectionSolver shallow(off, nami::Environment{9.81, 1025.0, 2.0}, options);
  const auto full = shallow.solve(omega);
  const auto half = shallow.heave_radiation(omega);
  EXPECT_TRUE(near_relative(half.added_mass, full.added_mass[1][1], 1e-10));
  EXPECT_TRUE(near_relative(half.radiation_damping, full.radiation_damping[1][1], 1e-10));
  // The keel on or below the sea bed, and the infinite-frequency limit (deep water only).
  EXPECT_THROW(SectionSolver(off, nami::Environment{9.81, 1025.0, 1.0}, options), nami::InvalidArgument);
  EXPECT_THROW(SectionSolver(off, nami::Environment{9.81, 1025.0, 0.5}, options), nami::InvalidArgument);
  EXPECT_THROW((void)shallow.infinite_frequency_added_mass(), nami::InvalidArgument);
}

}  // namespace test_finite_depth_section
