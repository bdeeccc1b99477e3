// The panel method in the exact zero- and infinite-frequency limits against closed forms: a deeply
// submerged sphere (A = rho V / 2, Lamb 1932 section 92), the floating hemisphere's surge at zero frequency
// and heave at infinite frequency (the double body is a whole sphere in both: A = rho V_hemisphere / 2),
// the Froude-Krylov heave force at zero frequency (rho g A_WP), symmetry of A, threads and the lid.
#include <cmath>
#include <numbers>

#include "nami/bem/body_mesh.hpp"
#include "nami/bem/limit_green_function.hpp"
#include "nami/bem/solver.hpp"
#include "nami/core/error.hpp"
#include "nami_testing.hpp"

namespace nami::bem {
namespace test_solver {

using nami::testing::near_relative;
constexpr double pi = std::numbers::pi;
constexpr double inf = std::numeric_limits<double>::infinity();
const Environment water{9.81, 1025.0, inf};

#ifdef NAMI_SANITIZE_BUILD
constexpr int refine = 1;  // the sanitizer build runs the coarse meshes only
#else
constexpr int refine = 2;
#endif

FrequencyResult limit(const Mesh& mesh, LimitGreenFunction::Limit which, SolverOptions options = {}) {
  return solve_frequency(mesh, LimitGreenFunction(which), {}, water, options);
}

// Constant panels with the flux-consistent self term (SelfTerm::flux) converge at second order in the panel size,
// from below on these inscribed polyhedra (their volume deficit). Errors measured on these meshes: sphere A11
// -6.1 % (72 panels), -1.42 % (288); A33 -10.3 %, -2.59 % (the poles' triangles); the bounds are those errors
// plus a tenth, and halving the panel size must cut each error by more than 3 (2^2 = 4 at second order). The
// classical flat self term (SelfTerm::flat) converged at first order from above: A11 +7.0 % and +6.0 %.
TEST(PanelMethod, DeeplySubmergedSphereHasHalfItsDisplacedMass) {
  const double a = 1.0;
  const double expected = water.rho * 2.0 / 3.0 * pi * a * a * a;  // rho V / 2; the free surface at 20 a adds < 1e-4
  const double bound[2][2] = {{0.067, 0.114}, {0.0157, 0.0285}};   // (level, surge/heave)
  double previous[2] = {0.0, 0.0};
  for (int level = 1; level <= refine; ++level) {
    const auto mesh = mesh_sphere(a, {0, 0, -20 * a}, 6 * level, 12 * level);
    SolverOptions options;
    options.rotation_centre = {0, 0, -20 * a};
    for (auto which : {LimitGreenFunction::Limit::zero_frequency, LimitGreenFunction::Limit::infinite_frequency}) {
      const auto r = limit(mesh, which, options);
      const double errors[2] = {r.added_mass(0, 0) / expected - 1, r.added_mass(2, 2) / expected - 1};
      for (int m = 0; m < 2; ++m) {
        EXPECT_LT(errors[m], 0.0) << "level " << level << " mode " << m;
        EXPECT_LT(-errors[m], bound[level - 1][m]) << "level " << level << " mode " << m;
        if (level == 2 && which == LimitGreenFunction::Limit::zero_frequency) {
          EXPECT_GT(previous[m] / -errors[m], 3.0) << "mode " << m;
        }
        if (level == 1 && which == LimitGreenFunction::Limit::zero_frequency) previous[m] = -errors[m];
      }
      EXPECT_TRUE(near_relative(r.added_mass(0, 0), r.added_mass(1, 1), 1e-10));
      // Rotations of a sphere about its centre move no water on the exact sphere; the polyhedron's
      // panels leave a residue that falls with the panel size.
      EXPECT_LT(std::abs(r.added_mass(3, 3)), (level == 1 ? 1e-3 : 1e-4) * expected * a * a);
    }
  }
}

// The same second-order convergence: hemisphere A11(0) -3.3 % (64 panels), -0.74 % (256); A33(inf) -5.9 %, -1.42 %
// (flat self term: +7.2 %, +4.9 %; +3.4 %, +3.5 %).
TEST(PanelMethod, FloatingHemisphereLimitsAreHalfASphere) {
  const double a = 2.0;
  const double half_sphere = water.rho * pi * a * a * a / 3.0;  // rho V_hemisphere / 2
  const double bound[2][2] = {{0.037, 0.065}, {0.0082, 0.0157}};
  double previous[2] = {0.0, 0.0};
  for (int level = 1; level <= refine; ++level) {
    const auto mesh = mesh_hemisphere(a, 4 * level, 16 * level);
    // Zero frequency: a rigid wall at z = 0; surge of the double body is a sphere's translation.
    const auto zero = limit(mesh, LimitGreenFunction::Limit::zero_frequency);
    // Infinite frequency: phi = 0 on z = 0; heave of the double body is a sphere's translation.
    const auto high = limit(mesh, LimitGreenFunction::Limit::infinite_frequency);
    const double errors[2] = {zero.added_mass(0, 0) / half_sphere - 1, high.added_mass(2, 2) / half_sphere - 1};
    for (int m = 0; m < 2; ++m) {
      EXPECT_LT(errors[m], 0.0) << "level " << level << " mode " << m;
      EXPECT_LT(-errors[m], bound[level - 1][m]) << "level " << level << " mode " << m;
      if (level == 2) {
        EXPECT_GT(previous[m] / -errors[m], 3.0) << "mode " << m;
      }
      previous[m] = -errors[m];
    }
    EXPECT_DOUBLE_EQ(zero.radiation_damping.norm(), 0.0);
  }
}

TEST(PanelMethod, AddedMassIsSymmetricAndThreadsAgree) {
  // An asymmetric body: a box with an off-centre column, rotations about an off-centre point.
  hydro::Body body;
  body.boxes.push_back({"pontoon", 1.0, 0.5, 0.0, 8.0, 4.0, 2.0});
  body.cylinders.push_back({"column", 3.0, 1.0, 2.0, 2.0, 4.0});
  const auto mesh = mesh_body(body, 4.0, {1.0});
  SolverOptions options;
  options.rotation_centre = {0.3, -0.2, -1.0};
  options.threads = 1;
  const auto one = limit(mesh, LimitGreenFunction::Limit::infinite_frequency, options);
  options.threads = 2;
  const auto two = limit(mesh, LimitGreenFunction::Limit::infinite_frequency, options);
  EXPECT_EQ((one.added_mass - two.added_mass).norm(), 0.0);
  // Collocation is not exactly symmetric: the asymmetry is a discretisation error, a few % of the norm on
  // this coarse mesh, falling as the panels shrink.
  const auto& A = one.added_mass;
  const double asymmetry = (A - A.transpose()).norm() / A.norm();
  EXPECT_LT(asymmetry, 0.03);
  for (int i = 0; i < 6; ++i) EXPECT_GT(A(i, i), 0.0);
}

// solve() runs the frequencies in parallel (one thread each) when there are at least as many as threads: the
// results must be those of the sequential sweep, bit for bit (a solve does not depend on its thread count), in
// deep water with both limits and in finite depth; a bad omega is refused before any frequency is solved.
TEST(PanelMethod, FrequenciesInParallelEqualTheSequentialSweep) {
  const auto mesh = mesh_vertical_cylinder(1.0, 1.0, 1, 2, 8);
  const std::vector<double> beta{0.0, 0.7};
  for (double depth : {inf, 4.0}) {
    const Environment env{9.81, 1025.0, depth};
    const std::vector<double> omega = std::isinf(depth) ? std::vector<double>{0.0, 1.1, 2.3, inf} : std::vector<double>{0.8, 1.1, 2.3};
    SolverOptions options;
    options.rotation_centre = {0.3, -0.2, -0.4};
    options.threads = 1;
    const auto sequential = solve(mesh, omega, beta, env, options);
    options.threads = 2;
    const auto parallel = solve(mesh, omega, beta, env, options);
    ASSERT_EQ(parallel.frequencies.size(), omega.size());
    for (std::size_t f = 0; f < omega.size(); ++f) {
      const auto &a = sequential.frequencies[f], &b = parallel.frequencies[f];
      EXPECT_EQ(a.omega, b.omega);
      EXPECT_EQ((a.added_mass - b.added_mass).norm(), 0.0) << "depth " << depth << " omega " << omega[f];
      EXPECT_EQ((a.radiation_damping - b.radiation_damping).norm(), 0.0) << "depth " << depth << " omega " << omega[f];
      EXPECT_EQ((a.excitation - b.excitation).norm(), 0.0) << "depth " << depth << " omega " << omega[f];
    }
  }
  SolverOptions options;
  options.threads = 2;
  EXPECT_THROW(solve(mesh, std::vector<double>{1.0, 0.0}, beta, Environment{9.81, 1025.0, 4.0}, options), InvalidArgument);
}

TEST(PanelMethod, LidLeavesTheLimitsUnchanged) {
  const auto mesh = mesh_vertical_cylinder(1.0, 1.0, 3, 3, 24);
  SolverOptions with;
  with.lid = LidMode::on;
  const auto lid = limit(mesh, LimitGreenFunction::Limit::infinite_frequency, with);
  const auto none = limit(mesh, LimitGreenFunction::Limit::infinite_frequency);
  EXPECT_TRUE(lid.lid_used);
  EXPECT_GT(lid.lid_panels, 0u);
  EXPECT_FALSE(none.lid_used);
  // The exterior solution is unique; lid sources change only the discretisation.
  for (int i : {0, 2, 4}) EXPECT_TRUE(near_relative(lid.added_mass(i, i), none.added_mass(i, i), 0.02)) << i;
}

TEST(PanelMethod, FroudeKrylovHeaveAtZeroFrequencyIsTheHydrostaticForce) {
  const auto mesh = mesh_vertical_cylinder(1.5, 2.0, 2, 2, 16);
  const std::vector<double> omega{0.0}, beta{0.0, 0.7};
  const auto r = solve(mesh, omega, beta, water);
  const double awp = mesh.hydrostatics().waterplane_area;
  for (int h = 0; h < 2; ++h) {
    EXPECT_TRUE(near_relative(r.frequencies[0].froude_krylov(h, 2).real(), water.rho * water.g * awp, 1e-12));
    EXPECT_NEAR(std::abs(r.frequencies[0].diffraction(h, 2)), 0.0, 1e-9);
    EXPECT_TRUE(near_relative(std::abs(r.frequencies[0].excitation_haskind(h, 2)), std::abs(r.frequencies[0].excitation(h, 2)), 1e-12));
  }
  const std::vector<double> high{inf};
  EXPECT_EQ(solve(mesh, high, beta, water).frequencies[0].excitation.norm(), 0.0);
}

TEST(PanelMethod, InvalidInputIsRefused) {
  const auto mesh = mesh_hemisphere(1.0, 3, 8);
  const std::vector<double> beta{0.0};
  for (double w : {-1.0, std::nan("")}) {
    const std::vector<double> omega{w};
    EXPECT_THROW(solve(mesh, omega, beta, water), InvalidArgument);
  }
  const std::vector<double> zero{0.0};
  const std::vector<double> bad_beta{std::nan("")};
  EXPECT_THROW(solve(mesh, zero, bad_beta, water), InvalidArgument);
  EXPECT_THROW(solve(mesh, std::vector<double>{}, beta, water), InvalidArgument);
  EXPECT_THROW(solve(mesh, zero, beta, Environment{9.81, 1025.0, 50.0}), InvalidArgument);  // limits are deep water
  SolverOptions o;
  o.wave_quadrature = 3;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("wave_quadrature"), std::string::npos);
  EXPECT_THROW(solve(mesh, zero, beta, water, o), InvalidArgument);
  o = {};
  o.lid_depth = -1;
  EXPECT_THROW(solve(mesh, zero, beta, water, o), InvalidArgument);
  EXPECT_THROW(lid_mode_from_string("maybe"), InvalidArgument);
  EXPECT_EQ(lid_mode_from_string(to_string(LidMode::off)), LidMode::off);
  EXPECT_THROW(solve(flipped_normals(mesh), zero, beta, water), InvalidArgument);
}

}  // namespace test_solver
}  // namespace nami::bem

