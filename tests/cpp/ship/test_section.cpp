// Frank's close-fit section solver against independent solutions: Ursell's (1949) multipoles for the semicircle
// (heave and sway), the closed-form infinite-frequency heave added mass of Lewis forms, nami's region matching for a
// rectangle (deep water approximated by a large depth) including its irregular frequency; identities (Haskind,
// damping from the exciting force); invalid input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "nami/core/error.hpp"
#include "nami/hydro/rectangle.hpp"
#include "nami/ship/section.hpp"
#include "nami/ship/ursell_multipole.hpp"
#include "nami_testing.hpp"
#include "rectangle_comparison.hpp"

namespace test_section {

using namespace nami::ship;
using nami::testing::near_relative;
constexpr double pi = std::numbers::pi;
const nami::Environment deep{9.81, 1025.0, nami::infinite_depth};

void expect_semicircle_matches_ursell(std::initializer_list<double> ka_values) {
  const double a = 2.0;
  SectionOptions options;
  options.min_panels = 64;
  const SectionSolver solver(semicircle_offsets(a, 64), deep, options);
  const double mass = deep.rho * pi * a * a / 2.0;
  for (double Ka : ka_values) {
    const double omega = std::sqrt(Ka * deep.g / a);
    const auto u = ursell_semicircle(a, omega, deep, 20);
    const auto r = solver.solve(omega);
    // The criterion: 0.5 %. Observed at 64 panels on a 64-sided polygon: below 0.1 % (docs/verification.md).
    EXPECT_TRUE(near_relative(r.added_mass[heave][heave], u.heave_added_mass, 5e-3)) << "Ka " << Ka;
    EXPECT_TRUE(near_relative(r.radiation_damping[heave][heave], u.heave_damping, 5e-3)) << "Ka " << Ka;
    EXPECT_TRUE(near_relative(r.added_mass[sway][sway], u.sway_added_mass, 5e-3)) << "Ka " << Ka;
    EXPECT_TRUE(near_relative(r.radiation_damping[sway][sway], u.sway_damping, 5e-3)) << "Ka " << Ka;
    // Roll about the centre moves no water on a circle: A44 = B44 = 0 (to the polygon's rounding).
    EXPECT_LT(std::abs(r.added_mass[roll][roll]), 1e-3 * mass * a * a) << "Ka " << Ka;
  }
}

TEST(Section, SemicircleMatchesUrsellAtLowFrequency) {
#ifdef NAMI_SANITIZE_BUILD
  expect_semicircle_matches_ursell({0.05});
#else
  expect_semicircle_matches_ursell({0.05, 0.5});
#endif
}

TEST(Section, SemicircleMatchesUrsellAtKa1) { expect_semicircle_matches_ursell({1.0}); }

TEST(Section, SemicircleMatchesUrsellAtHighFrequency) {
#ifdef NAMI_SANITIZE_BUILD
  expect_semicircle_matches_ursell({3.0});
#else
  expect_semicircle_matches_ursell({2.0, 3.0});
#endif
}

TEST(Section, UrsellReferenceKnownValue) {
  // Ursell (1949) / Vugts (1968) heave of the semicircle: A33 / (rho pi a^2 / 2) = 0.605 and
  // B33 / (rho pi a^2 omega / 2) = 0.396 at Ka = 1 (as plotted for the circular cylinder by Vugts 1968, read to 2 digits).
  const double a = 1.0, omega = std::sqrt(deep.g / a);
  const auto u = ursell_semicircle(a, omega, deep, 20);
  const double m = deep.rho * pi * a * a / 2.0;
  EXPECT_NEAR(u.heave_added_mass / m, 0.605, 0.005);
  EXPECT_NEAR(u.heave_damping / (m * omega), 0.396, 0.005);
}

TEST(Section, HaskindEqualsDirectAndDampingFollowsTheExcitingForce) {
  const SectionSolver solver(semicircle_offsets(1.0, 48), deep, {});
  for (double omega : {1.0, 3.0, 5.0}) {
    const auto r = solver.solve(omega);
    for (int w = 0; w < 2; ++w)
      for (int i = 0; i < 2; ++i)  // sway and heave (the roll force of a circle about its centre is 0)
        // two discretisations of one integral (pressure vs far-field reciprocity), both O(N^-2): 1e-3 at 96 panels
        EXPECT_LT(std::abs(r.excitation[w][i] - r.haskind_excitation[w][i]), 1e-3 * std::abs(r.haskind_excitation[w][i])) << omega;
    // 2-D energy relation (Newman 1962): B_jj = omega / (2 rho g^2) sum over both directions |X_j|^2
    for (int j = 0; j < 2; ++j) {
      const double flux = omega / (2.0 * deep.rho * deep.g * deep.g) * (std::norm(r.haskind_excitation[0][j]) + std::norm(r.haskind_excitation[1][j]));
      EXPECT_TRUE(near_relative(r.radiation_damping[j][j], flux, 2e-3)) << omega << " dof " << j;
    }
    // symmetry: heave forces equal for waves from either side, sway opposite
    EXPECT_LT(std::abs(r.excitation[0][heave] - r.excitation[1][heave]), 1e-9 * std::abs(r.excitation[0][heave]));
    EXPECT_LT(std::abs(r.excitation[0][sway] + r.excitation[1][sway]), 1e-9 * std::abs(r.excitation[0][sway]));
  }
}

TEST(Section, LewisFormsInfiniteFrequencyHeaveAddedMass) {
  // Closed form (pi/2) rho a^2 [(1 + a1)^2 + 3 a3^2] against the panel method with phi = 0 on z = 0.
  for (auto [H, sigma] : {std::pair{1.0, 0.785398}, std::pair{1.5, 0.9}, std::pair{2.5, 0.7}, std::pair{0.6, 0.85}}) {
    const double T = 4.0, B = 2.0 * H * T;
    const auto form = lewis_form(B, T, sigma);
    const auto offsets = lewis_offsets(form, 96);
    EXPECT_TRUE(near_relative(offsets.half_beam(), B / 2.0, 1e-12));
    EXPECT_TRUE(near_relative(offsets.draft(), T, 1e-12));
    EXPECT_TRUE(near_relative(offsets.area() / (B * T), sigma, 5e-4)) << "polygon of 96 sides";
    SectionOptions options;
    options.min_panels = 96;
    const SectionSolver solver(offsets, deep, options);
    EXPECT_TRUE(near_relative(solver.infinite_frequency_added_mass()[heave][heave], lewis_heave_added_mass_infinite(form, deep.rho), 5e-3))
        << H << " " << sigma;
  }
}

TEST(Section, LewisFormsOutsideTheirRangeAreRejected) {
  EXPECT_THROW(lewis_form(10.0, 5.0, 0.2), nami::InvalidArgument);   // far too fine: looped contour
  EXPECT_THROW(lewis_form(15.0, 5.0, 0.95), nami::InvalidArgument);  // hollow bottom: the keel is not the deepest point
  EXPECT_THROW(lewis_form(10.0, 5.0, 1.3), nami::InvalidArgument);   // fuller than a rectangle
  EXPECT_THROW(lewis_form(10.0, 5.0, std::nan("")), nami::InvalidArgument);
  EXPECT_NO_THROW(lewis_form(10.0, 5.0, 0.8));
}

// nami's region matching needs a finite depth. Its heave results approach deep water only algebraically in d/h
// (observed: differences shrink 4.2-4.3 times per doubling of h, i.e. as (d/h)^2, while e^{-2kh} is < 1e-17 here),
// so the reference is extrapolated from h = 80 d and 160 d (Richardson, p = 2; remaining error < 1e-4).
nami::hydro::FrequencyResult deep_water_rectangle(double b, double d, double omega) {
  nami::hydro::SolverOptions ro;
  ro.modes = 24;            // 6 digits here
  ro.exterior_terms = 800;  // as the automatic choice to 5 digits, 2-4 times faster
  const auto at = [&](double h) { return nami::hydro::RectangleSolver({b, d}, nami::Environment{deep.g, deep.rho, h}, ro).solve(omega); };
  const auto r1 = at(80.0 * d), r2 = at(160.0 * d);
  auto out = r2;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      out.added_mass[i][j] = r2.added_mass[i][j] + (r2.added_mass[i][j] - r1.added_mass[i][j]) / 3.0;
      out.radiation_damping[i][j] = r2.radiation_damping[i][j] + (r2.radiation_damping[i][j] - r1.radiation_damping[i][j]) / 3.0;
    }
    out.excitation[0][i] = r2.excitation[0][i] + (r2.excitation[0][i] - r1.excitation[0][i]) / 3.0;
  }
  return out;
}

