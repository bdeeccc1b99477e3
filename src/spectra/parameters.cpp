#include "nami/spectra/parameters.hpp"

#include <cmath>
#include <string>

#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"

namespace nami::spectra {

TabulatedPeak find_tabulated_peak(std::span<const double> omega, std::span<const double> density) {
  check::same_size(omega.size(), density.size(), "omega", "density");
  check::not_empty(omega.size(), "omega");
  TabulatedPeak peak;
  for (std::size_t i = 1; i < density.size(); ++i)
    if (density[i] > density[peak.index]) peak.index = i;
  peak.omega_discrete = omega[peak.index];
  peak.omega_refined = peak.omega_discrete;
  const std::size_t i = peak.index;
  if (i == 0 || i + 1 >= omega.size()) return peak;
  // Vertex of the parabola through the three points around the maximum (non-uniform spacing).
  const double x0 = omega[i - 1], x1 = omega[i], x2 = omega[i + 1];
  const double y0 = density[i - 1], y1 = density[i], y2 = density[i + 1];
  const double numerator = (x1 - x0) * (x1 - x0) * (y1 - y2) - (x1 - x2) * (x1 - x2) * (y1 - y0);
  const double denominator = (x1 - x0) * (y1 - y2) - (x1 - x2) * (y1 - y0);
  if (denominator != 0.0) {
    const double vertex = x1 - 0.5 * numerator / denominator;
    if (vertex > x0 && vertex < x2) peak.omega_refined = vertex;
  }
  return peak;
}

void SeaStateParameters::set_moment_parameters() {
  const auto m = [&](int n) { return moment(n); };
  const double m0 = *m(0);
  hs = 4.0 * std::sqrt(m0);  // eq. 5
  if (m(1)) tm01 = two_pi * m0 / *m(1);
  if (m(2)) tm02 = two_pi * std::sqrt(m0 / *m(2));
  if (m(-1)) tm_10 = two_pi * *m(-1) / m0;
  if (m(2) && m(4)) epsilon = std::sqrt(std::max(0.0, 1.0 - *m(2) * *m(2) / (m0 * *m(4))));
  if (m(1) && m(2)) {
    delta2 = (m0 * *m(2) - *m(1) * *m(1)) / (m0 * *m(2));
    nu = std::sqrt(std::max(0.0, m0 * *m(2) / (*m(1) * *m(1)) - 1.0));
  }
}

SeaStateParameters parameters_from_table(std::span<const double> omega, std::span<const double> density,
                                         std::optional<double> tail_exponent) {
  check::strictly_increasing(omega, "omega", "rad/s");
  check::same_size(omega.size(), density.size(), "omega", "density");
  check::all_non_negative(density, "density", "m^2 s/rad");
  if (omega.size() < 2) check::fail("omega", "rad/s", "a grid of at least 2 points", "1 point");
  if (!(omega.front() > 0.0)) check::fail("omega[0]", "rad/s", "> 0", omega.front());
  if (tail_exponent) check::greater_than(*tail_exponent, 1.0, "tail_exponent", "-");

  const std::size_t N = omega.size();
  const double wN = omega[N - 1], sN = density[N - 1];
  auto trapezoid_moment = [&](double n, int power) {
    double sum = 0.0;
    double previous = std::pow(omega[0], n) * std::pow(density[0], power);
    for (std::size_t i = 1; i < N; ++i) {
      const double current = std::pow(omega[i], n) * std::pow(density[i], power);
      sum += 0.5 * (current + previous) * (omega[i] - omega[i - 1]);
      previous = current;
    }
    return sum;
  };

  SeaStateParameters out;
  for (int n = -1; n <= 4; ++n) {
    double value = trapezoid_moment(n, 1);
    if (tail_exponent) {
      const double p = *tail_exponent;
      if (!(n < p - 1.0)) {
        out.notes.push_back("m" + std::string(n < 0 ? "_" : "") + std::to_string(std::abs(n)) +
                            " diverges with the declared tail omega^-" + check::format_number(p));
        continue;
      }
      value += sN * std::pow(wN, n + 1) / (p - n - 1.0);  // integral of sN (w/wN)^-p w^n from wN
    }
    out.moments[static_cast<std::size_t>(n + 1)] = value;
  }
  const double m0 = *out.moments[1];
  if (!(m0 > 0.0)) check::fail("density", "m^2 s/rad", "not identically zero (m0 > 0)", m0);
  out.set_moment_parameters();
  const TabulatedPeak peak = find_tabulated_peak(omega, density);
  out.tp = two_pi / peak.omega_refined;
  out.tp_discrete = two_pi / peak.omega_discrete;
  double peakedness = trapezoid_moment(1.0, 2);
  if (tail_exponent) peakedness += sN * sN * wN * wN / (2.0 * *tail_exponent - 2.0);
  out.qp = 2.0 * peakedness / (m0 * m0);
  return out;
}

}  // namespace nami::spectra
