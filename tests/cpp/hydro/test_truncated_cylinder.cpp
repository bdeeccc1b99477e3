// Truncated vertical cylinder by eigenfunction matching: physical identities (reciprocity, radiated energy
// flux, Haskind), convergence in the number of modes, the hydrostatic low-frequency limit, invalid input.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "nami/core/error.hpp"
#include "nami/hydro/truncated_cylinder.hpp"
#include "nami/waves/dispersion.hpp"

namespace test_truncated_cylinder {

using namespace nami::hydro;
constexpr double pi = std::numbers::pi, g = 9.81, rho = 1025.0;

struct Case {
  double a, T, h, omega;
};
// Deep and shallow gaps, slender and squat cylinders, k0 h from ~0.3 to ~8.
const std::vector<Case> cases = {{1.0, 0.5, 2.0, 2.0}, {1.0, 1.0, 4.0, 1.0}, {2.0, 0.5, 1.5, 0.8},
                                 {0.5, 2.0, 3.0, 5.0}, {10.0, 5.0, 40.0, 0.6}};

CylinderResult solve(const Case& c, int modes = 20, double zr = 0.0, CylinderMatching method = CylinderMatching::classical,
                     int edge_functions = 8) {
  CylinderSolverOptions options;
  options.modes = modes;
  options.method = method;
  options.edge_functions = edge_functions;
  TruncatedCylinderSolver solver(TruncatedCylinder{c.a, c.T, zr}, nami::Environment{g, rho, c.h}, options);
  return solver.solve(c.omega);
}

double scale(const Matrix3& m) {
  double s = 0;
  for (const auto& row : m)
    for (double v : row) s = std::max(s, std::abs(v));
  return s;
}

// Reciprocity (Newman 1977, Marine Hydrodynamics 6.18): A_15 = A_51, B_15 = B_51 for any reference point.
// The coupling is computed from two different load cases (the surge side integral of the pitch potential,
// the pitch side-plus-bottom integral of the surge potential). With N gap modes the two agree only as N
// grows (the pitch moment mixes the exterior series on the side with the interior one on the bottom, each
// truncated); measured: relative difference 6e-3 at N = 10, 1.7e-4 at N = 40, 4.5e-6 at N = 160.
TEST(TruncatedCylinder, AddedMassAndDampingAreSymmetric) {
#ifdef NAMI_SANITIZE_BUILD
  const std::vector<double> reference_fractions = {-0.3};  // one reference point in the slow build
#else
  const std::vector<double> reference_fractions = {0.0, -0.3, 1.0};  // z_r = f T ... and z_r = 0.5 m
#endif
  for (const auto& c : cases) {
    for (double f : reference_fractions) {
      const double zr = f == 1.0 ? 0.5 : f * c.T;
      const auto r10 = solve(c, 10, zr), r40 = solve(c, 40, zr);
      const double e10 = std::abs(r10.added_mass[surge][pitch] - r10.added_mass[pitch][surge]);
      const double e40 = std::abs(r40.added_mass[surge][pitch] - r40.added_mass[pitch][surge]);
      EXPECT_LT(e40, 1e-3 * scale(r40.added_mass)) << c.a << " " << zr;
      EXPECT_LT(e40, 0.25 * e10 + 1e-12 * scale(r40.added_mass)) << c.a << " " << zr;
      EXPECT_LT(std::abs(r40.radiation_damping[surge][pitch] - r40.radiation_damping[pitch][surge]),
                1e-3 * scale(r40.radiation_damping));
      EXPECT_EQ(r40.added_mass[surge][heave], 0.0);  // heave (m = 0) does not couple with m = 1
    }
  }
}

// Damping equals the radiated energy flux: with the far field phi ~ A_0 Z_0 H_m(k0 r)/H_m(k0 a) cos(m theta),
// the mean power through a large cylinder gives B = 2 omega rho N_0 |A_0|^2 theta_m / (pi |H_m(k0 a)|^2),
// theta_0 = 2 pi, theta_1 = pi, N_0 = int_{-h}^0 Z_0^2 dz (theory note, section 5). Heave and surge hold
// to rounding for any N; pitch (side and bottom moments from different series) converges with N.
TEST(TruncatedCylinder, DampingEqualsRadiatedEnergyFlux) {
  for (const auto& c : cases) {
    const auto r = solve(c, 12);
    const double k = r.wavenumber, h = c.h;
    const double N0 = (h / 2 + std::sinh(2 * k * h) / (4 * k)) / std::pow(std::cosh(k * h), 2);
    auto H = [&](int m) { return std::norm(std::complex<double>(std::cyl_bessel_j(m, k * c.a), std::cyl_neumann(m, k * c.a))); };
    const double B33 = 2 * c.omega * rho * N0 * std::norm(r.radiated_amplitude[heave]) * 2 * pi / (pi * H(0));
    const double B11 = 2 * c.omega * rho * N0 * std::norm(r.radiated_amplitude[surge]) * pi / (pi * H(1));
    EXPECT_NEAR(r.radiation_damping[heave][heave], B33, 1e-9 * B33) << c.a << " " << c.omega;
    EXPECT_NEAR(r.radiation_damping[surge][surge], B11, 1e-9 * B11);
    const auto r40 = solve(c, 40);
    const double B55 = 2 * c.omega * rho * N0 * std::norm(r40.radiated_amplitude[pitch]) * pi / (pi * H(1));
    EXPECT_NEAR(r40.radiation_damping[pitch][pitch], B55, 2e-3 * B55);
  }
}

// Haskind relation in finite depth (Newman 1962, J. Ship Res. 6; Newman 1977 eq. 6.172 with the group
// velocity): B_jj = k0 / (8 pi rho g C_g) int_0^{2pi} |X_j(beta)|^2 d beta. For the axisymmetric body
// X_3 does not depend on beta, X_1 and X_5 go as cos(beta): B_33 = k0 |X_3|^2 / (4 rho g C_g),
// B_11 = k0 |X_1|^2 / (8 rho g C_g), likewise B_55. The exciting forces come from the diffraction
// solution (pressure integration), independent of the radiation solutions. Pitch converges with N (see
// the reciprocity test); heave and surge hold to rounding.
TEST(TruncatedCylinder, HaskindRelatesDampingToExcitingForce) {
  for (const auto& c : cases) {
    const auto r = solve(c, 16);
    const double k = r.wavenumber, Cg = nami::waves::group_velocity(c.omega, c.h, g);
    const double f = k / (8 * rho * g * Cg);
    EXPECT_NEAR(r.radiation_damping[heave][heave], 2 * f * std::norm(r.excitation[heave]),
                1e-9 * r.radiation_damping[heave][heave]) << c.a << " " << c.omega;
    EXPECT_NEAR(r.radiation_damping[surge][surge], f * std::norm(r.excitation[surge]), 1e-9 * r.radiation_damping[surge][surge]);
    const auto r40 = solve(c, 40);
    EXPECT_NEAR(r40.radiation_damping[pitch][pitch], f * std::norm(r40.excitation[pitch]), 2e-3 * r40.radiation_damping[pitch][pitch]);
  }
}

// As omega -> 0 the heave exciting force tends to the hydrostatic rho g pi a^2 per unit amplitude (the
// wave is a slow change of the water level) and the Froude-Krylov part to the same.
TEST(TruncatedCylinder, HeaveExcitingForceTendsToHydrostaticAtLowFrequency) {
  const Case c{1.0, 0.5, 2.0, 0.01};
  const auto r = solve(c, 20);
  const double hydrostatic = rho * g * pi * c.a * c.a;
  EXPECT_NEAR(std::abs(r.excitation[heave]), hydrostatic, 2e-3 * hydrostatic);
  EXPECT_NEAR(std::abs(r.froude_krylov[heave]), hydrostatic, 1e-3 * hydrostatic);
}

// Convergence in the number of gap modes N (a = 1, T = 0.5, h = 2 m, omega = 2 rad/s): the change from
// N = 20 to 40 is below 1e-2 relative, from N = 40 to 80 below 3e-3 (the edge r = a, z = -T is singular,
// so the convergence is algebraic and not monotone; table in docs/verification.md).
TEST(TruncatedCylinder, CoefficientsConvergeInModes) {
  const Case c{1.0, 0.5, 2.0, 2.0};
  const auto r20 = solve(c, 20), r40 = solve(c, 40), r80 = solve(c, 80);
  for (int i = 0; i < 3; ++i) {
    const double a20 = r20.added_mass[i][i], a40 = r40.added_mass[i][i], a80 = r80.added_mass[i][i];
    EXPECT_LT(std::abs(a40 - a20), 1e-2 * std::abs(a80)) << i;
    EXPECT_LT(std::abs(a80 - a40), 3e-3 * std::abs(a80)) << i;
    const double b20 = r20.radiation_damping[i][i], b40 = r40.radiation_damping[i][i], b80 = r80.radiation_damping[i][i];
    EXPECT_LT(std::abs(b40 - b20), 1e-2 * std::abs(b80)) << i;
    EXPECT_LT(std::abs(b80 - b40), 3e-3 * std::abs(b80)) << i;
  }
}

TEST(TruncatedCylinder, RejectsBadInput) {
  const nami::Environment env{g, rho, 2.0};
  EXPECT_THROW(TruncatedCylinderSolver(TruncatedCylinder{0.0, 0.5, 0.0}, env), nami::InvalidArgument);
  EXPECT_THROW(TruncatedCylinderSolver(TruncatedCylinder{1.0, 2.0, 0.0}, env), nami::InvalidArgument);
  EXPECT_THROW(TruncatedCylinderSolver(TruncatedCylinder{1.0, NAN, 0.0}, env), nami::InvalidArgument);
  EXPECT_THROW(TruncatedCylinderSolver(TruncatedCylinder{1.0, 0.5, 0.0}, nami::Environment{g, rho, INFINITY}), nami::InvalidArgument);
  CylinderSolverOptions bad;
  bad.modes = 0;
  EXPECT_THROW(TruncatedCylinderSolver(TruncatedCylinder{1.0, 0.5, 0.0}, env, bad), nami::InvalidArgument);
  const TruncatedCylinderSolver ok(TruncatedCylinder{1.0, 0.5, 0.0}, env);
  EXPECT_THROW((void)ok.solve(0.0), nami::InvalidArgument);
  EXPECT_THROW((void)ok.solve(NAN), nami::InvalidArgument);
  try {
    TruncatedCylinderSolver(TruncatedCylinder{1.0, 2.5, 0.0}, env);
    FAIL();
  } catch (const nami::InvalidArgument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("draft"), std::string::npos) << what;
    EXPECT_NE(what.find("2.5"), std::string::npos) << what;
  }
}