struct RectangleCase {
  double b, d, kb;
};

void expect_rectangle_matches_region_matching(const RectangleCase& c, bool remove_irregular, double tolerance) {
  const double K = c.kb / c.b, omega = std::sqrt(K * deep.g);
  const auto ref = deep_water_rectangle(c.b, c.d, omega);
  SectionOptions options;
  options.min_panels = 72;
  options.remove_irregular_frequencies = remove_irregular;
  const auto r = SectionSolver(rectangle_offsets(c.b, c.d, 1, 1), deep, options).solve(omega);
  rectangle_comparison::expect_section_near_rectangle(r, ref, omega, c.b, tolerance, " kb " + std::to_string(c.kb));
}

TEST(Section, RectangleMatchesRegionMatching) {
#ifdef NAMI_SANITIZE_BUILD
  expect_rectangle_matches_region_matching({1.0, 0.5, 1.0}, true, 5e-3);
#else
  for (double kb : {0.5, 1.0, 2.0}) expect_rectangle_matches_region_matching({1.0, 0.5, kb}, true, 5e-3);
#endif
}

TEST(Section, IrregularFrequencyIsRemoved) {
  // The interior Dirichlet eigenvalue of the rectangle |y| < b, -d < z < 0 with dphi/dz = K phi on the lid:
  // phi = cos(pi y / 2b) sinh(k (z + d)), k = pi / 2b, so K = k coth(k d): K b = 2.3953 for d/b = 0.5 (symmetric: heave).
  const double kb = 0.5 * pi / std::tanh(0.25 * pi);
  expect_rectangle_matches_region_matching({1.0, 0.5, kb}, true, 5e-3);
  // Without the extended boundary condition the same case is wrong there (the reason for the interior points).
  const double K = kb, omega = std::sqrt(K * deep.g);
  SectionOptions bare;
  bare.min_panels = 72;
  bare.remove_irregular_frequencies = false;
  SectionOptions fixed = bare;
  fixed.remove_irregular_frequencies = true;
  const auto off = rectangle_offsets(1.0, 0.5, 1, 1);
  const auto a = SectionSolver(off, deep, bare).solve(omega), b = SectionSolver(off, deep, fixed).solve(omega);
  EXPECT_GT(std::abs(a.added_mass[heave][heave] / b.added_mass[heave][heave] - 1.0), 0.02);
}

