#include "nami/spectra/spectrum.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>

#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/quadrature.hpp"
#include "spectra/detail/peak_search.hpp"

namespace nami::spectra {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) {
    return c == '_' ? '-' : static_cast<char>(std::tolower(c));
  });
  return out;
}
}  // namespace

std::string_view to_string(PeriodDefinition definition) {
  switch (definition) {
    case PeriodDefinition::mean: return "mean";
    case PeriodDefinition::zero_crossing: return "zero-crossing";
    case PeriodDefinition::peak: return "peak";
    case PeriodDefinition::energy: return "energy";
  }
  return "?";
}

PeriodDefinition period_definition_from_string(std::string_view text) {
  const std::string key = lower(text);
  if (key == "mean" || key == "t1" || key == "tm01" || key == "visual") return PeriodDefinition::mean;
  if (key == "zero-crossing" || key == "tz" || key == "tm02" || key == "t2") return PeriodDefinition::zero_crossing;
  if (key == "peak" || key == "tp") return PeriodDefinition::peak;
  if (key == "energy" || key == "te" || key == "tm-10") return PeriodDefinition::energy;
  check::fail("period definition", "-", "one of mean (tm01), zero-crossing (tm02), peak (tp), energy (tm-10)", text);
}

double period_of(const Spectrum& spectrum, PeriodDefinition definition) {
  switch (definition) {
    case PeriodDefinition::mean: return two_pi * spectrum.moment(0) / spectrum.moment(1);
    case PeriodDefinition::zero_crossing: return two_pi * std::sqrt(spectrum.moment(0) / spectrum.moment(2));
    case PeriodDefinition::peak: return two_pi / spectrum.peak_frequency();
    case PeriodDefinition::energy: return two_pi * spectrum.moment(-1) / spectrum.moment(0);
  }
  return 0.0;
}

double Spectrum::density(double omega) const {
  if (!(omega >= 0.0) || !std::isfinite(omega)) check::fail("omega", "rad/s", ">= 0 and finite", omega);
  return evaluate(omega);
}

std::vector<double> Spectrum::density(std::span<const double> omega) const {
  std::vector<double> values(omega.size());
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (!(omega[i] >= 0.0) || !std::isfinite(omega[i]))
      check::fail("omega[" + std::to_string(i) + "]", "rad/s", ">= 0 and finite", omega[i]);
    values[i] = evaluate(omega[i]);
  }
  return values;
}

bool Spectrum::has_moment(double n) const {
  return std::isfinite(n) && n < tail_exponent() - 1.0 && n > -low_frequency_exponent() - 1.0;
}

double Spectrum::moment(double n) const {
  check::finite(n, "moment order n", "-");
  if (!(n < tail_exponent() - 1.0))
    check::fail("moment order n", "-",
                "< p - 1 = " + check::format_number(tail_exponent() - 1.0) + " (the " + name() +
                    " spectrum's tail decays as omega^-" + check::format_number(tail_exponent()) +
                    ", so m_n diverges)",
                n);
  if (!(n > -low_frequency_exponent() - 1.0))
    check::fail("moment order n", "-",
                "> " + check::format_number(-low_frequency_exponent() - 1.0) + " (the " + name() +
                    " spectrum is ~omega^" + check::format_number(low_frequency_exponent()) +
                    " near omega = 0, so m_n diverges)",
                n);
  const double value = compute_moment(n);
  if (!std::isfinite(value))
    throw NumericalError("moment m_" + check::format_number(n) + " of the " + name() +
                         " spectrum is not finite");
  return value;
}

double Spectrum::peak_frequency() const { return compute_peak_frequency(); }

std::pair<double, double> Spectrum::support() const { return {0.0, inf}; }

double Spectrum::low_frequency_exponent() const { return inf; }

double Spectrum::compute_moment(double n) const { return integrate_numerically(n, 1); }

double Spectrum::compute_peak_frequency() const {
  const auto [lo, hi] = support();
  const double a = std::max(lo, 1e-3);
  const double b = std::isinf(hi) ? 1e2 : hi;
  return detail::find_maximum([this](double w) { return evaluate(w); }, a, b, 4000);
}

std::vector<double> Spectrum::breakpoints() const { return {compute_peak_frequency()}; }

double Spectrum::integrate_numerically(double n, int power) const {
  const auto [lo, hi] = support();
  std::vector<double> cuts;
  for (double b : breakpoints())
    if (b > lo && b < hi) cuts.push_back(b);
  std::sort(cuts.begin(), cuts.end());
  auto integrand = [&](double w) {
    if (w <= 0.0) return 0.0;
    const double s = evaluate(w);
    if (s == 0.0) return 0.0;
    return std::pow(w, n) * (power == 1 ? s : std::pow(s, power));
  };
  QuadratureOptions options;
  options.relative_tolerance = 1e-13;
  double total = 0.0;
  double error = 0.0;
  bool converged = true;
  auto add = [&](const QuadratureResult& r) {
    total += r.value;
    error += r.error_estimate;
    converged = converged && r.converged;
  };
  double left = lo;
  for (double cut : cuts) {
    add(integrate(integrand, left, cut, options));
    left = cut;
  }
  if (std::isinf(hi)) {
    // The finite part up to a few times the last cut, then the mapped tail.
    const double tail_start = std::max(3.0 * left, left + 1e-3);
    add(integrate(integrand, left, tail_start, options));
    add(integrate_to_infinity(integrand, tail_start, options));
  } else {
    add(integrate(integrand, left, hi, options));
  }
  if (!converged && error > 1e-9 * std::abs(total))
    throw NumericalError("numerical moment m_" + check::format_number(n) + " of the " + name() +
                         " spectrum did not converge (error estimate " + check::format_number(error) + ")");
  return total;
}

double Spectrum::peakedness_integral() const { return integrate_numerically(1.0, 2); }

SeaStateParameters Spectrum::parameters() const {
  SeaStateParameters out;
  for (int n = -1; n <= 4; ++n) {
    if (has_moment(n)) {
      out.moments[static_cast<std::size_t>(n + 1)] = moment(n);
    } else {
      out.notes.push_back("m" + std::string(n < 0 ? "_" : "") + std::to_string(std::abs(n)) +
                          " diverges for the " + name() + " spectrum (tail omega^-" +
                          check::format_number(tail_exponent()) + ")");
    }
  }
  const auto m = [&](int n) { return out.moment(n); };
  if (!m(0)) throw InvalidArgument("the " + name() + " spectrum has no finite m0");
  const double m0 = *m(0);
  out.set_moment_parameters();
  out.tp = two_pi / peak_frequency();
  out.qp = 2.0 * peakedness_integral() / (m0 * m0);
  return out;
}

}  // namespace nami::spectra
