// Finite-depth free-surface Green function (src/bem/finite_depth_green.cpp): John's series and the
// deep-subtracted integral against direct quadrature of the wavenumber integral, against each other in
// their overlap, and the boundary conditions, symmetry and the deep-water limit.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <vector>

#include "green_quadrature.hpp"
#include "nami/bem/finite_depth_green.hpp"
#include "nami/bem/green_function.hpp"
#include "nami/core/error.hpp"
#include "nami/waves/dispersion.hpp"

namespace nami::bem {
namespace test_finite_depth_green {

using cd = std::complex<double>;
constexpr double g = 9.81;
constexpr double h = 10.0;

FiniteDepthGreenFunction at_kh(double kh) {
  const double k0 = kh / h;
  Environment env;
  env.g = g;
  env.depth = h;
  return FiniteDepthGreenFunction(std::sqrt(g * k0 * std::tanh(kh)), env);
}

double gradient_error(const WavePart& a, const WavePart& b) { return (a.gradient - b.gradient).norm() / b.gradient.norm(); }

TEST(FiniteDepthGreen, BothMethodsMatchQuadratureOfTheWavenumberIntegral) {
  // Real parts by quadrature; the imaginary part from John's closed form 2 pi C0 cosh k0(z+h) cosh k0(zeta+h) J0(k0 R).
#ifdef NAMI_SANITIZE_BUILD
  const std::vector<double> khs = {0.5};
#else
  const std::vector<double> khs = {0.05, 0.5, 2.0, 8.0};
#endif
  for (double kh : khs) {
    const auto green = at_kh(kh);
    const double k0 = green.wavenumber(), nu = green.omega() * green.omega() / g;
    for (double R_h : {0.1, 0.45, 1.3}) {
      for (auto [z_h, zeta_h] : {std::pair{-0.05, -0.3}, {-0.6, -0.95}}) {
        const double R = R_h * h, z = z_h * h, zeta = zeta_h * h;
        const auto q = testing::finite_depth_by_quadrature(R, z, zeta, h, nu, k0);
        const double c0 = (k0 * k0 - nu * nu) / ((k0 * k0 - nu * nu) * h + nu);
        const double a = 2 * M_PI * c0 * std::cosh(k0 * (z + h)) * std::cosh(k0 * (zeta + h));
        const cd value{q.value, a * std::cyl_bessel_j(0.0, k0 * R)};
        const cd d_dR{q.d_dR, -a * k0 * std::cyl_bessel_j(1.0, k0 * R)};
        const cd d_dz{q.d_dz, 2 * M_PI * c0 * k0 * std::sinh(k0 * (z + h)) * std::cosh(k0 * (zeta + h)) *
                                  std::cyl_bessel_j(0.0, k0 * R)};
        const auto w = green.wave_part({R, 0.0, z}, {0.0, 0.0, zeta});  // automatic: integral below R = h/2
        const double gradient = std::sqrt(std::norm(d_dR) + std::norm(d_dz));
        EXPECT_LT(std::abs(w.value - value) / std::abs(value), 1e-7) << "kh " << kh << " R/h " << R_h << " z/h " << z_h;
        EXPECT_LT(std::abs(w.gradient.x() - d_dR) / gradient, 1e-7) << "kh " << kh << " R/h " << R_h << " z/h " << z_h;
        EXPECT_LT(std::abs(w.gradient.z() - d_dz) / gradient, 1e-7) << "kh " << kh << " R/h " << R_h << " z/h " << z_h;
      }
    }
  }
}

TEST(FiniteDepthGreen, IntegralHoldsWhereThePolesNearlyCoincide) {
  // k0 h = 10-16: k0 - nu = 2 k0 e^{-2 k0 h} is 1e-9 to 1e-14 of k0. With a panel set around each pole the
  // integral was off by up to 3.5e-3 (dG/dR, k0 h = 14) and NaN at 16, against direct quadrature and John.
#ifdef NAMI_SANITIZE_BUILD
  const std::vector<double> khs = {14.0};
#else
  const std::vector<double> khs = {10.0, 14.0, 16.0};
#endif
  for (double kh : khs) {
    const auto green = at_kh(kh);
    const double k0 = green.wavenumber(), nu = green.omega() * green.omega() / g;
    const double R = 0.4 * h, z = 0.0, zeta = -0.43 * h;
    const auto q = testing::finite_depth_by_quadrature(R, z, zeta, h, nu, k0);
    for (auto method : {FiniteDepthMethod::integral, FiniteDepthMethod::tabulated}) {
      const auto w = green.wave_part({R, 0.0, z}, {0.0, 0.0, zeta}, method);
      const double gradient = std::hypot(q.d_dR, q.d_dz);
      EXPECT_LT(std::abs(w.value.real() - q.value) / std::abs(w.value), 1e-7) << "kh " << kh;
      EXPECT_LT(std::abs(w.gradient.x().real() - q.d_dR) / gradient, 1e-7) << "kh " << kh;
      EXPECT_LT(std::abs(w.gradient.z().real() - q.d_dz) / gradient, 1e-7) << "kh " << kh;
    }
  }
}

TEST(FiniteDepthGreen, JohnSeriesAgreesWithTheIntegralInTheOverlap) {
  // The two methods are independent (eigenfunction residues vs quadrature of the integral).
  double worst = 0.0;
  for (double kh : {0.01, 0.05, 0.5, 2.0, 8.0, 20.0, 300.0}) {
    const auto green = at_kh(kh);
    for (double R_h : {0.5, 0.9}) {
      for (auto [z_h, zeta_h] : {std::pair{0.0, -0.2}, {-0.5, -1.0}, {-1.0, -1.0}}) {
        const Eigen::Vector3d x(0.6 * R_h * h, 0.8 * R_h * h, z_h * h), xi(0.0, 0.0, zeta_h * h);
        const auto series = green.wave_part(x, xi, FiniteDepthMethod::john_series);
        const auto integral = green.wave_part(x, xi, FiniteDepthMethod::integral);
        const double e = std::max(std::abs(series.value - integral.value) / std::abs(series.value),
                                  gradient_error(integral, series));
        EXPECT_LT(e, 1e-7) << "kh " << kh << " R/h " << R_h << " z/h " << z_h;
        worst = std::max(worst, e);
      }
    }
  }
  std::printf("John series vs integral, max relative difference: %.2e\n", worst);
}

TEST(FiniteDepthGreen, FreeSurfaceAndSeabedConditions) {
  // -nu G + dG/dz = 0 on z = 0 and dG/dz = 0 on z = -h, G = 1/r + 1/r1 + G_wave, both methods.
  for (double kh : {0.05, 1.0, 6.0}) {
    const auto green = at_kh(kh);
    const double nu = green.omega() * green.omega() / g;
    for (double R : {0.7, 3.0, 12.0}) {
      const double zeta = -0.4 * h;
      const auto top = green.wave_part({R, 0.0, 0.0}, {0.0, 0.0, zeta});
      const double r = std::hypot(R, zeta);
      EXPECT_LT(std::abs(-nu * (2.0 / r + top.value) + top.gradient.z()), 1e-7 * nu * (2.0 / r + std::abs(top.value)))
          << "kh " << kh << " R " << R;
      const auto bottom = green.wave_part({R, 0.0, -h}, {0.0, 0.0, zeta});
      const double zr = -h - zeta, zr1 = -h + zeta;  // z - zeta and z + zeta
      const double rankine_z = -zr / std::pow(std::hypot(R, zr), 3) - zr1 / std::pow(std::hypot(R, zr1), 3);
      EXPECT_LT(std::abs(rankine_z + bottom.gradient.z()), 1e-7 * std::abs(rankine_z)) << "kh " << kh << " R " << R;
    }
  }
}

TEST(FiniteDepthGreen, SymmetryAndTheDeepWaterLimit) {
  const auto green = at_kh(1.2);
  const Eigen::Vector3d a(1.0, 2.0, -0.5), b(-2.0, 0.5, -7.0), c(4.0, 6.0, -3.0);
  EXPECT_LT(std::abs(green.wave_part(a, b).value - green.wave_part(b, a).value), 1e-12 * std::abs(green.wave_part(a, b).value));
  EXPECT_LT(std::abs(green.wave_part(a, c).value - green.wave_part(c, a).value), 1e-12 * std::abs(green.wave_part(a, c).value));
  // nu = 1 fixed, h -> inf: the difference from the deep-water function falls faster than h^-2 (the seabed's
  // reflection of the source-image dipole); it is not exponentially small, so no hand-over to deep water.
  const double omega = std::sqrt(g);
  Environment deep;
  deep.g = g;
  const auto reference = green_function(omega, deep);
  const Eigen::Vector3d x(0.5, 0.0, -0.2), xi(0.0, 0.0, -0.3);
  double previous = 0.0;
  for (double depth : {20.0, 80.0, 320.0}) {
    Environment env;
    env.g = g;
    env.depth = depth;
    const auto finite = green_function(omega, env);
    const double difference = std::abs(finite->wave_part(x, xi).value - reference->wave_part(x, xi).value);
    if (previous > 0.0) {
      EXPECT_LT(difference, previous / 16.0) << "depth " << depth;
    }
    previous = difference;
  }
  EXPECT_LT(previous, 1e-7 * std::abs(reference->wave_part(x, xi).value));
}

// wave_part_pair's xi-gradient (the zeta-derivative from the same terms with z and zeta exchanged) equals
// wave_part(xi, x)'s x-gradient (reciprocity) in the tables (R < 2 h) and in John's series (R > 2 h), from
// shallow to deep water, on the free surface and the seabed: an identity of the formulas, to round-off.
TEST(FiniteDepthGreen, PairGivesBothGradientsByReciprocity) {
#ifdef NAMI_SANITIZE_BUILD
  const std::vector<double> depths{1.2};  // each k0 h builds its tables: one under the sanitizers
#else
  const std::vector<double> depths{0.1, 1.2, 8.0};
#endif
  for (double kh : depths) {
    const auto green = at_kh(kh);
    for (double R_h : {0.0, 0.3, 1.5, 2.5, 6.0})
      for (const auto& [z_h, zeta_h] : {std::pair{-0.1, -0.7}, std::pair{0.0, -1.0}, std::pair{-0.95, -0.2}}) {
        if (R_h == 0.0 && z_h == -0.1) continue;
        const Eigen::Vector3d x(0.6 * R_h * h + 0.3, 0.8 * R_h * h - 0.2, z_h * h), xi(0.3, -0.2, zeta_h * h);
        const auto pair = green.wave_part_pair(x, xi);
        const auto forward = green.wave_part(x, xi), backward = green.wave_part(xi, x);
        const double scale = forward.gradient.norm() + std::abs(forward.value) / h;
        EXPECT_LT(std::abs(pair.value - forward.value), 1e-13 * std::abs(forward.value)) << "kh " << kh << " R/h " << R_h;
        EXPECT_LT((pair.gradient - forward.gradient).norm(), 1e-13 * scale) << "kh " << kh << " R/h " << R_h;
        EXPECT_LT((pair.source_gradient - backward.gradient).norm(), 1e-12 * scale)
            << "kh " << kh << " R/h " << R_h << " z/h " << z_h << " zeta/h " << zeta_h;
      }
  }
}

// The tabulated method (the default below R = table_radius h = 2 h) against the exact methods: the integral below R = h/2, John's
// series above, at random points over k0 h 0.01-300, including the free surface, the seabed, R = 0 and tiny R.
struct Worst {
  double value = 0.0, gradient = 0.0;
};
Worst tabulated_against_exact(double kh, int samples, unsigned seed) {
  const auto green = at_kh(kh);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Worst worst;
  for (int s = 0; s < samples; ++s) {
    // Every fourth point on a boundary (z = 0, z = -h), every fifth at R = 0 or tiny R, R/h otherwise uniform.
    double R = unit(random) * FiniteDepthGreenFunction::table_radius * h;
    if (s % 5 == 1) R = 0.0;
    if (s % 5 == 3) R = 1e-6 * h;
    double z = -unit(random) * h, zeta = -unit(random) * h;
    if (s % 4 == 1) z = 0.0;
    if (s % 4 == 2) zeta = -h;
    if (s % 8 == 3) z = zeta = -h;
    if (R == 0.0 && (z == zeta) && (z == 0.0 || z == -h)) continue;  // the singular points (rejected)
    if (R < 1e-3 * h && z == -h && zeta == -h) R = 0.05 * h;           // 1/r2 huge: relative error meaningless
    const double angle = 2.0 * M_PI * unit(random);
    const Eigen::Vector3d x(R * std::cos(angle), R * std::sin(angle), z), xi(0.0, 0.0, zeta);
    const auto exact = green.wave_part(x, xi, R < 0.5 * h ? FiniteDepthMethod::integral : FiniteDepthMethod::john_series);
    const auto fast = green.wave_part(x, xi, FiniteDepthMethod::tabulated);
    // Gradient errors relative to |grad G_wave| + |G_wave| / h: the tables' errors scale with the functions over
    // the depth (~1e-9 |G_wave| / h); in shallow water dG_wave/dz = nu G on z = 0 (nu h = 1e-4 at k0 h = 0.01)
    // vanishes by cancellation, where |grad G_wave| alone would measure that absolute error against ~0.
    const double e_value = std::abs(fast.value - exact.value) / std::abs(exact.value);
    const double e_gradient = (fast.gradient - exact.gradient).norm() / (exact.gradient.norm() + std::abs(exact.value) / h);
    EXPECT_LT(e_value, 1e-6) << "kh " << kh << " R/h " << R / h << " z/h " << z / h << " zeta/h " << zeta / h;
    EXPECT_LT(e_gradient, 1e-6) << "kh " << kh << " R/h " << R / h << " z/h " << z / h << " zeta/h " << zeta / h;
    worst.value = std::max(worst.value, e_value);
    worst.gradient = std::max(worst.gradient, e_gradient);
  }
  return worst;
}

TEST(FiniteDepthGreen, TabulatedMatchesTheExactMethodsOverDepthAndDistance) {
#ifdef NAMI_SANITIZE_BUILD
  const std::vector<double> khs = {0.5, 10.0};
  const int samples = 10;
#else
  const std::vector<double> khs = {0.01, 0.05, 0.5, 2.0, 10.0, 14.0, 100.0, 300.0};
  const int samples = 40;
#endif
  for (double kh : khs) {
    const auto worst = tabulated_against_exact(kh, samples, 11u + static_cast<unsigned>(kh * 100));
    std::printf("k0 h %6.2f: tabulated vs exact, max relative difference value %.2e, gradient %.2e\n", kh,
                worst.value, worst.gradient);
  }
}

TEST(FiniteDepthGreen, TabulatedHandsOverToJohnSeriesContinuously) {
  // At R = table_radius h the automatic method switches from the tables to John's series.
  for (double kh : {0.05, 2.0, 30.0}) {
    const auto green = at_kh(kh);
    const double edge = FiniteDepthGreenFunction::table_radius * h;
    for (auto [z_h, zeta_h] : {std::pair{0.0, 0.0}, {-0.3, -0.9}, {-1.0, -1.0}}) {
      const auto inside = green.wave_part({edge * (1.0 - 1e-13), 0.0, z_h * h}, {0.0, 0.0, zeta_h * h});
      const auto outside = green.wave_part({edge * (1.0 + 1e-13), 0.0, z_h * h}, {0.0, 0.0, zeta_h * h});
      EXPECT_LT(std::abs(inside.value - outside.value) / std::abs(outside.value), 1e-7) << "kh " << kh << " z/h " << z_h;
      EXPECT_LT(gradient_error(inside, outside), 1e-7) << "kh " << kh << " z/h " << z_h;
    }
  }
}

TEST(FiniteDepthGreen, InvalidInputIsRejected) {
  Environment env;
  env.depth = 10.0;
  EXPECT_THROW((void)green_function(0.0, env), InvalidArgument);
  env.depth = -1.0;
  EXPECT_THROW((void)green_function(1.0, env), InvalidArgument);
  env.depth = std::nan("");
  EXPECT_THROW((void)green_function(1.0, env), InvalidArgument);
  env.depth = 10.0;
  const auto green = green_function(1.0, env);
  EXPECT_THROW((void)green->wave_part({0, 0, -10.5}, {0, 0, -1}), InvalidArgument);
  EXPECT_THROW((void)green->wave_part({0, 0, 0.1}, {0, 0, -1}), InvalidArgument);
  EXPECT_THROW((void)green->wave_part({0, std::nan(""), -1}, {0, 0, -1}), InvalidArgument);
  EXPECT_THROW((void)green->wave_part({1, 1, 0}, {1, 1, 0}), InvalidArgument);
  EXPECT_THROW((void)green->wave_part({1, 1, -10}, {1, 1, -10}), InvalidArgument);
  const FiniteDepthGreenFunction direct(1.0, env);
  EXPECT_THROW((void)direct.wave_part({1, 1, -2}, {1, 1, -3}, FiniteDepthMethod::john_series), InvalidArgument);
  EXPECT_THROW((void)direct.wave_part({22, 1, -2}, {1, 1, -3}, FiniteDepthMethod::tabulated), InvalidArgument);
}

}  // namespace test_finite_depth_green
}  // namespace nami::bem