TEST(Section, HeaveRadiationIsTheWholeSolvesHeave) {
  // heave_radiation() solves the symmetric heave problem on the starboard half (half the unknowns; the least-squares
  // rows of the interior points halved with them): its A33 and B33 equal solve()'s to rounding, with and without the
  // interior points (QR and LU), at low frequency by the series in K (K zeta_max <= 4; here zeta_max = sqrt(2^2 + 1^2)
  // for the rectangle of half beam 1 m and draft 0.5 m, so K <= 1.79 rad/m) and above it by the Green function (the
  // irregular frequency K b = 2.3953 of IrregularFrequencyIsRemoved among the points). The series against the Green
  // function at every point pair (low_frequency_series = false) to 1e-12.
  const auto off = rectangle_offsets(1.0, 0.5, 6, 4);
#ifdef NAMI_SANITIZE_BUILD
  const std::vector<bool> variants{true};
#else
  const std::vector<bool> variants{true, false};
#endif
  for (const bool interior : variants) {
    SectionOptions o;
    o.min_panels = 24;
    o.remove_irregular_frequencies = interior;
    SectionOptions direct = o;
    direct.low_frequency_series = false;
    const SectionSolver solver(off, deep, o), reference(off, deep, direct);
    for (const double K : {1e-4, 0.03, 0.4, 1.2, 1.78, 1.8, 0.5 * pi / std::tanh(0.25 * pi), 9.0, 60.0}) {
      if (!interior && K > 2.0 && K < 2.5) continue;  // the irregular frequency itself, without its remedy
      const double omega = std::sqrt(K * deep.g);
      const auto whole = solver.solve(omega);
      const auto h = solver.heave_radiation(omega), g = reference.heave_radiation(omega);
      const double a = whole.added_mass[heave][heave], b = whole.radiation_damping[heave][heave];
      const double scale = std::abs(a) + std::abs(b) / omega;  // B33 vanishes as K -> 0 relative to omega A33
      EXPECT_LT(std::abs(h.added_mass - a), 1e-10 * scale) << "K " << K << " interior " << interior;
      EXPECT_LT(std::abs(h.radiation_damping - b) / omega, 1e-10 * scale) << "K " << K << " interior " << interior;
      EXPECT_LT(std::abs(g.added_mass - a), 1e-10 * scale) << "K " << K << " interior " << interior;
      EXPECT_LT(std::abs(h.added_mass - g.added_mass), 1e-12 * scale) << "K " << K << " interior " << interior;
      EXPECT_LT(std::abs(h.radiation_damping - g.radiation_damping) / omega, 1e-12 * scale) << "K " << K << " interior " << interior;
    }
  }
  EXPECT_THROW((void)SectionSolver(off, deep).heave_radiation(0.0), nami::InvalidArgument);
  EXPECT_THROW((void)SectionSolver(off, deep).heave_radiation(std::nan("")), nami::InvalidArgument);
}