// ---- The Galerkin matching in edge functions (theory note, section 6) ----
constexpr auto galerkin = CylinderMatching::galerkin;

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

// Reciprocity holds to rounding in the Galerkin matching: its matrix is complex symmetric and the body integrals
// of both couplings come from the same edge coefficients. A sign error in the pitch particular solution, its side
// velocity or its bottom integral breaks it (measured: 1e-13 relative; the classical matching 1.7e-4 at N = 40).
TEST(TruncatedCylinderGalerkin, AddedMassAndDampingAreSymmetricToRounding) {
  for (const auto& c : cases) {
    for (double zr : {0.0, -0.3 * c.T, 0.5}) {
      const auto r = solve(c, 20, zr, galerkin, 6);
      EXPECT_LT(std::abs(r.added_mass[surge][pitch] - r.added_mass[pitch][surge]), 1e-9 * scale(r.added_mass)) << c.a << " " << zr;
      EXPECT_LT(std::abs(r.radiation_damping[surge][pitch] - r.radiation_damping[pitch][surge]), 1e-9 * scale(r.radiation_damping));
    }
  }
}

// Far-field identities of the Galerkin solution for all three modes: damping = radiated energy flux (theory note
// sec. 5), Haskind's B_jj = k0 |X_j|^2 / (8 rho g C_g) (x 2 for heave), and Haskind's exciting force from the
// radiation potential alone: by Green's theorem on a cylinder r = R in the far field (the Wronskian of J_m, H_m),
// X_j = 2 omega rho theta_m N_0 c_m A_0^(j) / (pi H_m(k0 a)), c_0 = -i g/omega, c_1 = 2 i c_0 the incident wave's
// Bessel coefficients, against the exciting force from the pressure of the diffraction solution. Complex, so a
// flipped sign or phase fails. B_ij for i != j from the far field: 2 omega rho N_0 theta_1 Re(A_0^i conj A_0^j)/(pi |H_1|^2).
TEST(TruncatedCylinderGalerkin, FarFieldIdentitiesHoldForEveryMode) {
  for (const auto& c : cases) {
    const auto r = solve(c, 20, -0.2 * c.T, galerkin, 6);
    const double k = r.wavenumber, h = c.h, Cg = nami::waves::group_velocity(c.omega, c.h, g);
    const double N0 = (h / 2 + std::sinh(2 * k * h) / (4 * k)) / std::pow(std::cosh(k * h), 2);
    const std::complex<double> H0(std::cyl_bessel_j(0, k * c.a), std::cyl_neumann(0, k * c.a));
    const std::complex<double> H1(std::cyl_bessel_j(1, k * c.a), std::cyl_neumann(1, k * c.a));
    const std::complex<double> c0 = -std::complex<double>(0, 1) * g / c.omega, c1 = 2.0 * std::complex<double>(0, 1) * c0;
    const auto& A0 = r.radiated_amplitude;
    const double flux1 = 2 * c.omega * rho * N0 * pi / (pi * std::norm(H1));
    EXPECT_NEAR(r.radiation_damping[heave][heave], 2 * c.omega * rho * N0 * std::norm(A0[heave]) * 2 * pi / (pi * std::norm(H0)),
                1e-9 * r.radiation_damping[heave][heave]) << c.a;
    EXPECT_NEAR(r.radiation_damping[surge][surge], flux1 * std::norm(A0[surge]), 1e-9 * r.radiation_damping[surge][surge]);
    EXPECT_NEAR(r.radiation_damping[pitch][pitch], flux1 * std::norm(A0[pitch]), 1e-6 * r.radiation_damping[pitch][pitch]);
    EXPECT_NEAR(r.radiation_damping[surge][pitch], flux1 * (A0[surge] * std::conj(A0[pitch])).real(), 1e-6 * scale(r.radiation_damping));
    const double f = k / (8 * rho * g * Cg);
    EXPECT_NEAR(r.radiation_damping[heave][heave], 2 * f * std::norm(r.excitation[heave]), 1e-9 * r.radiation_damping[heave][heave]);
    EXPECT_NEAR(r.radiation_damping[surge][surge], f * std::norm(r.excitation[surge]), 1e-9 * r.radiation_damping[surge][surge]);
    EXPECT_NEAR(r.radiation_damping[pitch][pitch], f * std::norm(r.excitation[pitch]), 1e-6 * r.radiation_damping[pitch][pitch]);
    const std::complex<double> X3 = 2 * c.omega * rho * 2 * pi * N0 * c0 * A0[heave] / (pi * H0);
    const std::complex<double> X1 = 2 * c.omega * rho * pi * N0 * c1 * A0[surge] / (pi * H1);
    const std::complex<double> X5 = 2 * c.omega * rho * pi * N0 * c1 * A0[pitch] / (pi * H1);
    EXPECT_LT(std::abs(r.excitation[heave] - X3), 1e-9 * std::abs(X3)) << c.a << " " << r.excitation[heave] << " " << X3;
    EXPECT_LT(std::abs(r.excitation[surge] - X1), 1e-9 * std::abs(X1)) << r.excitation[surge] << " " << X1;
    EXPECT_LT(std::abs(r.excitation[pitch] - X5), 1e-6 * std::abs(X5)) << r.excitation[pitch] << " " << X5;
  }
}

