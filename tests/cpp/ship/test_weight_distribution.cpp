// Fukuda's (1966, Table 2) simplified weight description as a trapezoid per half (docs/theory/parametric_hull.md,
// "Weights"): the closed-form moments of the distribution and the station masses on the hull's rule reproduce the
// table's weights and moments; the weight against the parametric hull's displacement and LCG against LCB.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "nami/core/error.hpp"
#include "nami/ship/hull.hpp"
#include "nami/ship/parametric_hull.hpp"
#include "nami/ship/strip_theory.hpp"
#include "nami/ship/weight_distribution.hpp"

namespace test_weight_distribution {

using namespace nami::ship;

// Table 2, cargo ship: W = 19,766 t, L = 150 m; after/fore body 0.4883/0.5117 W, moments 0.1025/0.1075 W L, second
// moments 0.0305/0.0320 W L^2. Tanker: W = 218,727 t, L = 300 m; 0.4825/0.5175 W, 0.0876/0.1212 W L (printed
// "-0.0876": the same magnitude, see the header), 0.0223/0.0389 W L^2.
FukudaWeights cargo_weights() { return FukudaWeights::from_fractions(19766e3, 150.0, 0.4883, 0.5117, 0.1025, 0.1075, 0.0305, 0.0320); }
FukudaWeights tanker_weights() { return FukudaWeights::from_fractions(218727e3, 300.0, 0.4825, 0.5175, 0.0876, 0.1212, 0.0223, 0.0389); }

double integral(const TrapezoidHalf& h, int k, int n = 2000) {  // independent: Simpson's rule, exact for these cubics
  double sum = 0.0, ds = h.extent / n;
  for (int i = 0; i <= n; ++i) {
    const double s = std::min(i * ds, h.extent);
    sum += (i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) * h.at(s) * std::pow(s, k);
  }
  return sum * ds / 3.0;
}

void expect_moments(const FukudaWeights& w, double L) {
  const auto d = fukuda_weight_distribution(w, L);
  for (int side = 0; side < 2; ++side) {
    const auto& h = side == 0 ? d.after : d.fore;
    const auto& b = side == 0 ? w.after : w.fore;
    EXPECT_GE(h.at_midship, 0.0);
    EXPECT_GE(h.at_end(), 0.0);
    EXPECT_LE(h.extent, 0.5 * L);
    EXPECT_NEAR(integral(h, 0), b.mass, 1e-11 * b.mass);
    EXPECT_NEAR(integral(h, 1), b.moment, 1e-11 * b.moment);
    EXPECT_NEAR(integral(h, 2), b.second_moment, 1e-11 * b.second_moment);
  }
  const double W = w.after.mass + w.fore.mass;
  EXPECT_NEAR(d.mass(), W, 1e-12 * W);
  EXPECT_NEAR(d.lcg(), (w.fore.moment - w.after.moment) / W, 1e-12 * L);
  EXPECT_NEAR(d.second_moment_midship(), w.after.second_moment + w.fore.second_moment, 1e-12 * W * L * L);
}

TEST(WeightDistribution, TrapezoidsReproduceTable2Moments) {
  expect_moments(cargo_weights(), 150.0);
  expect_moments(tanker_weights(), 300.0);
}

TEST(WeightDistribution, Table2GyradiusIsTheMomentsOne) {
  // Table 2's longitudinal gyradius (0.250 L, 0.245 L) follows from the same moments: k^2 = I_mid / W - LCG^2.
  for (const auto& [w, L, k] : {std::tuple{cargo_weights(), 150.0, 0.250}, std::tuple{tanker_weights(), 300.0, 0.245}}) {
    const auto d = fukuda_weight_distribution(w, L);
    const double k2 = d.second_moment_midship() / d.mass() - d.lcg() * d.lcg();
    EXPECT_NEAR(std::sqrt(k2) / L, k, 0.0005);  // printed to 3 decimals
  }
}

TEST(WeightDistribution, StationMassesCarryTheMomentsOnTheHullsRule) {
  ParametricHullParticulars p;
  p.length = 150.0, p.beam = 150.0 / 7.0, p.draft = 150.0 / 17.5;
  p.block_coefficient = 0.700, p.waterplane_coefficient = 0.787, p.midship_coefficient = 0.986, p.lcb = 0.005 * 150.0;
  const auto ship = parametric_hull(p);
  const auto w = cargo_weights();
  const auto d = fukuda_weight_distribution(w, p.length);
  const auto m = station_masses(d, w, ship.hull.x);
  const auto& x = ship.hull.x;
  std::vector<double> xm(x.size()), x2m(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) xm[i] = x[i] * m[i], x2m[i] = x[i] * x[i] * m[i];
  const double W = w.after.mass + w.fore.mass, L = p.length;
  EXPECT_NEAR(integrate_over_stations(x, m), W, 1e-12 * W);
  EXPECT_NEAR(integrate_over_stations(x, xm), w.fore.moment - w.after.moment, 1e-12 * W * L);
  EXPECT_NEAR(integrate_over_stations(x, x2m), w.after.second_moment + w.fore.second_moment, 1e-12 * W * L * L);
  for (double v : m) EXPECT_GE(v, 0.0);
  // Weight against displacement (rho = 1.025 t/m^3, Table 2's W = 19,766 t for L B d Cb = 19,285.7 m^3: 19,767.9 t)
  // and LCG (0.1075 - 0.1025 = 0.005 L) against the hull's LCB.
  const auto h = hull_hydrostatics(ship.hull, 1025.0);
  EXPECT_NEAR(W / h.displacement, 1.0, 2e-4);
  EXPECT_NEAR(d.lcg() / L, h.lcb / L, 1e-12);
}

TEST(WeightDistribution, CargoShipMidshipBendingMomentInHeadSeas) {
  // The pipeline of bench/fukuda_ships.py, coarse (13 stations, 16 panels, 8 wavelengths, head seas, Fn 0.15).
  // Physical checks: a wave much longer than the ship heaves it bodily (the midship moment tends to 0 as
  // sqrt(L/lambda) -> 0), and the moment is largest for a wave about as long as the ship.
  ParametricHullParticulars p;
  p.length = 150.0, p.beam = 150.0 / 7.0, p.draft = 150.0 / 17.5;
  p.block_coefficient = 0.700, p.waterplane_coefficient = 0.787, p.midship_coefficient = 0.986, p.lcb = 0.005 * 150.0;
  p.stations = 13;
  const auto ship = parametric_hull(p);
  const nami::Environment env{9.80665, 1025.0, nami::infinite_depth};
  const auto w = cargo_weights();
  const auto m = station_masses(fukuda_weight_distribution(w, p.length), w, ship.hull.x);
  StripTheoryOptions o;
  o.speed = 0.15 * std::sqrt(env.g * p.length);
  o.section.min_panels = 16;
  o.threads = 1;
  o.section_points_per_octave = 0.0;  // 8 frequencies: solved directly
  const StripTheory strip(ship.hull, env, o);
  const double sqrt_l_lambda[] = {0.05, 0.4, 0.7, 0.85, 1.0, 1.15, 1.4, 2.0};
  std::vector<double> omega;
  for (double r : sqrt_l_lambda) omega.push_back(r * std::sqrt(2.0 * 3.141592653589793 * env.g / p.length));
  const std::vector<double> head{0.0};
  const auto loads = strip.loads(m, omega, head);
  const std::size_t mid = ship.hull.x.size() / 2;
  const double scale = env.rho * env.g * p.length * p.length * p.beam;
  std::vector<double> m0;
  for (const auto& l : loads) m0.push_back(std::abs(l.moment[mid]) / scale);
  const auto peak = std::max_element(m0.begin(), m0.end()) - m0.begin();
  EXPECT_LT(m0[0], 0.02 * m0[peak]);
  EXPECT_GE(sqrt_l_lambda[peak], 0.7);
  EXPECT_LE(sqrt_l_lambda[peak], 1.4);
  EXPECT_GT(m0[peak], 0.005);  // the order of Fig. 4's axis
  EXPECT_LT(m0[peak], 0.05);
}

void expect_invalid(const FukudaWeights& w, const std::string& name) {
  try {
    (void)fukuda_weight_distribution(w, 150.0);
    ADD_FAILURE() << "no InvalidArgument for " << name;
  } catch (const nami::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(WeightDistribution, InvalidWeights) {
  auto w = cargo_weights();
  w.after.second_moment *= 0.78;  // r^2/mu^2 1.106 < 9/8: more concentrated than the rising triangle allows
  expect_invalid(w, "after body second moment");
  w = cargo_weights(), w.fore.second_moment *= 1.2;  // r^2/mu^2 1.70 > 3/2: more spread than the falling triangle
  expect_invalid(w, "fore body second moment");
  w = cargo_weights(), w.fore.mass = std::nan("");
  expect_invalid(w, "fore body mass");
  w = cargo_weights(), w.after.moment = -w.after.moment;
  expect_invalid(w, "after body moment");
  w = FukudaWeights::from_fractions(19766e3, 150.0, 0.4883, 0.5117, 0.2, 0.1075, 1.3 * 0.2 * 0.2 / 0.4883, 0.0320);  // extent 0.78 L > L/2
  expect_invalid(w, "after body moments");
  EXPECT_THROW(FukudaWeights::from_fractions(0.0, 150.0, 0.5, 0.5, 0.1, 0.1, 0.03, 0.03), nami::InvalidArgument);
  const auto d = fukuda_weight_distribution(cargo_weights(), 150.0);
  const std::vector<double> no_midship{-75.0, -25.0, 25.0, 75.0};
  EXPECT_THROW((void)station_masses(d, cargo_weights(), no_midship), nami::InvalidArgument);
  const std::vector<double> five{-75.0, -37.5, 0.0, 37.5, 75.0};  // two stations per half carry weight: 3 moments cannot be held
  EXPECT_THROW((void)station_masses(d, cargo_weights(), five), nami::InvalidArgument);
}

}  // namespace test_weight_distribution
