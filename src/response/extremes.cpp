#include "nami/response/extremes.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "nami/core/check.hpp"
#include "nami/core/quadrature.hpp"

namespace nami::response {

namespace {

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }
double normal_sf(double x) { return 0.5 * std::erfc(x / std::numbers::sqrt2); }

void check_epsilon(double epsilon) { check::in_range(epsilon, 0.0, 1.0, "epsilon", "-"); }

// ln F(eta)^1, F = 1 - Q, accurate both where Q is small and where F is small.
double log_distribution(double eta, double epsilon) {
  const double q = maxima_exceedance(eta, epsilon);
  if (q < 0.5) return std::log1p(-q);
  const double f = maxima_distribution(eta, epsilon);
  return f > 0.0 ? std::log(f) : -std::numeric_limits<double>::infinity();
}

// The slope of the density (docs/theory/response.md):
//   f' = -eps eta exp(-eta^2/2eps^2)/sqrt(2 pi) + sqrt(1-eps^2) (1 - eta^2) exp(-eta^2/2) Phi(eta sqrt(1-eps^2)/eps).
double maxima_density_slope(double eta, double epsilon) {
  if (epsilon == 0.0) return eta <= 0.0 ? 0.0 : (1.0 - eta * eta) * std::exp(-0.5 * eta * eta);
  const double root = std::sqrt(1.0 - epsilon * epsilon);
  return -epsilon * eta * std::exp(-0.5 * eta * eta / (epsilon * epsilon)) / std::sqrt(2.0 * std::numbers::pi) +
         root * (1.0 - eta * eta) * std::exp(-0.5 * eta * eta) * normal_cdf(eta * root / epsilon);
}

}  // namespace

double maxima_exceedance(double eta, double epsilon) {
  check::finite(eta, "eta", "-");
  check_epsilon(epsilon);
  if (epsilon == 0.0) return eta <= 0.0 ? 1.0 : std::exp(-0.5 * eta * eta);
  const double root = std::sqrt(1.0 - epsilon * epsilon);
  return normal_sf(eta / epsilon) + root * std::exp(-0.5 * eta * eta) * normal_cdf(eta * root / epsilon);
}

double maxima_distribution(double eta, double epsilon) {
  check::finite(eta, "eta", "-");
  check_epsilon(epsilon);
  if (epsilon == 0.0) return eta <= 0.0 ? 0.0 : -std::expm1(-0.5 * eta * eta);
  const double root = std::sqrt(1.0 - epsilon * epsilon);
  if (eta > 0.0) return 1.0 - maxima_exceedance(eta, epsilon);
  // For eta <= 0 both terms are small: F = Phi(eta/eps) - sqrt(1-eps^2) exp(-eta^2/2) Phi(eta sqrt(1-eps^2)/eps).
  const double f = normal_cdf(eta / epsilon) - root * std::exp(-0.5 * eta * eta) * normal_cdf(eta * root / epsilon);
  return std::max(f, 0.0);
}

double maxima_density(double eta, double epsilon) {
  check::finite(eta, "eta", "-");
  check_epsilon(epsilon);
  if (epsilon == 0.0) return eta <= 0.0 ? 0.0 : eta * std::exp(-0.5 * eta * eta);
  const double root = std::sqrt(1.0 - epsilon * epsilon);
  const double gaussian = epsilon * std::exp(-0.5 * eta * eta / (epsilon * epsilon)) / std::sqrt(2.0 * std::numbers::pi);
  return gaussian + root * eta * std::exp(-0.5 * eta * eta) * normal_cdf(eta * root / epsilon);
}