// Convergence: the Galerkin solution converges monotonically and fast in the series terms N (measured order ~3:
// A15 changes 1.8e-3, 2.5e-4, 2.8e-5 from N = 40 to 80, 80 to 160, 160 to 320 at a = 1, T = 0.5, h = 2, omega = 2)
// and in the edge functions P; and two independent formulations, the classical matching at N = 160 and the
// Galerkin at N = 40, P = 8, agree on every coefficient within 3e-4 relative to the largest of its kind (the
// classical one's own error there, docs/verification.md "Issue 10 (cylref)").
TEST(TruncatedCylinderGalerkin, ConvergesAndAgreesWithTheClassicalMatching) {
  const Case c{1.0, 0.5, 2.0, 2.0};
  const auto g20 = solve(c, 20, 0.0, galerkin), g40 = solve(c, 40, 0.0, galerkin), g80 = solve(c, 80, 0.0, galerkin);
  const auto p4 = solve(c, 80, 0.0, galerkin, 4);
#ifdef NAMI_SANITIZE_BUILD
  const auto classical = solve(c, 80);
  const double agreement = 1.5e-3;
#else
  const auto classical = solve(c, 160);
  const double agreement = 3e-4;
#endif
  const double sa = scale(g80.added_mass), sb = scale(g80.radiation_damping);
  for (auto [i, j] : {std::pair{surge, surge}, std::pair{heave, heave}, std::pair{pitch, pitch}, std::pair{surge, pitch}}) {
    const double a20 = g20.added_mass[i][j], a40 = g40.added_mass[i][j], a80 = g80.added_mass[i][j];
    EXPECT_LT(std::abs(a80 - a40), 0.4 * std::abs(a40 - a20) + 1e-12 * sa) << i << j;  // measured 0.27-0.30
    EXPECT_LT(std::abs(a80 - a40), 2e-4 * std::abs(a80)) << i << j;
    EXPECT_LT(std::abs(a80 - p4.added_mass[i][j]), 3e-3 * std::abs(a80)) << i << j;  // P = 4 already within 0.3 %
    const double b40 = g40.radiation_damping[i][j], b80 = g80.radiation_damping[i][j];
    EXPECT_LT(std::abs(b80 - b40), 2e-4 * std::abs(b80)) << i << j;
    EXPECT_LT(std::abs(a80 - classical.added_mass[i][j]), agreement * (i == j ? std::abs(a80) : sa)) << i << j;
    EXPECT_LT(std::abs(b80 - classical.radiation_damping[i][j]), agreement * (i == j ? std::abs(b80) : sb)) << i << j;
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(g80.excitation[i] - g40.excitation[i]), 2e-4 * std::abs(g80.excitation[i])) << i;
    EXPECT_LT(std::abs(g80.excitation[i] - classical.excitation[i]), agreement * std::abs(g80.excitation[i])) << i;
  }
}

