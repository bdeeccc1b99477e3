#include "nami/buoy/buoy_response.hpp"

#include <cmath>

#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/waves/dispersion.hpp"
#include "nami/waves/pressure_transfer.hpp"

namespace nami::buoy {

namespace {

// sinh k(h - d) / sinh kh = e^{-kd} (1 - e^{-2k(h-d)}) / (1 - e^{-2kh}), finite for any kh; its
// long-wave limit is (h - d)/h (1 in deep water).
double sinh_ratio(double k, double depth, double d) {
  if (std::isinf(depth)) return std::exp(-k * d);
  if (k == 0.0) return (depth - d) / depth;
  return std::exp(-k * d) * std::expm1(-2.0 * k * (depth - d)) / std::expm1(-2.0 * k * depth);
}

}  // namespace

void BuoyMotionModel::validate(const Environment& environment) const {
  environment.validate();
  check::positive(natural_period, "natural_period", "s");
  check::non_negative(damping, "damping", "1/s");
  check::in_range(added_mass_ratio, 0.0, 1.0, "added_mass_ratio", "-");
  check::non_negative(draft, "draft", "m");
  if (!environment.is_deep() && !(draft < environment.depth))
    check::fail("draft", "m", "< depth = " + check::format_number(environment.depth), draft);
}

double BuoyMotionModel::natural_frequency() const { return two_pi / natural_period; }
double BuoyMotionModel::damping_ratio() const { return damping / natural_frequency(); }

std::complex<double> paper_response(const BuoyMotionModel& m, double omega, const Environment& env) {
  m.validate(env);
  check::non_negative(omega, "omega", "rad/s");
  const double k = omega > 0.0 ? waves::wavenumber(omega, env.depth, env.g) : 0.0;
  const double w0 = m.natural_frequency(), mu = m.damping, alpha = m.added_mass_ratio;
  const double cosh_r = waves::pressure_response_factor(k, env.depth, -m.draft);  // cosh k(h-d)/cosh kh
  const double sinh_r = sinh_ratio(k, env.depth, m.draft);
  const std::complex<double> forcing(w0 * w0 * cosh_r - alpha * omega * omega * sinh_r,  // eq. 44
                                     2.0 * mu * omega * sinh_r);
  const std::complex<double> oscillator(w0 * w0 - omega * omega, 2.0 * mu * omega);
  return forcing / oscillator;  // eq. 45 (and eq. 50 without the slope's e^{i pi/2})
}

std::complex<double> heave_response(const BuoyMotionModel& m, double omega, const Environment& env) {
  return std::conj(paper_response(m, omega, env));  // e^{+i omega t} -> e^{-i omega t}
}

std::complex<double> pitch_response(const BuoyMotionModel& m, double omega, const Environment& env) {
  return std::conj(paper_response(m, omega, env));
}

SpectrumCorrection correct_spectrum(std::span<const double> omega, std::span<const double> density,
                                    const std::function<std::complex<double>(double)>& response,
                                    double min_gain) {
  check::strictly_increasing(omega, "omega", "rad/s");
  if (!(omega.front() >= 0.0)) check::fail("omega", "rad/s", ">= 0", omega.front());
  check::same_size(omega.size(), density.size(), "omega", "density");
  check::all_non_negative(density, "density", "spectral density");
  check::positive(min_gain, "min_gain", "-");
  if (!response) throw InvalidArgument("response [-] must be a function, got none");
  SpectrumCorrection c;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const double gain = std::abs(response(omega[i]));
    if (!std::isfinite(gain)) throw NumericalError("response is not finite at omega = " + check::format_number(omega[i]));
    const bool flag = !(gain >= min_gain);
    c.gain.push_back(gain);
    c.flagged.push_back(flag);
    c.density.push_back(flag ? 0.0 : density[i] / (gain * gain));
    c.flagged_count += flag;
  }
  return c;
}

}  // namespace nami::buoy