LargestMaximum largest_of_maxima(double count, double epsilon) {
  if (!(count >= 1.0) || !std::isfinite(count)) check::fail("count", "-", ">= 1 and finite", count);
  if (count > 1e15) check::fail("count", "-", "<= 1e15", count);
  check_epsilon(epsilon);
  LargestMaximum out;
  out.count = count;
  out.epsilon = epsilon;

  // Beyond eta_hi, 1 - F^n < n Q < 1e-20; below eta_lo, F^n < Phi(-12) ~ 2e-33.
  const double eta_hi = std::sqrt(2.0 * (std::log(count) + 46.0)) + 1.0;
  const double eta_lo = epsilon == 0.0 ? 0.0 : -12.0;
  QuadratureOptions options;
  options.relative_tolerance = 1e-12;
  options.absolute_tolerance = 1e-14;
  // E = integral_0^inf (1 - F^n) - integral_-inf^0 F^n.
  const auto upper = integrate([&](double eta) { return -std::expm1(count * log_distribution(eta, epsilon)); }, 0.0,
                               eta_hi, options);
  double expected = upper.value;
  bool converged = upper.converged;
  if (eta_lo < 0.0) {
    const auto lower =
        integrate([&](double eta) { return std::exp(count * log_distribution(eta, epsilon)); }, eta_lo, 0.0, options);
    expected -= lower.value;
    converged = converged && lower.converged;
  }
  if (!converged)
    throw NumericalError("expected largest maximum: the quadrature did not converge for n = " +
                         check::format_number(count) + ", epsilon = " + check::format_number(epsilon));
  out.expected = expected;

  // Mode of n F^(n-1) f: a scan of its logarithm, then bisection on its derivative
  // (n - 1) f/F + f'/f, which changes sign there (comparisons of the flat maximum alone would
  // locate it only to ~1e-8).
  const auto log_density = [&](double eta) {
    const double f = maxima_density(eta, epsilon);
    if (!(f > 0.0)) return -std::numeric_limits<double>::infinity();
    return (count - 1.0) * log_distribution(eta, epsilon) + std::log(f);
  };
  const auto slope = [&](double eta) {
    const double f = maxima_density(eta, epsilon);
    const double F = maxima_distribution(eta, epsilon);
    return (count > 1.0 ? (count - 1.0) * f / F : 0.0) + maxima_density_slope(eta, epsilon) / f;
  };
  const double scan_lo = epsilon == 0.0 ? 1e-6 : -6.0;
  const int steps = 2000;
  const double step = (eta_hi - scan_lo) / steps;
  double best = scan_lo, best_value = log_density(scan_lo);
  for (int s = 1; s <= steps; ++s) {
    const double eta = scan_lo + s * step;
    const double value = log_density(eta);
    if (value > best_value) {
      best_value = value;
      best = eta;
    }
  }
  double a = std::max(best - step, scan_lo), b = best + step;
  if (!(slope(a) > 0.0 && slope(b) < 0.0))
    throw NumericalError("most probable largest maximum: no sign change of the density's slope around " +
                         check::format_number(best) + " (n = " + check::format_number(count) +
                         ", epsilon = " + check::format_number(epsilon) + ")");
  for (int i = 0; i < 200 && b - a > 4e-16 * std::max(1.0, std::abs(a)); ++i) {
    const double m = 0.5 * (a + b);
    (slope(m) > 0.0 ? a : b) = m;
  }
  out.most_probable = 0.5 * (a + b);

  const double effective = std::sqrt(1.0 - epsilon * epsilon) * count;
  if (effective > std::numbers::e) {
    const double root = std::sqrt(2.0 * std::log(effective));
    out.asymptotic_most_probable = root;
    out.asymptotic_expected = root + std::numbers::egamma / root;
  }
  return out;
}

LargestInCycles largest_in_cycles(double cycles, std::optional<double> epsilon) {
  LargestInCycles out;
  out.rayleigh = largest_of_maxima(cycles, 0.0);
  if (epsilon) {
    check_epsilon(*epsilon);
    if (*epsilon < 1.0) out.bandwidth_corrected = largest_of_maxima(cycles / std::sqrt(1.0 - *epsilon * *epsilon), *epsilon);
  }
  return out;
}

LargestInDuration largest_in_duration(const ShortTermStatistics& s, double duration) {
  check::positive(duration, "duration", "s");
  if (!s.zero_crossing_period)
    throw InvalidArgument("the largest value in a duration needs the zero-crossing period (m0 > 0 and m2 > 0)");
  LargestInDuration out;
  out.duration = duration;
  out.cycles = duration / *s.zero_crossing_period;
  if (out.cycles < 1.0)
    check::fail("duration", "s", ">= one zero-crossing period Tz = " + check::format_number(*s.zero_crossing_period), duration);
  const auto rayleigh = largest_of_maxima(out.cycles, 0.0);
  out.rayleigh_expected = s.sigma * rayleigh.expected;
  out.rayleigh_most_probable = s.sigma * rayleigh.most_probable;
  if (s.crest_period && s.bandwidth) {
    out.maxima = duration / *s.crest_period;
    const auto clh = largest_of_maxima(std::max(*out.maxima, 1.0), *s.bandwidth);
    out.bandwidth_expected = s.sigma * clh.expected;
    out.bandwidth_most_probable = s.sigma * clh.most_probable;
  }
  return out;
}

double rayleigh_mean_of_highest(double fraction) {
  check::in_range(fraction, std::numeric_limits<double>::min(), 1.0, "fraction", "-");
  // Rayleigh amplitudes a (sigma = 1) exceed x with probability exp(-x^2/2); the highest fraction p lie
  // above x_p, and their mean is (1/p) integral_{x_p}^inf a f(a) da = x_p + (1/p) integral_{x_p}^inf e^{-a^2/2} da.
  const double x = std::sqrt(-2.0 * std::log(fraction));
  const double tail = std::sqrt(std::numbers::pi / 2.0) * std::erfc(x / std::numbers::sqrt2);
  return x + tail / fraction;
}

}  // namespace nami::response
