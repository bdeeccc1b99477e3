#include "nami/response/slow_drift.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/grid.hpp"
#include "nami/core/quadrature.hpp"

namespace nami::response {

namespace {

constexpr double relative_tolerance = 1e-10;

// Sum of adaptive integrals of f over the pieces between consecutive sorted, de-duplicated breaks inside
// [a, b]. Throws NumericalError if a piece does not converge.
template <class F>
double integrate_between(const F& f, double a, double b, std::vector<double> breaks, double absolute_tolerance,
                         const char* what) {
  if (!(b > a)) return 0.0;
  breaks.push_back(a);
  breaks.push_back(b);
  std::sort(breaks.begin(), breaks.end());
  double total = 0.0;
  double previous = a;
  QuadratureOptions options;
  options.relative_tolerance = relative_tolerance;
  options.absolute_tolerance = absolute_tolerance;
  for (double x : breaks) {
    if (!(x > previous) || x > b) continue;
    const auto r = integrate(f, previous, x, options);
    if (!r.converged)
      throw NumericalError(std::string(what) + ": quadrature did not converge on [" + check::format_number(previous) +
                           ", " + check::format_number(x) + "] rad/s (error estimate " +
                           check::format_number(r.error_estimate) + ")");
    total += r.value;
    previous = x;
  }
  return total;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

DriftForceTransfer::DriftForceTransfer(std::vector<double> omega, std::vector<double> values)
    : omega_(std::move(omega)), values_(std::move(values)) {
  check::strictly_increasing(omega_, "drift omega", "rad/s");
  if (omega_.size() < 2) check::fail("drift omega", "rad/s", "at least 2 points", static_cast<double>(omega_.size()));
  if (!(omega_.front() > 0.0)) check::fail("drift omega[0]", "rad/s", "> 0", omega_.front());
  check::same_size(omega_.size(), values_.size(), "drift omega", "drift values");
  check::all_finite(values_, "drift values", "N/m^2");
}

DriftForceTransfer DriftForceTransfer::constant(double value, double omega_min, double omega_max) {
  check::finite(value, "drift value", "N/m^2");
  check::positive(omega_min, "omega_min", "rad/s");
  check::greater_than(omega_max, omega_min, "omega_max", "rad/s");
  return DriftForceTransfer({omega_min, omega_max}, {value, value});
}

double DriftForceTransfer::at(double omega) const {
  if (!(omega >= omega_.front() && omega <= omega_.back())) return 0.0;
  const std::size_t i = bracket_index(omega_, omega);
  const double u = (omega - omega_[i]) / (omega_[i + 1] - omega_[i]);
  return values_[i] + u * (values_[i + 1] - values_[i]);
}

MeanDriftForce mean_drift_force(const spectra::Spectrum& spectrum, const DriftForceTransfer& drift) {
  const auto [lo, hi] = spectrum.support();
  const double a = std::max(lo, drift.omega().front());
  const double b = std::min(hi, drift.omega().back());
  std::vector<double> breaks = drift.omega();
  breaks.push_back(spectrum.peak_frequency());
  const double m0 = spectrum.moment(0);
  const double scale = max_abs(drift.values()) * m0;
  auto density = [&](double w) { return spectrum.density(w); };
  auto weighted = [&](double w) { return 2.0 * drift.at(w) * spectrum.density(w); };
  MeanDriftForce out;
  out.value = integrate_between(weighted, a, b, breaks, 1e-14 * scale, "mean_drift_force");
  const double inside = integrate_between(density, a, b, breaks, 1e-14 * m0, "mean_drift_force");
  out.energy_fraction_outside = std::max(0.0, 1.0 - inside / m0);
  return out;
}

double slow_drift_force_spectrum(const spectra::Spectrum& spectrum, const DriftForceTransfer& drift, double mu) {
  check::non_negative(mu, "mu", "rad/s");
  const auto [lo, hi] = spectrum.support();
  const auto& w = drift.omega();
  // T(omega, omega + mu) = (D(omega) + D(omega + mu)) / 2 vanishes unless omega or omega + mu is in the table.
  const double a = std::max({lo, w.front() - mu, 0.0});
  const double b = std::min(w.back(), hi - mu);
  std::vector<double> breaks;
  for (double x : w) {
    breaks.push_back(x);
    breaks.push_back(x - mu);
  }
  const double peak = spectrum.peak_frequency();
  breaks.push_back(peak);
  breaks.push_back(peak - mu);
  auto integrand = [&](double x) {
    const double t = 0.5 * (drift.at(x) + drift.at(x + mu));
    return 8.0 * spectrum.density(x) * spectrum.density(x + mu) * t * t;
  };
  const double d = max_abs(drift.values());
  const double s = spectrum.density(peak);
  const double scale = 8.0 * d * d * s * s * (w.back() - w.front());
  return integrate_between(integrand, a, b, breaks, 1e-15 * scale, "slow_drift_force_spectrum");
}

std::vector<double> slow_drift_force_spectrum(const spectra::Spectrum& spectrum, const DriftForceTransfer& drift,
                                              std::span<const double> mu) {
  std::vector<double> out;
  out.reserve(mu.size());
  for (double m : mu) out.push_back(slow_drift_force_spectrum(spectrum, drift, m));
  return out;
}

SurgeOscillator SurgeOscillator::from_damping_ratio(double mass, double added_mass, double stiffness,
                                                    double damping_ratio) {
  check::positive(damping_ratio, "damping_ratio", "-");
  SurgeOscillator o{mass, added_mass, stiffness, 1.0};
  o.validate();
  o.damping = 2.0 * damping_ratio * std::sqrt(stiffness * (mass + added_mass));
  return o;
}

void SurgeOscillator::validate() const {
  check::positive(mass, "mass", "kg");
  check::non_negative(added_mass, "added_mass", "kg");
  check::positive(stiffness, "stiffness", "N/m");
  check::positive(damping, "damping", "N s/m");
}

double SurgeOscillator::natural_frequency() const { return std::sqrt(stiffness / (mass + added_mass)); }

double SurgeOscillator::natural_period() const { return two_pi / natural_frequency(); }

double SurgeOscillator::damping_ratio() const { return damping / (2.0 * std::sqrt(stiffness * (mass + added_mass))); }

double SurgeOscillator::transfer_squared(double mu) const {
  const double re = stiffness - (mass + added_mass) * mu * mu;
  const double im = damping * mu;
  return 1.0 / (re * re + im * im);
}

ResponseVariance response_variance(const std::function<double(double)>& force_spectrum, const SurgeOscillator& o,
                                   double mu_max) {
  o.validate();
  if (!(mu_max > 0.0)) check::fail("mu_max", "rad/s", "> 0 (or inf)", mu_max);
  const double wn = o.natural_frequency();
  const double zeta = o.damping_ratio();
  auto integrand = [&](double mu) {
    const double s = force_spectrum(mu);
    if (!std::isfinite(s) || s < 0.0)
      throw InvalidArgument("force spectrum [N^2 s/rad] must be finite and >= 0, got " + check::format_number(s) +
                            " at mu " + check::format_number(mu) + " rad/s");
    return s * o.transfer_squared(mu);
  };
  // Split at the resonance: its width is zeta omega_n.
  std::vector<double> breaks = {wn};
  for (double f : {1.0, 3.0, 10.0, 30.0}) {
    breaks.push_back(wn * (1.0 - std::min(0.9, f * zeta)));
    breaks.push_back(wn * (1.0 + f * zeta));
  }
  std::sort(breaks.begin(), breaks.end());
  const double finite_end = std::isinf(mu_max) ? std::max(2.0 * breaks.back(), 4.0 * wn) : mu_max;
  QuadratureOptions options;
  options.relative_tolerance = 1e-9;
  ResponseVariance out;
  double previous = 0.0;
  breaks.push_back(finite_end);
  for (double x : breaks) {
    if (!(x > previous) || x > finite_end) continue;
    const auto r = integrate(integrand, previous, x, options);
    if (!r.converged)
      throw NumericalError("response_variance: quadrature did not converge on [" + check::format_number(previous) +
                           ", " + check::format_number(x) + "] rad/s");
    out.variance += r.value;
    out.error_estimate += r.error_estimate;
    out.evaluations += r.evaluations;
    previous = x;
  }
  if (std::isinf(mu_max)) {
    options.absolute_tolerance = 1e-12 * out.variance;
    const auto r = integrate_to_infinity(integrand, finite_end, options);
    if (!r.converged) throw NumericalError("response_variance: the tail beyond " + check::format_number(finite_end) +
                                           " rad/s did not converge");
    out.variance += r.value;
    out.error_estimate += r.error_estimate;
    out.evaluations += r.evaluations;
  }
  return out;
}

SlowDriftResponse slow_drift_surge(const spectra::Spectrum& spectrum, const DriftForceTransfer& drift,
                                   const SurgeOscillator& oscillator) {
  oscillator.validate();
  SlowDriftResponse out;
  const auto mean = mean_drift_force(spectrum, drift);
  out.mean_force = mean.value;
  out.energy_fraction_outside = mean.energy_fraction_outside;
  out.mean_offset = mean.value / oscillator.stiffness;
  out.natural_period = oscillator.natural_period();
  out.damping_ratio = oscillator.damping_ratio();
  auto force_spectrum = [&](double mu) { return slow_drift_force_spectrum(spectrum, drift, mu); };
  // S_F vanishes beyond mu = (upper end of the spectrum's support) - (lower end of the table's support).
  const auto [lo, hi] = spectrum.support();
  const double mu_end = hi - std::max(lo, 0.0);
  out.variance = response_variance(force_spectrum, oscillator, mu_end).variance;
  out.standard_deviation = std::sqrt(out.variance);
  out.significant_amplitude = 2.0 * out.standard_deviation;
  out.narrow_band_variance =
      force_spectrum(oscillator.natural_frequency()) * pi / (2.0 * oscillator.stiffness * oscillator.damping);
  // Variance of the slowly-varying force: the integral of S_F over mu > 0.
  const double width = drift.omega().back() - drift.omega().front();
  QuadratureOptions options;
  options.relative_tolerance = 1e-8;
  const double split = std::min(mu_end, width);
  auto r = integrate(force_spectrum, 0.0, split, options);
  if (!r.converged) throw NumericalError("slow_drift_surge: the force variance did not converge");
  out.force_variance = r.value;
  if (mu_end > split) {
    options.absolute_tolerance = 1e-10 * out.force_variance;
    r = std::isinf(mu_end) ? integrate_to_infinity(force_spectrum, split, options)
                           : integrate(force_spectrum, split, mu_end, options);
    if (!r.converged) throw NumericalError("slow_drift_surge: the force variance tail did not converge");
    out.force_variance += r.value;
  }
  return out;
}

}  // namespace nami::response
