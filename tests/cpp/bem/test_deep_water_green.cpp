// Deep-water free-surface Green function (src/bem/deep_water_green.cpp) against direct quadrature of
// its defining wavenumber integral, closed forms on the free surface and the vertical axis, and the
// physical identities (docs/theory/green_functions.md, docs/verification.md "Issue 10").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <complex>
#include <vector>

#include "green_quadrature.hpp"
#include "nami/bem/deep_water_green.hpp"
#include "nami/bem/green_function.hpp"
#include "nami/core/error.hpp"

namespace nami::bem {
namespace test_deep_water_green {

using cd = std::complex<double>;
constexpr double pi = M_PI;

// Relative error of a complex quantity against the magnitude of the expected complex value.
double relative_error(cd actual, cd expected) { return std::abs(actual - expected) / std::abs(expected); }

// The accuracy claimed in docs/verification.md: 1e-7 relative (complex magnitude) for F and each
// derivative, in every region.
constexpr double tolerance = 1e-7;

TEST(DeepWaterGreen, MatchesQuadratureOfTheWavenumberIntegral) {
  // A grid over the three regions (near series rho < 2, tables 2..20, far field > 20), below the surface.
#ifdef NAMI_SANITIZE_BUILD
  const std::vector<double> xs = {0.0, 1.3, 11.0, 27.0};
  const std::vector<double> vs = {0.5, 2.5, 16.0};
#else
  const std::vector<double> xs = {0.0, 0.4, 1.3, 3.0, 6.5, 11.0, 18.0, 27.0, 36.0};
  const std::vector<double> vs = {0.5, 1.2, 2.5, 7.0, 16.0, 23.0};
#endif
  double worst = 0.0;
  for (double X : xs) {
    for (double V : vs) {
      // Far and shallow points (X > 22 V) would need thousands of oscillations of J0 in the quadrature:
      // the surface V = 0 is checked against the closed form below instead.
      if (X > 22.0 * V) continue;
      const auto q = testing::deep_water_by_quadrature(X, V);
      const double imag = pi * std::exp(-V) * std::cyl_bessel_j(0.0, X);  // residue term, closed form
      const double imag_x = -pi * std::exp(-V) * std::cyl_bessel_j(1.0, X);
      const auto f = deep_water_integral(X, -V);
      // The gradient's error relative to its magnitude |grad F| (complex, both components).
      const cd fx{q.f0_x, imag_x}, fy{q.f0_y, imag};
      const double gradient = std::sqrt(std::norm(fx) + std::norm(fy));
      const double e0 = relative_error(f.value, {q.f0, imag});
      const double e1 = std::abs(f.d_dX - fx) / gradient;
      const double e2 = std::abs(f.d_dY - fy) / gradient;
      EXPECT_LT(e0, tolerance) << "F at X = " << X << ", V = " << V << ": " << f.value << " vs " << q.f0;
      EXPECT_LT(e1, tolerance) << "dF/dX at X = " << X << ", V = " << V << ": " << f.d_dX << " vs " << q.f0_x;
      EXPECT_LT(e2, tolerance) << "dF/dY at X = " << X << ", V = " << V << ": " << f.d_dY << " vs " << q.f0_y;
      worst = std::max({worst, e0, e1, e2});
    }
  }
  RecordProperty("max_relative_error", std::to_string(worst));
  std::printf("deep water vs quadrature, max relative error over the grid: %.2e\n", worst);
}

TEST(DeepWaterGreen, FreeSurfaceValuesAreNewmansStruveForm) {
  // On Y = 0 the integral is -(pi/2) [H0(X) + Y0(X)] (Newman 1985; Struve H0 by its Poisson integral,
  // A&S 12.1.7), and dF0/dX = -1 + (pi/2) [H1(X) + Y1(X)] (A&S 12.1.9 H0' = 2/pi - H1).
  for (double X : {1e-4, 0.05, 0.7, 1.99, 2.01, 5.0, 13.0, 19.9, 20.1, 33.0, 80.0}) {
    const double f0 = -0.5 * pi * (testing::struve_h0(X) + std::cyl_neumann(0.0, X));
    const double f0_x = -1.0 + 0.5 * pi * (testing::struve_h1(X) + std::cyl_neumann(1.0, X));
    const auto f = deep_water_integral(X, 0.0);
    EXPECT_LT(relative_error(f.value, {f0, pi * std::cyl_bessel_j(0.0, X)}), tolerance) << "X = " << X;
    EXPECT_LT(relative_error(f.d_dX, {f0_x, -pi * std::cyl_bessel_j(1.0, X)}), tolerance) << "X = " << X;
    // dF/dY = F + 1/rho there (the free-surface condition, non-dimensional)
    EXPECT_LT(relative_error(f.d_dY, f.value + 1.0 / X), 1e-12) << "X = " << X;
  }
}

TEST(DeepWaterGreen, VerticalAxisIsTheExponentialIntegral) {
  // X = 0: PV int e^{-tV}/(t-1) dt = -e^{-V} Ei(V) (A&S 5.1.2 with t -> t - 1).
  for (double V : {1e-4, 0.3, 1.99, 2.01, 10.0, 19.9, 20.1, 35.0}) {
    const auto f = deep_water_integral(0.0, -V);
    EXPECT_LT(relative_error(f.value, {-std::exp(-V) * std::expint(V), pi * std::exp(-V)}), tolerance) << "V = " << V;
    EXPECT_EQ(f.d_dX, cd(0.0, 0.0)) << "V = " << V;  // F is even in X
  }
}

TEST(DeepWaterGreen, TablesAgreeWithTheExactRepresentation) {
  // The interpolation error of the tables over their region (2 <= rho <= 28), on a grid that does not
  // fall on the table nodes, and continuity across the borders rho = 2 and rho = 28.
#ifdef NAMI_SANITIZE_BUILD
  const int n = 12;
#else
  const int n = 50;
#endif
  double worst = 0.0;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double X = 28.0 * (i + 0.37) / (n + 1), V = 28.0 * (j + 0.61) / (n + 1);
      const double rho = std::hypot(X, V);
      if (rho < 2.0 || rho > 28.0) continue;
      const auto fast = deep_water_integral(X, -V);
      const auto exact = deep_water_integral_exact(X, -V);
      const double scale = std::abs(exact.d_dX) + std::abs(exact.d_dY);
      worst = std::max({worst, relative_error(fast.value, exact.value), std::abs(fast.d_dX - exact.d_dX) / scale,
                        std::abs(fast.d_dY - exact.d_dY) / scale});
    }
  }
  EXPECT_LT(worst, 5e-8);  // measured 3.6e-8 (docs/verification.md)
  for (double angle : {0.0, 0.3, 0.8, 1.2, pi / 2}) {
    for (double radius : {2.0, 28.0}) {
      const double X = radius * std::cos(angle), V = radius * std::sin(angle);
      const auto inside = deep_water_integral(X * (1 - 1e-12), -V * (1 - 1e-12));
      const auto outside = deep_water_integral(X * (1 + 1e-12), -V * (1 + 1e-12));
      EXPECT_LT(relative_error(inside.value, outside.value), tolerance) << "rho = " << radius << ", angle " << angle;
      EXPECT_LT(std::abs(inside.d_dX - outside.d_dX) / (std::abs(outside.d_dX) + std::abs(outside.d_dY)), tolerance)
          << "rho = " << radius << ", angle " << angle;
    }
  }
}

