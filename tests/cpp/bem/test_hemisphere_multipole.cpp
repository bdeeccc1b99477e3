// The floating hemisphere by multipoles (include/nami/bem/hemisphere_multipole.hpp) against its closed-form
// limits, the Legendre series of the two limits that have no closed form, the Haskind-Newman energy identity,
// its own convergence in the number of multipoles, and Hulme's (1982) Tables 1 (heave) and 2 (surge) (tests/reference).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "nami/bem/hemisphere_multipole.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/error.hpp"
#include "nami_testing.hpp"

namespace nami::bem {
namespace test_hemisphere_multipole {

const double inf = std::numeric_limits<double>::infinity();
constexpr auto heave = HemisphereMode::heave;
constexpr auto surge = HemisphereMode::surge;
#ifdef NAMI_SANITIZE_BUILD
constexpr std::size_t row_stride = 5;  // the sanitizer build (5-10x slower) checks every 5th row of the tables
#else
constexpr std::size_t row_stride = 1;
#endif

// The two limits without a closed form by Galerkin projection on the whole sphere (the image extends the
// body condition to -|mu| in heave at K a = 0, sign(mu) sin(theta) in surge at K a = inf): each harmonic's
// coefficient from orthogonality, A / (rho V) = sum over l (docs/theory/hemisphere_multipole.md eq. 15).
double rigid_lid_heave_series(int l_max) {
  double sum = 0.25 * 2.0 * pi;  // l = 0: m_0 = 1/2
  for (int l = 2; l <= l_max; l += 2) {
    // m_l = int_0^1 mu P_l dmu = (-1)^{l/2+1} (l-2)! / (2^l (l/2-1)! (l/2+1)!) for even l >= 2 (from
    // Rodrigues' formula; 1/8 at l = 2, -1/48 at l = 4)
    const double log_m = std::lgamma(l - 1.0) - l * std::log(2.0) - std::lgamma(l / 2.0) - std::lgamma(l / 2.0 + 2.0);
    const double m = ((l / 2) % 2 == 1 ? 1.0 : -1.0) * std::exp(log_m);
    sum += 2.0 * pi * (2.0 * l + 1.0) * m * m / (l + 1.0);
  }
  return sum / (2.0 * pi / 3.0);
}

TEST(HemisphereMultipole, HeaveAtInfiniteFrequencyIsHalfTheDisplacedMass) {
  // phi = 0 on z = 0: the odd image makes a whole sphere in translation, A = rho (4/3 pi a^3) / 2 / 2 (Lamb 1932 s. 92)
  const auto r = hemisphere_multipole(inf, heave, 8);
  EXPECT_NEAR(r.added_mass, 0.5, 1e-12);
  EXPECT_EQ(r.damping, 0.0);
  EXPECT_LT(r.residual, 1e-12);
}

TEST(HemisphereMultipole, SurgeAtZeroFrequencyIsHalfTheDisplacedMass) {
  // dphi/dz = 0 on z = 0: the even image makes a whole sphere in translation
  const auto r = hemisphere_multipole(0.0, surge, 8);
  EXPECT_NEAR(r.added_mass, 0.5, 1e-12);
  EXPECT_EQ(r.damping, 0.0);
  EXPECT_LT(r.residual, 1e-12);
}

TEST(HemisphereMultipole, HeaveAtZeroFrequencyMatchesTheRigidLidSeries) {
  // The series converges fast (the terms fall as l^-5): 6 digits by l = 100 (eq. 15)
  const double series = rigid_lid_heave_series(2000);
  EXPECT_NEAR(series, 0.830951, 1e-6);  // the value in the note, from scipy's Legendre functions and a Gauss rule
  const auto r = hemisphere_multipole(0.0, heave, 40);
  EXPECT_NEAR(r.added_mass, series, 2e-6);
  // and the finite-frequency solution tends to it (slowly: A(K) - A(0) ~ K a ln K a)
  const double a3 = hemisphere_multipole(1e-3, heave).added_mass, a4 = hemisphere_multipole(1e-4, heave).added_mass;
  EXPECT_LT(std::abs(a4 - series), 0.25 * std::abs(a3 - series));
  EXPECT_LT(std::abs(a4 - series), 1e-3);
}

TEST(HemisphereMultipole, SurgeAtInfiniteFrequencyMatchesTheLastEntryOfTable2) {
  // The odd-image series converges slowly in the solver's fit too (the body condition jumps at mu = 0 on
  // the doubled body): 0.27324 from the projection to l = 2000 (docs/theory/hemisphere_multipole.md)
  const auto r = hemisphere_multipole(inf, surge, 100);
  EXPECT_NEAR(r.added_mass, 0.2732, 5e-5);
  EXPECT_EQ(r.damping, 0.0);
  // the finite-frequency solution approaches it from below as K a grows
  const double a10 = hemisphere_multipole(10.0, surge).added_mass, a20 = hemisphere_multipole(20.0, surge).added_mass;
  EXPECT_LT(a10, a20);
  EXPECT_LT(a20, r.added_mass);
}

TEST(HemisphereMultipole, DampingVanishesAtBothEnds) {
  // no waves in either limit; the rates: heave B ~ K a, surge B ~ (K a)^3 as K a -> 0; both ~ e^{-...} fall
  // at large K a (Hulme 1982 sec. 4)
  const auto h0 = hemisphere_multipole(1e-3, heave), h1 = hemisphere_multipole(1e-2, heave);
  EXPECT_NEAR(h1.damping / h0.damping, 10.0, 0.3);  // 9.78: the next term is of relative order K a ln K a
  const auto s0 = hemisphere_multipole(1e-2, surge), s1 = hemisphere_multipole(2e-2, surge);
  EXPECT_NEAR(s1.damping / s0.damping, 8.0, 0.1);
  EXPECT_LT(hemisphere_multipole(20.0, heave).damping, 1e-4);
  EXPECT_LT(hemisphere_multipole(20.0, surge).damping, 1e-2);
}

TEST(HemisphereMultipole, HaskindNewmanEnergyIdentity) {
  // B from the pressure on the body equals B from the energy flux of the radiated wave (Newman 1977 eq. 6.167)
  for (double ka : {0.1, 0.5, 1.0, 2.0, 5.0}) {
    for (auto mode : {heave, surge}) {
      const auto r = hemisphere_multipole(ka, mode);
      EXPECT_NEAR(r.damping_far_field, r.damping, 2e-5 * std::max(r.damping, 0.1))
          << to_string(mode) << " ka = " << ka;
    }
  }
}

TEST(HemisphereMultipole, ConvergesInTheNumberOfMultipoles) {
  for (auto mode : {heave, surge}) {
    const auto a = hemisphere_multipole(1.0, mode, 8), b = hemisphere_multipole(1.0, mode, 16),
               c = hemisphere_multipole(1.0, mode, 32);
    EXPECT_LT(c.residual, b.residual);
    EXPECT_LT(b.residual, a.residual);
    EXPECT_LT(std::abs(c.added_mass - b.added_mass), std::abs(b.added_mass - a.added_mass));
    EXPECT_LT(std::abs(c.added_mass - b.added_mass), 2e-5);
    EXPECT_LT(std::abs(c.damping - b.damping), 2e-5);
  }
}

TEST(HemisphereMultipole, MatchesHulmeTable2Surge) {
  const auto rows = nami::testing::read_reference_csv("hulme1982_table2_surge.csv");
  ASSERT_EQ(rows.size(), 27u);
  std::size_t checked = 0, expected = 0;
  for (std::size_t i = 0; i < rows.size(); i += row_stride) {
    const auto& row = rows[i];
    const std::string ka_text = row.at("ka");
    const double ka = ka_text == "inf" ? inf : std::stod(ka_text);
    const auto r = hemisphere_multipole(ka, surge, std::isinf(ka) ? 100 : 32);
    // half a unit of the 4th decimal printed (0.001 in the transcription's first damping: half of its digit)
    const std::string note = row.at("note");
    expected += (note.rfind("suspect", 0) != 0 ? 1 : 0) + (row.at("damping").empty() ? 0 : 1);
    if (note.rfind("suspect", 0) != 0) {
      const double tolerance = note.rfind("last digit", 0) == 0 ? 1e-4 : 5e-5;
      EXPECT_NEAR(r.added_mass, nami::testing::number(row, "added_mass"), tolerance) << "ka = " << ka_text;
      ++checked;
    }
    if (!row.at("damping").empty()) {
      const double tolerance = ka == 0.1 ? 5e-4 : (ka == 1.4 ? 5e-4 : 5e-5);
      EXPECT_NEAR(r.damping, nami::testing::number(row, "damping"), tolerance) << "ka = " << ka_text;
      ++checked;
    }
  }
  EXPECT_EQ(checked, expected);
  if (row_stride == 1) {
    EXPECT_EQ(checked, 25u + 12u);
  }
}

TEST(HemisphereMultipole, MatchesHulmeTable1Heave) {
  // every one of the 25 rows, added mass and damping, to half a unit of the 4th decimal printed
  const auto rows = nami::testing::read_reference_csv("hulme1982_table1_heave.csv");
  ASSERT_EQ(rows.size(), 25u);
  for (std::size_t i = 0; i < rows.size(); i += row_stride) {
    const auto& row = rows[i];
    const double ka = nami::testing::number(row, "ka");
    const auto r = hemisphere_multipole(ka, heave);
    EXPECT_NEAR(r.added_mass, nami::testing::number(row, "added_mass"), 5e-5) << "ka = " << ka;
    EXPECT_NEAR(r.damping, nami::testing::number(row, "damping"), 5e-5) << "ka = " << ka;
  }
}

TEST(HemisphereMultipole, InvalidInputIsRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double ka : {nan, -1e-9, -inf, 20.5}) EXPECT_THROW(hemisphere_multipole(ka, heave), InvalidArgument) << ka;
  EXPECT_THROW(hemisphere_multipole(1.0, surge, 0), InvalidArgument);
  EXPECT_THROW(hemisphere_multipole(1.0, surge, 101), InvalidArgument);
  EXPECT_THROW(hemisphere_mode_from_string("sway"), InvalidArgument);
  EXPECT_EQ(hemisphere_mode_from_string(to_string(surge)), surge);
  try {
    hemisphere_multipole(nan, heave);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("ka"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("nan"), std::string::npos);
  }
}

}  // namespace test_hemisphere_multipole
}  // namespace nami::bem