// Low frequency: |X_3| -> rho g pi a^2 (hydrostatic); with it Haskind's B_33 = k0 |X_3|^2/(4 rho g C_g) and the
// long-wave k0 = omega/sqrt(g h), C_g = sqrt(g h) give B_33 -> omega rho pi^2 a^4 / (4 h); the surge exciting
// force tends to the Froude-Krylov force of a long wave, rho g pi a^2 T k0 per unit amplitude on the side (the
// horizontal pressure gradient rho g k0 over the displaced volume, slender-body limit as k0 a -> 0) times
// (1 + the long-wave added-mass coefficient A11 / (rho pi a^2 T)) (Morison's inertia term, G.I. Taylor 1928).
TEST(TruncatedCylinderGalerkin, LowFrequencyLimits) {
  const Case c{1.0, 0.5, 2.0, 0.01};
  const auto r = solve(c, 20, 0.0, galerkin);
  const double hydrostatic = rho * g * pi * c.a * c.a;
  EXPECT_NEAR(std::abs(r.excitation[heave]), hydrostatic, 1e-4 * hydrostatic);
  const double B33 = c.omega * rho * pi * pi * std::pow(c.a, 4) / (4.0 * c.h);
  EXPECT_NEAR(r.radiation_damping[heave][heave], B33, 1e-3 * B33);
  const double volume = pi * c.a * c.a * c.T, k = r.wavenumber;
  const double morison = rho * g * k * volume * (1.0 + r.added_mass[surge][surge] / (rho * volume));
  EXPECT_NEAR(std::abs(r.excitation[surge]), morison, 1e-3 * morison) << std::abs(r.excitation[surge]) << " " << morison;
}