TEST(DeepWaterGreen, GradientIsTheDerivativeOfTheValueAndLaplaceHolds) {
  // Central differences (step 1e-4, error ~1e-9) of F against dF/dX and dF/dY in each region; and the
  // axisymmetric Laplace equation F_XX + F_X / X + F_YY = 0 from differences of the gradient.
  const double h = 1e-4;
  for (auto [X, V] : {std::pair{0.3, 0.2}, {1.1, 0.05}, {0.02, 1.5}, {4.0, 1.0}, {12.0, 6.0}, {25.0, 0.5}, {8.0, 30.0}}) {
    const auto f = deep_water_integral(X, -V);
    const cd dx = (deep_water_integral(X + h, -V).value - deep_water_integral(X - h, -V).value) / (2 * h);
    const cd dy = (deep_water_integral(X, -V + h).value - deep_water_integral(X, -V - h).value) / (2 * h);
    const double scale = std::abs(f.d_dX) + std::abs(f.d_dY);
    EXPECT_LT(std::abs(dx - f.d_dX) / scale, 1e-6) << "X = " << X << ", V = " << V;
    EXPECT_LT(std::abs(dy - f.d_dY) / scale, 1e-6) << "X = " << X << ", V = " << V;
    const double k = 1e-3;
    const cd f_xx = (deep_water_integral(X + k, -V).d_dX - deep_water_integral(X - k, -V).d_dX) / (2 * k);
    const cd f_yy = (deep_water_integral(X, -V + k).d_dY - deep_water_integral(X, -V - k).d_dY) / (2 * k);
    const cd laplacian = f_xx + f.d_dX / X + f_yy;
    EXPECT_LT(std::abs(laplacian) / (std::abs(f_xx) + std::abs(f_yy)), 1e-5) << "X = " << X << ", V = " << V;
  }
}

TEST(DeepWaterGreen, FarFieldIsTheOutgoingHankelWave) {
  // As X -> inf, F -> i pi e^Y H0^(1)(X) - 1/rho + O(rho^-2) (outgoing waves for e^{-i omega t}).
  for (auto [X, V] : {std::pair{300.0, 1.0}, {1000.0, 0.0}, {2000.0, 3.0}}) {
    const double rho = std::hypot(X, V);
    const cd hankel{std::cyl_bessel_j(0.0, X), std::cyl_neumann(0.0, X)};
    const cd expected = cd(0.0, pi) * std::exp(-V) * hankel - 1.0 / rho;
    EXPECT_LT(std::abs(deep_water_integral(X, -V).value - expected), 2.0 / (rho * rho)) << "X = " << X;
  }
}