namespace nami::bem {
namespace test_solver {

// Finite frequency (deep-water Green function of bem-green), floating hemisphere a = 1 m at K a = 1:
// damping against the Haskind-Newman relation (energy flux of the exciting force's far field; Newman 1977,
// eq. 6.167): B33 = omega^3 |X3|^2 / (2 rho g^3), B11 = omega^3 |X1|^2 / (4 rho g^3) for an axisymmetric body
// in deep water; and Haskind = pressure integration. Both sides carry the mesh's first-order error: measured
// 8.7 / 7.6 % (surge / heave damping, 64 panels) and 4.2 / 3.4 % (256 panels); Haskind 2.3e-3, 1.0e-3.
TEST(PanelMethod, DampingAndHaskindIdentitiesConverge) {
  const Environment sea{9.81, 1000.0, infinite_depth};
  const double omega = std::sqrt(sea.g);  // K a = 1
  const std::vector<double> w{omega}, beta{0.0};
  SolverOptions options;
  options.lid = LidMode::off;
  double previous[2] = {inf, inf};
  for (int level = 1; level <= refine; ++level) {
    const auto mesh = mesh_hemisphere(1.0, 4 * level, 16 * level);
    const auto r = solve(mesh, w, beta, sea, options).frequencies[0];
    const double g3 = sea.rho * sea.g * sea.g * sea.g;
    const double b33 = std::pow(omega, 3) * std::norm(r.excitation(0, 2)) / (2 * g3);
    const double b11 = std::pow(omega, 3) * std::norm(r.excitation(0, 0)) / (4 * g3);
    const double e33 = std::abs(r.radiation_damping(2, 2) / b33 - 1), e11 = std::abs(r.radiation_damping(0, 0) / b11 - 1);
    EXPECT_LT(e11, level == 1 ? 0.096 : 0.047);
    EXPECT_LT(e33, level == 1 ? 0.084 : 0.038);
    EXPECT_LT(e11, previous[0]);
    EXPECT_LT(e33, previous[1]);
    previous[0] = e11;
    previous[1] = e33;
    for (int j : {0, 2, 4})
      EXPECT_TRUE(near_relative(std::abs(r.excitation_haskind(0, j)), std::abs(r.excitation(0, j)), level == 1 ? 2.6e-3 : 1.2e-3)) << j;
    EXPECT_TRUE(near_relative(r.radiation_damping(0, 4), r.radiation_damping(4, 0), 0.03));
    EXPECT_GT(r.radiation_damping(2, 2), 0.0);
  }
}

}  // namespace test_solver
}  // namespace nami::bem
