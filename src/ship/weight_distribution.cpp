#include "nami/ship/weight_distribution.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <string>

#include "nami/core/check.hpp"
#include "nami/core/error.hpp"
#include "nami/ship/hull.hpp"

namespace nami::ship {

namespace weight_distribution {

// Moments of one trapezoid m0 + m1 s over [0, e]: int s^k m ds.
double trapezoid_moment(const TrapezoidHalf& h, int k) {
  const double e = h.extent;
  return h.at_midship * std::pow(e, k + 1) / (k + 1) + h.slope * std::pow(e, k + 2) / (k + 2);
}

// The trapezoid from midship with mass w, first moment M1 and second moment M2 (docs/theory/parametric_hull.md):
// for an extent e, m0 = 4 w / e - 6 M1 / e^2 and m1 = 12 M1 / e^3 - 6 w / e^2 match w and M1; the second moment is
// then M1 e - w e^2 / 6, so e = 3 (mu - sqrt(mu^2 - 2 r^2 / 3)), mu = M1 / w, r^2 = M2 / w. m0 >= 0 needs e >= 3 mu / 2
// and m(e) >= 0 needs e <= 3 mu: together 9/8 <= r^2 / mu^2 <= 3/2 (from the rising to the falling triangle).
TrapezoidHalf solve_half(const BodyWeight& body, double half_length, const std::string& name) {
  check::positive(body.mass, name + " mass", "kg");
  check::positive(body.moment, name + " moment about midship", "kg m");
  check::positive(body.second_moment, name + " second moment about midship", "kg m^2");
  const double mu = body.moment / body.mass, r2 = body.second_moment / body.mass;
  const double low = 9.0 / 8.0 * mu * mu * body.mass, high = 1.5 * mu * mu * body.mass;
  if (!(body.second_moment >= low * (1.0 - 1e-12) && body.second_moment <= high * (1.0 + 1e-12)))
    check::fail(name + " second moment about midship", "kg m^2",
                "in [9/8, 3/2] moment^2 / mass = [" + check::format_number(low) + ", " + check::format_number(high) +
                    "] (a non-negative trapezoid from midship)",
                body.second_moment);
  TrapezoidHalf h;
  h.extent = 3.0 * (mu - std::sqrt(std::max(0.0, mu * mu - 2.0 * r2 / 3.0)));
  if (!(h.extent <= half_length * (1.0 + 1e-12)))
    check::fail(name + " moments", "m", "a trapezoid within the half length L/2 = " + check::format_number(half_length) + " m (its extent)",
                h.extent);
  const double e = h.extent;
  h.at_midship = std::max(0.0, 4.0 * body.mass / e - 6.0 * body.moment / (e * e));
  h.slope = 12.0 * body.moment / (e * e * e) - 6.0 * body.mass / (e * e);
  return h;
}

}  // namespace weight_distribution

FukudaWeights FukudaWeights::from_fractions(double total_mass, double length, double after_weight, double fore_weight, double after_moment,
                                            double fore_moment, double after_second, double fore_second) {
  const double W = check::positive(total_mass, "total mass W", "kg");
  const double L = check::positive(length, "length L", "m");
  FukudaWeights f;
  f.after = {check::positive(after_weight, "after body weight / W", "-") * W, check::positive(after_moment, "after body moment / (W L)", "-") * W * L,
             check::positive(after_second, "after body second moment / (W L^2)", "-") * W * L * L};
  f.fore = {check::positive(fore_weight, "fore body weight / W", "-") * W, check::positive(fore_moment, "fore body moment / (W L)", "-") * W * L,
            check::positive(fore_second, "fore body second moment / (W L^2)", "-") * W * L * L};
  return f;
}

double WeightDistribution::mass() const {
  using namespace weight_distribution;
  return trapezoid_moment(after, 0) + trapezoid_moment(fore, 0);
}
double WeightDistribution::lcg() const {
  using namespace weight_distribution;
  return midship_x + (trapezoid_moment(fore, 1) - trapezoid_moment(after, 1)) / mass();
}
double WeightDistribution::second_moment_midship() const {
  using namespace weight_distribution;
  return trapezoid_moment(after, 2) + trapezoid_moment(fore, 2);
}
double WeightDistribution::mass_per_length(double x) const {
  if (x == midship_x) return 0.5 * (after.at_midship + fore.at_midship);
  return x < midship_x ? after.at(midship_x - x) : fore.at(x - midship_x);
}

WeightDistribution fukuda_weight_distribution(const FukudaWeights& weights, double length, double midship_x) {
  using namespace weight_distribution;
  check::positive(length, "length L", "m");
  WeightDistribution d;
  d.midship_x = check::finite(midship_x, "midship x", "m");
  d.after = solve_half(weights.after, 0.5 * length, "after body");
  d.fore = solve_half(weights.fore, 0.5 * length, "fore body");
  return d;
}

std::vector<double> station_masses(const WeightDistribution& d, const FukudaWeights& weights, std::span<const double> x) {
  check::not_empty(x.size(), "stations x");
  check::strictly_increasing(x, "stations x", "m");
  const std::size_t n = x.size();
  const double span = x.back() - x.front();
  std::size_t mid = n;
  for (std::size_t i = 0; i < n; ++i)
    if (std::abs(x[i] - d.midship_x) <= 1e-9 * span) mid = i;
  if (mid == n || mid == 0 || mid + 1 == n)
    check::fail("midship x", "m", "an interior station (the halves meet there)", d.midship_x);
  const std::vector<double> rule = station_weights(x);
  std::vector<double> out(n, 0.0);
  double limit[2] = {0.0, 0.0};  // the corrected limits at midship of the after and fore halves
  for (int side = 0; side < 2; ++side) {
    const TrapezoidHalf& half = side == 0 ? d.after : d.fore;
    const BodyWeight& body = side == 0 ? weights.after : weights.fore;
    const double target[3] = {body.mass, body.moment, body.second_moment};
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs(target[0], target[1], target[2]);
    auto visit = [&](auto&& f) {
      for (std::size_t i = 0; i < n; ++i) {
        if (side == 0 ? i > mid : i < mid) continue;
        const double s = std::abs(x[i] - d.midship_x);
        const double m = i == mid ? half.at_midship : half.at(s);
        const double omega = i == mid ? 0.5 * rule[i] : rule[i];
        f(i, s, m, omega);
      }
    };
    visit([&](std::size_t, double s, double m, double omega) {
      const double sk[5] = {1.0, s, s * s, s * s * s, s * s * s * s};
      for (int k = 0; k < 3; ++k) {
        rhs(k) -= omega * m * sk[k];
        for (int j = 0; j < 3; ++j) A(k, j) += omega * m * sk[k + j];
      }
    });
    const Eigen::Vector3d c = A.fullPivLu().solve(rhs);
    const Eigen::Vector3d miss = A * c - rhs;
    if (!(std::abs(miss(0)) <= 1e-9 * target[0] && std::abs(miss(1)) <= 1e-9 * target[1] && std::abs(miss(2)) <= 1e-9 * target[2]))
      throw InvalidArgument(std::string(side == 0 ? "after" : "fore") + " body: too few stations carry weight (" + std::to_string(n) +
                            " stations) to hold its three moments on the hull's rule");
    visit([&](std::size_t i, double s, double m, double) {
      const double corrected = m * (1.0 + c(0) + c(1) * s + c(2) * s * s);
      if (!(corrected >= 0.0))
        throw InvalidArgument(std::string(side == 0 ? "after" : "fore") + " body: too few stations (" + std::to_string(n) +
                              ") to carry the trapezoid's moments with non-negative masses (station x = " + check::format_number(x[i]) + " m)");
      if (i == mid)
        limit[side] = corrected;
      else
        out[i] = corrected;
    });
  }
  out[mid] = 0.5 * (limit[0] + limit[1]);
  return out;
}

}  // namespace nami::ship
