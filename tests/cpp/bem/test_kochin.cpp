// Kochin functions and the far-field mean drift force (include/nami/bem/kochin.hpp) against closed forms and
// identities: the Green function's far field (John 1950), the radiated energy flux (B_jj), Haskind's relation,
// the optical theorem (energy conservation of the diffracted and radiated waves), MacCamy & Fuchs (1954)
// for a deep-draft vertical cylinder, symmetry in head seas, and a long box against nami's 2-D region matching.
#include <cmath>
#include <numbers>

#include "nami/bem/body_mesh.hpp"
#include "nami/bem/kochin.hpp"
#include "nami/bem/post_processing.hpp"
#include "nami/bem/solver.hpp"
#include "nami/core/complex.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/error.hpp"
#include "nami/hydro/drift_force.hpp"
#include "nami/hydro/rectangle.hpp"
#include "nami/waves/dispersion.hpp"
#include "nami_testing.hpp"

namespace nami::bem {
namespace test_kochin {

using nami::testing::near_relative;
const Environment deep{9.81, 1025.0, infinite_depth};

#ifdef NAMI_SANITIZE_BUILD
constexpr bool fine = false;  // the sanitizer build runs the coarse meshes only
#else
constexpr bool fine = true;
#endif

Complex hankel1(int n, double x) { return {std::cyl_bessel_j(n, x), std::cyl_neumann(n, x)}; }

// G = 1/r + 1/r1 + G_wave -> 2 pi i K Z(z) Z(zeta) H0^(1)(k R) + O(exponentially small) in finite depth, + O((kR)^-2)
// relative in deep water (the local part 1/r + 1/r1 + ... decays like R^-3 beside the wave's R^-1/2).
TEST(Kochin, GreenFunctionFarFieldIsTheOutgoingHankelWave) {
  for (double depth : {infinite_depth, 6.0}) {
    const Environment env{9.81, 1025.0, depth};
    const double omega = 2.0;
    const auto green = green_function(omega, env);
    const double k = green->wavenumber(), K = kochin_depth_factor(k, depth);
    auto Z = [&](double z) { return std::isinf(depth) ? std::exp(k * z) : std::cosh(k * (z + depth)) / std::cosh(k * depth); };
    const Eigen::Vector3d xi(0.3, -0.2, -0.7);
    for (double R : {60.0 / k, 120.0 / k}) {
      const Eigen::Vector3d x(xi.x() + R * std::cos(0.4), xi.y() + R * std::sin(0.4), -0.4);
      const double r = (x - xi).norm(), r1 = (x - Eigen::Vector3d(xi.x(), xi.y(), -xi.z())).norm();
      const Complex G = green->wave_part(x, xi).value + 1.0 / r + 1.0 / r1;
      const Complex far = 2.0 * pi * I * K * Z(x.z()) * Z(xi.z()) * hankel1(0, k * R);
      EXPECT_LT(std::abs(G - far), 2e-3 * std::abs(far)) << "depth " << depth << " kR " << k * R;
    }
  }
}

// The Fourier-series evaluation of sampled directions reproduces a band-limited function and its derivative.
TEST(Kochin, DirectionalSamplesInterpolateBandLimitedFunctions) {
  const int M = kochin_direction_count(2.0, 3.0);
  EXPECT_EQ(M % 2, 0);
  DirectionalSamples s{Eigen::VectorXcd(M)};
  auto f = [](double t) { return std::exp(-I * 6.0 * std::cos(t - 0.3)); };  // k rho = 6 (k = 2, rho = 3)
  auto df = [&](double t) { return I * 6.0 * std::sin(t - 0.3) * f(t); };
  for (int m = 0; m < M; ++m) s.samples(m) = f(s.angle(static_cast<std::size_t>(m)));
  for (double t : {0.1, 1.234, 4.0}) {
    EXPECT_LT(std::abs(s.value(t) - f(t)), 1e-12);
    EXPECT_LT(std::abs(s.derivative(t) - df(t)), 1e-11);
  }
  EXPECT_TRUE(near_relative(s.power_moments()(0), 2 * pi, 1e-13));  // |f| = 1
  EXPECT_LT(std::abs(s.angular_moment()), 1e-11);  // Im(conj f f') = 6 sin(t - 0.3) integrates to 0
  EXPECT_THROW(kochin_depth_factor(0.0, 10.0), InvalidArgument);
  EXPECT_DOUBLE_EQ(kochin_depth_factor(0.7, infinite_depth), 0.7);
  EXPECT_TRUE(near_relative(kochin_depth_factor(0.7, 200.0), 0.7, 1e-14));
}

struct Measured {
  double damping = 0.0, haskind = 0.0, pressure = 0.0;
};

// B_jj = rho omega K / (4 pi) integral |H_j|^2 and X_j(beta) = -rho g H_j(beta + pi) on a truncated cylinder
// (radius 1 m, draft 1 m) rotating about the waterline centre, K a = 1, heading 30 deg.
Measured cylinder_identities(int level, double depth) {
  const Environment env{9.81, 1025.0, depth};
  const double omega = std::sqrt(env.g * std::tanh(std::isinf(depth) ? 1e3 : depth));  // k = 1
  const double beta = pi / 6;
  const auto mesh = mesh_vertical_cylinder(1.0, 1.0, 2 * level, 3 * level, 16 * level);
  const auto r = solve(mesh, std::vector<double>{omega}, std::vector<double>{beta}, env).frequencies[0];
  const double K = kochin_depth_factor(r.wavenumber, depth);
  Measured out;
  for (int j = 0; j < 6; ++j) {
    const DirectionalSamples H{r.kochin_radiation.col(j)};
    const double flux = env.rho * omega * K / (4 * pi) * H.power_moments()(0);
    if (j == 5) {  // yaw of an axisymmetric body radiates nothing
      EXPECT_LT(std::abs(flux), 1e-6 * r.radiation_damping(0, 0));
      EXPECT_LT(std::abs(r.radiation_damping(5, 5)), 1e-6 * r.radiation_damping(0, 0));
      continue;
    }
    out.damping = std::max(out.damping, std::abs(flux / r.radiation_damping(j, j) - 1));
    const Complex X = -env.rho * env.g * H.value(beta + pi);
    if (j == 2 || std::abs(r.excitation(0, j)) > 1e-3 * std::abs(r.excitation(0, 2))) {
      out.haskind = std::max(out.haskind, std::abs(X - r.excitation_haskind(0, j)) / std::abs(r.excitation_haskind(0, j)));
      out.pressure = std::max(out.pressure, std::abs(X - r.excitation(0, j)) / std::abs(r.excitation(0, j)));
    }
  }
  return out;
}

// Both sides carry the mesh's error (the far field of the sources against the potential on the hull); measured
// (docs/verification.md, "Issue 10: drift forces") at 80 panels: damping 7.1 % (deep) / 7.2 % (h = 3 m), Haskind 7.0 / 7.1 %,
// pressure 7.4 / 7.5 %; at 320 panels (deep) 5.0, 5.0, 5.4 %. Bounds: those errors plus a tenth.
TEST(Kochin, DampingIsTheRadiatedEnergyFluxAndHaskindHoldsInDeepWater) {
  const auto coarse = cylinder_identities(1, infinite_depth);
  EXPECT_LT(coarse.damping, 0.079);
  EXPECT_LT(coarse.haskind, 0.078);
  EXPECT_LT(coarse.pressure, 0.083);
  if (fine) {
    const auto finer = cylinder_identities(2, infinite_depth);
    EXPECT_LT(finer.damping, 0.055);
    EXPECT_LT(finer.haskind, 0.055);
    EXPECT_LT(finer.pressure, 0.059);
    EXPECT_LT(finer.damping, coarse.damping);
    EXPECT_LT(finer.haskind, coarse.haskind);
  }
}

TEST(Kochin, DampingIsTheRadiatedEnergyFluxAndHaskindHoldsInFiniteDepth) {
  const auto coarse = cylinder_identities(1, 3.0);
  EXPECT_LT(coarse.damping, 0.079);
  EXPECT_LT(coarse.haskind, 0.078);
  EXPECT_LT(coarse.pressure, 0.083);
}

// Without the lid the discrete solution conserves energy to round-off; the lid (extended boundary integral
// equation) breaks the balance by the mesh's error: measured 3.4 % (fixed) and 0.55 % (floating) on 144 panels.
TEST(Kochin, DriftSatisfiesTheOpticalTheorem) {
  const double a = 1.0;
  const auto mesh = mesh_hemisphere(a, 6, 24);
  const double omega = std::sqrt(deep.g * 1.2 / a), beta = 0.5;
  std::vector<double> w{omega}, b{beta};
  RigidBody body;
  body.mass = deep.rho * 2.0 / 3.0 * pi * a * a * a;
  body.centre_of_gravity = {0, 0, -0.2};
  body.inertia.diagonal() << 0.2 * body.mass, 0.2 * body.mass, 0.25 * body.mass;
  for (auto lid : {LidMode::off, LidMode::automatic}) {
    SolverOptions options;
    options.lid = lid;
    auto results = solve(mesh, w, b, deep, options);
    add_raos(results, mesh, body);
    const auto& f = results.frequencies[0];
    const double k = f.wavenumber;
    const Eigen::VectorXcd xi = f.raos.row(0).transpose();
    for (const auto* motion : {static_cast<const Eigen::VectorXcd*>(nullptr), &xi}) {
      const auto H = total_kochin(f, 0, motion);
      const Eigen::Vector3d p = H.power_moments();
      const double along = deep.rho * k * k / (8 * pi) * (p(0) - std::cos(beta) * p(1) - std::sin(beta) * p(2));
      const Eigen::MatrixXd& drift = motion ? f.drift_force : f.drift_force_fixed;
      const double computed = drift(0, 0) * std::cos(beta) + drift(0, 1) * std::sin(beta);
      const double bound = lid == LidMode::off ? 1e-9 : (motion ? 0.006 : 0.037);
      EXPECT_TRUE(near_relative(computed, along, bound)) << (motion ? "free" : "fixed") << " lid " << to_string(lid);
      EXPECT_GT(computed, 0.0);
      // The drift is along the wave for an axisymmetric body: no force across it, no yaw moment.
      EXPECT_LT(std::abs(-drift(0, 0) * std::sin(beta) + drift(0, 1) * std::cos(beta)), 0.01 * computed);
      EXPECT_LT(std::abs(drift(0, 2)), 1e-3 * computed * a);
    }
  }
}

// MacCamy & Fuchs (1954): the scattered far field of a vertical cylinder spanning the water column; in deep water
// a draft of 4/k leaves e^{-8} of the incident energy below the cylinder. phi_s ~ -(i g / omega) e^{kz} sum eps_n
// i^n (-J_n'(ka)/H_n'(ka)) H_n(kR) cos n theta, whence F_x = (rho g / 2 pi k) integral |S|^2 (1 - cos theta) dtheta with
// S = sum eps_n J_n'(ka)/H_n'(ka) cos n theta (per unit amplitude squared), which tends to (2/3) rho g a as ka -> inf.
double maccamy_fuchs_drift(double ka, double a, const Environment& env) {
  const double k = ka / a;
  auto dj = [](int n, double x) { return n == 0 ? -std::cyl_bessel_j(1, x) : 0.5 * (std::cyl_bessel_j(n - 1, x) - std::cyl_bessel_j(n + 1, x)); };
  auto dh = [](int n, double x) {
    return n == 0 ? -hankel1(1, x) : 0.5 * (hankel1(n - 1, x) - hankel1(n + 1, x));
  };
  const int terms = static_cast<int>(ka) + 25, points = 4 * terms;
  std::vector<Complex> coefficient(static_cast<std::size_t>(terms));
  for (int n = 0; n < terms; ++n) coefficient[static_cast<std::size_t>(n)] = (n == 0 ? 1.0 : 2.0) * dj(n, ka) / dh(n, ka);
  double integral = 0.0;
  for (int m = 0; m < points; ++m) {
    const double t = 2 * pi * m / points;
    Complex S = 0.0;
    for (int n = 0; n < terms; ++n) S += coefficient[static_cast<std::size_t>(n)] * std::cos(n * t);
    integral += std::norm(S) * (1 - std::cos(t)) * 2 * pi / points;
  }
  return env.rho * env.g / (2 * pi * k) * integral;
}

TEST(Kochin, MacCamyFuchsReferenceTendsToTheReflectingWall) {
  // Geometric optics: a large cylinder reflects the whole incident momentum flux over its width, (2/3) rho g a.
  EXPECT_TRUE(near_relative(maccamy_fuchs_drift(60.0, 1.0, deep), 2.0 / 3.0 * deep.rho * deep.g, 0.02));
}

// Measured without the lid (which conserves energy exactly, above), draft 4/k: -4.08 % (160 panels), -0.96 % (640
// panels) with the flux self term; the flat self term gave +3.08 % and +2.75 %, its error depending on the panels'
// aspect ratio (docs/verification.md). Bounds: the measured errors plus a tenth; the finer mesh must cut the error by
// more than 3 (second order: 4).
TEST(Kochin, DeepDraftCylinderDriftMatchesMacCamyFuchs) {
  const double a = 1.0, ka = 1.0, draft = 4.0;
  const double omega = std::sqrt(deep.g * ka / a), expected = maccamy_fuchs_drift(ka, a, deep);
  double previous = 1.0;
  for (int level = 1; level <= (fine ? 2 : 1); ++level) {
    const auto mesh = mesh_vertical_cylinder(a, draft, 2 * level, 8 * level, 16 * level);
    SolverOptions options;
    options.lid = LidMode::off;
    const auto r = solve(mesh, std::vector<double>{omega}, std::vector<double>{0.0}, deep, options).frequencies[0];
    const double error = std::abs(r.drift_force_fixed(0, 0) / expected - 1);
    EXPECT_LT(error, level == 1 ? 0.045 : 0.0106) << "panels " << mesh.size();
    EXPECT_LT(3 * error, previous);
    previous = error;
    EXPECT_LT(std::abs(r.drift_force_fixed(0, 1)), 1e-8 * expected);
  }
}

// A body symmetric about y = 0 in head seas (beta = 0) has no sway drift and no yaw moment; a body symmetric about
// both planes at beta = 90 deg no surge.
TEST(Kochin, SymmetricBodyInHeadSeasHasNoSwayOrYaw) {
  const auto mesh = mesh_shape("box:4,2,1", 0.5);
  const double omega = 2.0;
  const auto r = solve(mesh, std::vector<double>{omega}, std::vector<double>{0.0, pi / 2}, deep).frequencies[0];
  const double scale = std::abs(r.drift_force_fixed(0, 0));
  EXPECT_GT(r.drift_force_fixed(0, 0), 0.0);
  EXPECT_LT(std::abs(r.drift_force_fixed(0, 1)), 1e-8 * scale);
  EXPECT_LT(std::abs(r.drift_force_fixed(0, 2)), 1e-8 * scale * 4.0);
  EXPECT_LT(std::abs(r.drift_force_fixed(1, 0)), 1e-8 * scale);
  EXPECT_LT(std::abs(r.drift_force_fixed(1, 2)), 1e-8 * scale * 4.0);
  EXPECT_GT(r.drift_force_fixed(1, 1), r.drift_force_fixed(0, 0));  // the long side reflects more
}

// A long fixed box in beam seas against the 2-D region-matching drift force per unit length times the length
// (deep water: the 2-D section in h = 15 m, k h = 15).
TEST(Kochin, LongBoxInBeamSeasApproachesTheTwoDimensionalDrift) {
  const double beam = 2.0, draft = 1.0, k = 1.0;
  const double omega = std::sqrt(deep.g * k);
  const hydro::RectangleSolver section({beam / 2, draft}, Environment{deep.g, deep.rho, 15.0});
  const auto s = section.solve(omega * std::sqrt(std::tanh(15.0)));
  const double per_length = hydro::drift_force_far_field(s.reflection, s.transmission, s.wavenumber, Environment{deep.g, deep.rho, 15.0});
  // Measured F_3D / (L F_2D): 0.9498 (L = 10 m, 176 panels), 0.9571 (L = 20 m, 336 panels); linear in 1/L that
  // extrapolates to 0.964 (the flat self term: 0.9656, 0.9682, 0.971). The shortfall is of the size of the lid's shift
  // on these coarse panels (without the lid 0.974 at both lengths, 0.985 / 0.980 with the flat self term) and of
  // the ends' oscillating share. Bounds: the measured shortfalls plus a tenth, and the ratio must grow with L.
  double previous = 0.0;
  for (double length : fine ? std::vector<double>{10.0, 20.0} : std::vector<double>{10.0}) {
    const auto mesh = mesh_shape("box:" + std::to_string(beam) + "," + std::to_string(length) + "," + std::to_string(draft), 0.5);
    const auto r = solve(mesh, std::vector<double>{omega}, std::vector<double>{0.0}, deep).frequencies[0];
    const double ratio = r.drift_force_fixed(0, 0) / (per_length * length);
    EXPECT_LT(1 - ratio, length == 10.0 ? 0.0552 : 0.0472) << "L " << length;
    EXPECT_LT(ratio, 1.0);
    EXPECT_GT(ratio, previous);
    previous = ratio;
    EXPECT_LT(std::abs(r.drift_force_fixed(0, 1)), 1e-8 * per_length * length);
  }
}

TEST(Kochin, InvalidInputIsRefused) {
  const auto mesh = mesh_hemisphere(1.0, 3, 8);
  const auto r = solve(mesh, std::vector<double>{2.0}, std::vector<double>{0.0}, deep).frequencies[0];
  EXPECT_THROW(total_kochin(r, 1, nullptr), InvalidArgument);
  const Eigen::VectorXcd short_motion = Eigen::VectorXcd::Zero(3);
  EXPECT_THROW(total_kochin(r, 0, &short_motion), InvalidArgument);
  EXPECT_THROW(kochin_direction_count(1.0, -1.0), InvalidArgument);
  EXPECT_THROW(far_field_elevation(total_kochin(r, 0, nullptr), 0.0, 0.0, r.wavenumber, 2.0, deep), InvalidArgument);
}

}  // namespace test_kochin
}  // namespace nami::bem