// A slender cylinder over a deep gap (a = 0.1, T = 0.5, h = 20 m): the remainders need lambda_n a >> 1, so the Galerkin
// series run to 4 c / a = 780 terms whatever `modes` says (with only 40 terms A11 was 3 % off); against 2000 terms.
TEST(TruncatedCylinderGalerkin, SlenderCylinderSeriesAreLongEnough) {
  const Case c{0.1, 0.5, 20.0, 1.0};
  const auto r = solve(c, 40, 0.0, galerkin), fine = solve(c, 2000, 0.0, galerkin);
  EXPECT_EQ(r.modes, 780);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.added_mass[i][i], fine.added_mass[i][i], 1e-4 * fine.added_mass[i][i]) << i;
    EXPECT_NEAR(r.radiation_damping[i][i], fine.radiation_damping[i][i], 1e-4 * fine.radiation_damping[i][i]) << i;
  }
}

TEST(TruncatedCylinderGalerkin, RejectsBadOptions) {
  const nami::Environment env{g, rho, 2.0};
  CylinderSolverOptions bad;
  bad.edge_functions = 0;
  EXPECT_THROW(TruncatedCylinderSolver(TruncatedCylinder{1.0, 0.5, 0.0}, env, bad), nami::InvalidArgument);
  bad.edge_functions = 17;
  EXPECT_THROW(TruncatedCylinderSolver(TruncatedCylinder{1.0, 0.5, 0.0}, env, bad), nami::InvalidArgument);
  bad = {};
  bad.modes = 4001;
  EXPECT_THROW(TruncatedCylinderSolver(TruncatedCylinder{1.0, 0.5, 0.0}, env, bad), nami::InvalidArgument);
  bad.method = CylinderMatching::classical;
  bad.modes = 401;
  EXPECT_THROW(TruncatedCylinderSolver(TruncatedCylinder{1.0, 0.5, 0.0}, env, bad), nami::InvalidArgument);
  EXPECT_EQ(cylinder_matching_from_string("classical"), CylinderMatching::classical);
  EXPECT_EQ(to_string(cylinder_matching_from_string("galerkin")), "galerkin");
  EXPECT_THROW((void)cylinder_matching_from_string("edge"), nami::InvalidArgument);
}

}  // namespace test_truncated_cylinder
