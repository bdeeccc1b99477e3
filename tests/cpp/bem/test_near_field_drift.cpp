// Near-field (pressure integration) mean drift (include/nami/bem/near_field_drift.hpp) against identities: the
// hydrostatic and waterline terms of a body displaced without waves (wall-sided and spherical bodies, whose
// second-order hydrostatic force is known in closed form), and the far-field (momentum) drift of kochin.hpp on
// a fixed vertical cylinder and a floating hemisphere as the mesh is refined (docs/verification.md).
#include <cmath>
#include <functional>

#include "nami/bem/body_mesh.hpp"
#include "nami/bem/kochin.hpp"
#include "nami/bem/near_field_drift.hpp"
#include "nami/bem/post_processing.hpp"
#include "nami/bem/solver.hpp"
#include "nami/core/complex.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/error.hpp"
#include "nami_testing.hpp"

namespace nami::bem {
namespace test_near_field_drift {

using nami::testing::near_relative;

const Environment deep{9.81, 1025.0, infinite_depth};

#ifdef NAMI_SANITIZE_BUILD
constexpr bool fine = false;  // the sanitizer build runs the coarse meshes only
#else
constexpr bool fine = true;
#endif

double mean(Complex a, Complex b) { return 0.5 * (a * std::conj(b)).real(); }

// A result without flow (Phi = 0) at omega [rad/s]: only the displaced hydrostatics act.
FrequencyResult still_water(const Mesh& mesh, double omega) {
  FrequencyResult r;
  r.omega = omega;
  const auto n = static_cast<Eigen::Index>(mesh.size());
  r.hull_potential = Eigen::MatrixXcd::Zero(n, 7);
  r.hull_velocity = Eigen::MatrixXcd::Zero(3 * n, 7);
  r.excitation = Eigen::MatrixXcd::Zero(1, 6);
  return r;
}

// A vertical wall-sided prism tilted about a horizontal axis through its waterplane centre keeps its immersed
// volume and has an odd righting moment: no second-order mean force or moment (docs/theory/drift_force.md, 4).
// The waterline and hydrostatic terms cancel to round-off (both exact for flat panels).
TEST(NearFieldDrift, TiltedWallSidedPrismHasNoSecondOrderHydrostaticLoad) {
  const auto cylinder = mesh_vertical_cylinder(1.0, 1.0, 2, 3, 32);
  Eigen::VectorXcd tilt(6);
  tilt << 0, 0, 0, Complex(0.1, 0.02), Complex(-0.03, 0.05), 0;
  const auto d = near_field_drift(cylinder, still_water(cylinder, 1.0), 0, &tilt, deep, Eigen::Vector3d::Zero());
  const double scale = deep.rho * deep.g * pi * 0.01;  // rho g A_WP |alpha|^2 R
  EXPECT_GT(d.waterline.norm(), 0.0);
  EXPECT_LT(d.total().norm(), 1e-12 * scale);
}

// A sphere rotated about its centre and translated keeps its wetted surface; its buoyancy rho g (V - A_WP xi_z) e_z
// acts through the moved centre: F^(2) = 0, M^(2) = -rho g A_WP <xi x xi_z e_z>. On the faceted hemisphere the
// waterline panels lean (n_z != 0), so heave and the moment carry the mesh's error, which falls with refinement:
// measured heave/scale 1.6e-2 (8 x 32 panels) and 8.0e-3 (16 x 64); moment errors 5.5 % and 2.7 %. Bounds: those plus a tenth.
TEST(NearFieldDrift, DisplacedSphereHasOnlyTheMovedBuoyancysMoment) {
  Eigen::VectorXcd motion(6);
  motion << Complex(0.2, 0.1), Complex(-0.1, 0.05), Complex(0.15, -0.07), Complex(0.1, 0.02), Complex(-0.03, 0.05), Complex(0.04, 0.01);
  double previous = 1.0;
  for (int level : {1, 2}) {
    const auto hemi = mesh_hemisphere(1.0, 8 * level, 32 * level);
    const auto d = near_field_drift(hemi, still_water(hemi, 1.0), 0, &motion, deep, Eigen::Vector3d::Zero()).total();
    const double A = hemi.hydrostatics().waterplane_area, rg = deep.rho * deep.g, scale = rg * A * motion.squaredNorm();
    EXPECT_LT(std::abs(d(0)), 1e-12 * scale);
    EXPECT_LT(std::abs(d(1)), 1e-12 * scale);
    const double heave = std::abs(d(2)) / scale;
    EXPECT_LT(heave, level == 1 ? 0.018 : 0.0088);
    const double roll = -rg * A * mean(motion(1), motion(2)), pitch = rg * A * mean(motion(0), motion(2));
    const double error = std::hypot(d(3) - roll, d(4) - pitch) / std::hypot(roll, pitch);
    EXPECT_LT(error, level == 1 ? 0.060 : 0.030);
    EXPECT_LT(error, previous);
    previous = error;
    EXPECT_LT(std::abs(d(5)), 1e-12 * scale);
  }
}

struct Comparison {
  std::size_t panels = 0;
  double near = 0.0, far = 0.0;
};

// The fixed body's surge drift, near field against far field, at K a = 1, head seas (no lid: the far field then
// conserves energy to round-off; docs/verification.md "Issue 10: near-field drift").
Comparison fixed_surge(const Mesh& mesh, double omega) {
  SolverOptions o;
  o.hull_flow = true;
  o.lid = LidMode::off;
  const auto r = solve(mesh, std::vector<double>{omega}, std::vector<double>{0.0}, deep, o);
  const auto& f = r.frequencies[0];
  return {mesh.size(), f.drift_force_near_field_fixed(0, 0), f.drift_force_fixed(0, 0)};
}

// Measured (docs/verification.md): truncated cylinder a = 1, T = 1: 80 panels near/far - 1 = -6.6 %, 320 panels -2.0 %
// (the velocity-squared term sees the singular flow at the bottom rim); hemisphere 64 panels -5.0 %, 256 panels -1.0 %,
// 1024 panels -0.07 % (with the flat self term; the hemisphere with the flux self term below). Bounds: the measured
// differences plus a tenth.
TEST(NearFieldDrift, FixedCylinderNearFieldTendsToTheFarField) {
  const double omega = std::sqrt(deep.g);
  const auto coarse = fixed_surge(mesh_vertical_cylinder(1.0, 1.0, 2, 3, 16), omega);
  EXPECT_TRUE(near_relative(coarse.near, coarse.far, 0.072)) << coarse.near << " vs " << coarse.far;
  if (fine) {
    const auto finer = fixed_surge(mesh_vertical_cylinder(1.0, 1.0, 4, 6, 32), omega);
    EXPECT_TRUE(near_relative(finer.near, finer.far, 0.022)) << finer.near << " vs " << finer.far;
    EXPECT_LT(std::abs(finer.near / finer.far - 1), std::abs(coarse.near / coarse.far - 1));
  }
}

TEST(NearFieldDrift, FixedHemisphereNearFieldTendsToTheFarFieldInAllDofs) {
  const double omega = std::sqrt(deep.g);
  for (int level : {1, 2}) {
    if (level == 2 && !fine) break;
    const auto mesh = mesh_hemisphere(1.0, 4 * level, 16 * level);
    SolverOptions o;
    o.hull_flow = true;
    o.lid = LidMode::off;
    const double beta = 0.0;
    const auto r = solve(mesh, std::vector<double>{omega}, std::vector<double>{beta}, deep, o);
    const auto& f = r.frequencies[0];
    const double surge = f.drift_force_near_field_fixed(0, 0);
    // Measured near/far - 1 with the hull velocity from the potential's gradient (HullVelocity::automatic here):
    // +0.47 % (64 panels), -0.093 % (256), -0.138 % (576), -0.114 % (1024), -0.068 % (2304); with the sources' velocity
    // it was -0.39, +1.60, +1.56, +1.35, +1.02 % (first order: docs/verification.md "The velocity on the hull").
    // Bounds: measured plus a tenth.
    EXPECT_EQ(f.hull_velocity_method, HullVelocity::gradient);
    EXPECT_TRUE(near_relative(surge, f.drift_force_fixed(0, 0), level == 1 ? 0.0052 : 0.00102));
    // head seas on an axisymmetric body: no sway, roll or yaw; the far-field yaw is zero too
    EXPECT_LT(std::abs(f.drift_force_near_field_fixed(0, 1)), 1e-6 * surge);
    EXPECT_LT(std::abs(f.drift_force_near_field_fixed(0, 3)), 1e-6 * surge);
    EXPECT_LT(std::abs(f.drift_force_near_field_fixed(0, 5)), 1e-6 * surge);
  }
}

// The two hull velocities on the fixed hemisphere at 256 panels (K a = 1, head seas): the potential's gradient brings
// the near field to the far field 17 times closer than the sources' velocity (-0.093 % against +1.60 %), and
// automatic picks it only where it was measured better: smooth hull and flux self term (not with the flat term, whose
// potential has the first-order error: -2.87 % against -1.04 %; not on the cylinder's sharp bottom edge).
TEST(NearFieldDrift, HullVelocityFromThePotentialsGradientOnSmoothHulls) {
  const double omega = std::sqrt(deep.g);
  const auto mesh = mesh_hemisphere(1.0, 8, 32);
  auto departure = [&](HullVelocity method, SelfTerm term, HullVelocity* used) {
    SolverOptions o;
    o.hull_flow = true;
    o.lid = LidMode::off;
    o.hull_velocity = method;
    o.self_term = term;
    const auto r = solve(mesh, std::vector<double>{omega}, std::vector<double>{0.0}, deep, o);
    const auto& f = r.frequencies[0];
    if (used) *used = f.hull_velocity_method;
    return f.drift_force_near_field_fixed(0, 0) / f.drift_force_fixed(0, 0) - 1;
  };
  HullVelocity used = HullVelocity::automatic;
  const double gradient = departure(HullVelocity::gradient, SelfTerm::flux, &used);
  EXPECT_EQ(used, HullVelocity::gradient);
  const double sources = departure(HullVelocity::sources, SelfTerm::flux, &used);
  EXPECT_EQ(used, HullVelocity::sources);
  EXPECT_LT(std::abs(gradient), 0.00102);
  EXPECT_LT(std::abs(gradient), 0.1 * std::abs(sources)) << gradient << " vs " << sources;
  (void)departure(HullVelocity::automatic, SelfTerm::flat, &used);
  EXPECT_EQ(used, HullVelocity::sources);
  SolverOptions o;
  o.hull_flow = true;
  const auto cylinder = solve(mesh_vertical_cylinder(1.0, 1.0, 2, 3, 16), std::vector<double>{omega}, std::vector<double>{0.0}, deep, o);
  EXPECT_EQ(cylinder.frequencies[0].hull_velocity_method, HullVelocity::sources);
  EXPECT_EQ(hull_velocity_from_string("gradient"), HullVelocity::gradient);
  EXPECT_THROW((void)hull_velocity_from_string("pv"), InvalidArgument);
}

// A field Phi given on the hull (its velocity, and the first-order force -i omega rho integral Phi N dS from it), no
// solve: the identities below hold for any smooth pressure field.
FrequencyResult given_flow(const Mesh& mesh, double omega, const std::function<Complex(const Eigen::Vector3d&)>& phi,
                           const std::function<Eigen::Vector3cd(const Eigen::Vector3d&)>& velocity, const Eigen::Vector3d& c) {
  FrequencyResult r = still_water(mesh, omega);
  r.added_mass = r.radiation_damping = Matrix6d::Zero();
  const auto geometry = mesh.geometry();
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const auto& g = geometry[i];
    const auto row = static_cast<Eigen::Index>(i);
    r.hull_potential(row, 6) = phi(g.centroid);
    r.hull_velocity.block<3, 1>(3 * row, 6) = velocity(g.centroid);
    Vector6d N;
    N << g.normal, (g.centroid - c).cross(g.normal);
    r.excitation.row(0) -= (I * omega * deep.rho * g.area * r.hull_potential(row, 6)) * N.transpose().cast<Complex>();
  }
  return r;
}

// A sphere rotated about its centre keeps its wetted surface, so in any pressure field its mean force is the fixed
// body's: the motion and rotation terms cancel the change of the waterline term (integrating X . grad p over the
// sphere by parts, X = alpha x r tangential). Phi = 1 (only the rotation term and the waterline change) and
// Phi = e^{kz}; complex roll and pitch amplitudes. The check that found the conjugate: Eigen's cross() of complex
// vectors returns conj(alpha x r), which doubled the waterline change instead of cancelling it (sum 2x the change).
// Measured |sum| / |waterline change|: 1e-16 (Phi = 1), 7.6e-4 (e^{kz}, 16 x 64 panels); bounds 1e-12 and 2e-3.
TEST(NearFieldDrift, SphereRotatedAboutItsCentreFeelsTheFixedBodysForceInAnyField) {
  const auto hemi = mesh_hemisphere(1.0, 16, 64);
  const double omega = std::sqrt(deep.g), k = 1.0;
  const Eigen::Vector3d c = Eigen::Vector3d::Zero();
  Eigen::VectorXcd rotation = Eigen::VectorXcd::Zero(6);
  rotation(3) = Complex(-0.1, 0.25);
  rotation(4) = Complex(0.3, 0.1);
  const auto uniform = given_flow(
      hemi, omega, [](const Eigen::Vector3d&) { return Complex(1.0); }, [](const Eigen::Vector3d&) { return Eigen::Vector3cd::Zero().eval(); }, c);
  const auto decaying = given_flow(
      hemi, omega, [&](const Eigen::Vector3d& x) { return Complex(std::exp(k * x.z())); },
      [&](const Eigen::Vector3d& x) { return Eigen::Vector3cd(0.0, 0.0, k * std::exp(k * x.z())); }, c);
  int field = 0;
  for (const auto* r : {&uniform, &decaying}) {
    const auto fixed = near_field_drift(hemi, *r, 0, nullptr, deep, c), moved = near_field_drift(hemi, *r, 0, &rotation, deep, c);
    const Vector6d change = moved.waterline - fixed.waterline;
    const Vector6d sum = change + moved.motion + moved.rotation + moved.hydrostatic;
    EXPECT_GT(change.head<2>().norm(), 1.0);
    EXPECT_LT(sum.head<2>().norm(), (field == 0 ? 1e-12 : 2e-3) * change.head<2>().norm()) << "field " << field;
    ++field;
  }
}

// The same with the solved flow: a hemisphere pitching about its centre (radiation potential zero but for the facets)
// in the diffracted wave, K a = 1. Before the conjugate was fixed the motion + rotation terms reached only 62-75 % of
// the waterline change at every mesh. Measured (pitching - fixed) / fixed: 1.43 % (64 panels), 0.62 % (256), 0.27 % (1024).
TEST(NearFieldDrift, HemispherePitchingAboutItsCentreKeepsTheFixedBodysDrift) {
  const double omega = std::sqrt(deep.g);
  Eigen::VectorXcd pitch = Eigen::VectorXcd::Zero(6);
  pitch(4) = Complex(0.3, 0.1);
  double previous = 1.0;
  for (int level : {1, 2}) {
    const auto mesh = mesh_hemisphere(1.0, 4 * level, 16 * level);
    SolverOptions o;
    o.hull_flow = true;
    o.lid = LidMode::off;
    const auto r = solve(mesh, std::vector<double>{omega}, std::vector<double>{0.0}, deep, o);
    const auto& f = r.frequencies[0];
    const double fixed = f.drift_force_near_field_fixed(0, 0);
    const double pitching = near_field_drift(mesh, f, 0, &pitch, deep, Eigen::Vector3d::Zero()).total()(0);
    const double departure = std::abs(pitching / fixed - 1);
    EXPECT_LT(departure, level == 1 ? 0.016 : 0.0068) << pitching << " vs " << fixed;
    EXPECT_LT(departure, previous);
    previous = departure;
  }
}

// No motion: the floating body's formula is the fixed body's, term by term.
TEST(NearFieldDrift, ZeroMotionIsTheFixedBody) {
  const auto box = mesh_shape("box:2,1,0.6", 0.25);
  SolverOptions o;
  o.hull_flow = true;
  const Eigen::Vector3d c(0.2, -0.1, -0.3);
  o.rotation_centre = c;
  const auto r = solve(box, std::vector<double>{2.5}, std::vector<double>{0.7}, deep, o);
  const Eigen::VectorXcd none = Eigen::VectorXcd::Zero(6);
  const auto moving = near_field_drift(box, r.frequencies[0], 0, &none, deep, c).total();
  const Vector6d fixed = r.frequencies[0].drift_force_near_field_fixed.row(0).transpose();
  EXPECT_LT((moving - fixed).norm(), 1e-12 * fixed.norm());
}

// a = 1 m floating at its equator: the mass of the mesh's displaced water (the RAOs about different centres are then
// the same motion: the stiffness's transformation assumes equilibrium).
RigidBody floating_hemisphere(const Mesh& mesh) {
  RigidBody body;
  body.mass = deep.rho * mesh.hydrostatics().volume;
  body.centre_of_gravity = {0, 0, -0.3};
  body.inertia.diagonal() << 0.5 * body.mass, 0.5 * body.mass, 0.6 * body.mass;
  return body;
}

// The freely floating hemisphere (a = 1 m, G 0.3 m below the waterplane, gyradii 0.71, 0.71, 0.77 m), K a = 2, no
// lid: near field (add_raos fills drift_force_near_field) against the far field of the same RAOs; sway in beam seas is
// surge in head seas turned. Measured near/far - 1 (flux self term, hull velocity from the potential's gradient):
// +2.47 % (64 panels), +1.73 % (256), +0.80 % (576), +0.42 % (1024), +0.17 % (2304); with the sources' velocity -7.87,
// +0.03, +1.34, +1.54, +1.40 % (through zero, then level); with the flat self term and the sources' velocity (before
// both) -16.5, -5.1, -2.3, -1.3, -0.57 % (docs/verification.md "The velocity on the hull"). Bounds: measured plus a
// tenth.
TEST(NearFieldDrift, FloatingHemisphereNearFieldTendsToTheFarField) {
  const double omega = std::sqrt(2.0 * deep.g);
  double previous = 1.0;
  for (int level : {1, 2}) {
    if (level == 2 && !fine) break;
    const auto mesh = mesh_hemisphere(1.0, 4 * level, 16 * level);
    SolverOptions o;
    o.hull_flow = true;
    o.lid = LidMode::off;
    auto r = solve(mesh, std::vector<double>{omega}, std::vector<double>{0.0, pi / 2}, deep, o);
    add_raos(r, mesh, floating_hemisphere(mesh));
    const auto& f = r.frequencies[0];
    ASSERT_EQ(f.drift_force_near_field.rows(), 2);
    const double surge = f.drift_force_near_field(0, 0), departure = std::abs(surge / f.drift_force(0, 0) - 1);
    EXPECT_LT(departure, level == 1 ? 0.0272 : 0.0190) << surge << " vs " << f.drift_force(0, 0);
    EXPECT_LT(departure, previous);
    previous = departure;
    EXPECT_TRUE(near_relative(f.drift_force_near_field(1, 1), surge, 1e-6));
    EXPECT_LT(std::abs(f.drift_force_near_field(0, 1)), 1e-6 * surge);
    EXPECT_LT(std::abs(f.drift_force_near_field(0, 5)), 1e-6 * surge);
  }
}

// The rotation centre is a convention of the RAOs, not of the physics: about c' = c + d the same motion has the
// translation xi + alpha x d. The horizontal drift does not depend on it. The rotation completed to second order about
// c instead of c' adds the steady translation delta = alpha x (alpha x d) / 2, so the vertical force differs by the
// hydrostatic -rho g A_WP <delta_z> (docs/theory/drift_force.md, section 4). The discrete problem is exactly linear in
// the centre (n_{4..6} about c' = about c - d x n), so both hold to round-off: bounds 1e-12 (surge, sway) and 1e-9.
TEST(NearFieldDrift, RotationCentreChangesOnlyTheSecondOrderTranslation) {
  const auto mesh = mesh_hemisphere(1.0, 8, 32);
  const double omega = std::sqrt(1.5 * deep.g);
  std::vector<Vector6d> drift;
  Eigen::VectorXcd alpha;
  const Eigen::Vector3d d(0.3, -0.2, -0.4);
  for (const Eigen::Vector3d& c : {Eigen::Vector3d::Zero().eval(), d}) {
    SolverOptions o;
    o.hull_flow = true;
    o.lid = LidMode::off;
    o.rotation_centre = c;
    auto r = solve(mesh, std::vector<double>{omega}, std::vector<double>{0.6}, deep, o);
    add_raos(r, mesh, floating_hemisphere(mesh));
    drift.push_back(r.frequencies[0].drift_force_near_field.row(0).transpose());
    alpha = r.frequencies[0].raos.row(0).tail<3>().transpose();
  }
  EXPECT_LT((drift[0].head<2>() - drift[1].head<2>()).norm(), 1e-12 * drift[0].head<2>().norm()) << (drift[0] - drift[1]).transpose();
  const Complex alpha_d = alpha(0) * d(0) + alpha(1) * d(1) + alpha(2) * d(2);
  const double delta_z = 0.5 * (mean(alpha(2), alpha_d) - d(2) * (mean(alpha(0), alpha(0)) + mean(alpha(1), alpha(1)) + mean(alpha(2), alpha(2))));
  const double shift = -deep.rho * deep.g * mesh.hydrostatics().waterplane_area * delta_z;
  EXPECT_GT(std::abs(shift), 0.02 * std::abs(drift[0](0)));
  EXPECT_TRUE(near_relative(drift[0](2) - drift[1](2), shift, 1e-9)) << drift[0](2) - drift[1](2) << " vs " << shift;
}

TEST(NearFieldDrift, NeedsTheHullFlow) {
  const auto mesh = mesh_hemisphere(1.0, 4, 16);
  const auto r = solve(mesh, std::vector<double>{2.0}, std::vector<double>{0.0}, deep);
  EXPECT_EQ(r.frequencies[0].drift_force_near_field_fixed.size(), 0);
  try {
    near_field_drift(mesh, r.frequencies[0], 0, nullptr, deep, Eigen::Vector3d::Zero());
    FAIL() << "no hull flow accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("hull_flow"), std::string::npos) << e.what();
  }
  EXPECT_EQ(waterline_segments(mesh).size(), 16u);
}

}  // namespace test_near_field_drift
}  // namespace nami::bem