TEST(Section, InvalidInput) {
  const auto off = semicircle_offsets(1.0, 8);
  EXPECT_THROW(SectionSolver(off, nami::Environment{9.81, 1025.0, 0.5}), nami::InvalidArgument);  // the keel below the sea bed
  EXPECT_THROW(SectionSolver(off, nami::Environment{std::nan(""), 1025.0, nami::infinite_depth}), nami::InvalidArgument);
  const SectionSolver solver(off, deep);
  EXPECT_THROW((void)solver.solve(std::nan("")), nami::InvalidArgument);
  EXPECT_THROW((void)solver.solve(-1.0), nami::InvalidArgument);
  SectionOffsets bad = off;
  bad.y[0] = 0.1;  // keel off the centre plane
  EXPECT_THROW(SectionSolver(bad, deep), nami::InvalidArgument);
  bad = off;
  bad.z.back() = -0.1;  // no waterline point
  EXPECT_THROW(SectionSolver(bad, deep), nami::InvalidArgument);
  bad = off;
  bad.z[3] = 0.2;  // above the water
  EXPECT_THROW(SectionSolver(bad, deep), nami::InvalidArgument);
  bad = off;
  bad.y[2] = std::nan("");
  EXPECT_THROW(SectionSolver(bad, deep), nami::InvalidArgument);
  SectionOptions options;
  options.min_panels = 2;
  EXPECT_THROW(SectionSolver(off, deep, options), nami::InvalidArgument);
  EXPECT_THROW(ursell_semicircle(1.0, 1.0, nami::Environment{9.81, 1025.0, 10.0}), nami::InvalidArgument);
}

}  // namespace test_section