TEST(DeepWaterGreen, FreeSurfaceConditionAndSymmetryOfTheDimensionalFunction) {
  // -nu G + dG/dz = 0 on z = 0 with G = 1/r + 1/r1 + G_wave (d/dz of the Rankine part vanishes there and
  // 1/r = 1/r1), i.e. dG_wave/dz = nu (2/r + G_wave); and G(x, xi) = G(xi, x).
  const double g = 9.81, omega = 1.3, nu = omega * omega / g;
  Environment env;
  env.g = g;
  const auto green = green_function(omega, env);
  EXPECT_DOUBLE_EQ(green->wavenumber(), nu);
  EXPECT_DOUBLE_EQ(green->omega(), omega);
  for (double R : {0.0, 0.3, 1.5, 9.0, 40.0, 150.0}) {
    for (double depth : {0.1, 2.0, 25.0}) {
      const Eigen::Vector3d x(R * 0.6, R * 0.8, 0.0), xi(0.0, 0.0, -depth);
      const auto w = green->wave_part(x, xi);
      const double r = std::hypot(R, depth);
      const cd residual = -nu * (2.0 / r + w.value) + w.gradient.z();
      EXPECT_LT(std::abs(residual), 1e-7 * nu * (2.0 / r + std::abs(w.value))) << "R = " << R << ", depth " << depth;
      const Eigen::Vector3d a(R, 0.5, -0.2), b(-1.0, 2.0, -depth);
      EXPECT_EQ(green->wave_part(a, b).value, green->wave_part(b, a).value);
      // The horizontal gradient points along x - xi.
      if (R > 0.0) {
        EXPECT_LT(std::abs(w.gradient.x() * 0.8 - w.gradient.y() * 0.6), 1e-14 * std::abs(w.gradient.x()) + 1e-300);
      }
    }
  }
}

// wave_part_pair (one evaluation for the solver's two reciprocal entries): its value and x-gradient are
// wave_part(x, xi)'s, its xi-gradient is wave_part(xi, x)'s x-gradient (reciprocity, G(x, xi) = G(xi, x)), in the
// near series (rho < 2), the tables and the far field. An identity of the formulas: to round-off.
TEST(DeepWaterGreen, PairGivesBothGradientsByReciprocity) {
  Environment env;
  env.g = 9.81;
  const auto green = green_function(1.3, env);  // nu = 0.172 /m
  for (double R : {0.0, 0.4, 3.0, 20.0, 300.0})
    for (double depth : {0.05, 1.0, 30.0}) {
      const Eigen::Vector3d x(0.2 + 0.6 * R, -0.1 + 0.8 * R, -0.3), xi(0.2, -0.1, -depth);
      const auto pair = green->wave_part_pair(x, xi);
      const auto forward = green->wave_part(x, xi), backward = green->wave_part(xi, x);
      EXPECT_EQ(pair.value, forward.value);
      EXPECT_LT((pair.gradient - forward.gradient).norm(), 1e-14 * forward.gradient.norm()) << "R " << R << " depth " << depth;
      EXPECT_LT((pair.source_gradient - backward.gradient).norm(), 1e-14 * backward.gradient.norm()) << "R " << R << " depth " << depth;
      EXPECT_LT(std::abs(backward.value - forward.value), 1e-14 * std::abs(forward.value));
    }
}

TEST(DeepWaterGreen, InvalidInputIsRejected) {
  const double nan = std::nan("");
  EXPECT_THROW((void)deep_water_integral(nan, -1.0), InvalidArgument);
  EXPECT_THROW((void)deep_water_integral(-0.1, -1.0), InvalidArgument);
  EXPECT_THROW((void)deep_water_integral(1.0, 0.1), InvalidArgument);
  EXPECT_THROW((void)deep_water_integral(1.0, nan), InvalidArgument);
  EXPECT_THROW((void)deep_water_integral(0.0, 0.0), InvalidArgument);
  EXPECT_THROW((void)green_function(0.0, Environment{}), InvalidArgument);
  EXPECT_THROW((void)green_function(nan, Environment{}), InvalidArgument);
  EXPECT_THROW((void)green_function(INFINITY, Environment{}), InvalidArgument);
  Environment bad;
  bad.g = -1.0;
  EXPECT_THROW((void)green_function(1.0, bad), InvalidArgument);
  const auto green = green_function(1.0, Environment{});
  EXPECT_THROW((void)green->wave_part({0, 0, 0.1}, {0, 0, -1}), InvalidArgument);
  EXPECT_THROW((void)green->wave_part({0, 0, -1}, {0, nan, -1}), InvalidArgument);
  EXPECT_THROW((void)green->wave_part({1, 2, 0}, {1, 2, 0}), InvalidArgument);
  try {
    (void)green->wave_part({0, 0, 0.5}, {0, 0, -1});
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("z <= 0"), std::string::npos) << e.what();
  }
}

}  // namespace test_deep_water_green
}  // namespace nami::bem
