#include "nami/hydro/model_test.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/direction.hpp"
#include "nami/waves/dispersion.hpp"

namespace nami::hydro {

namespace {

void check_record(std::span<const double> time, std::span<const double> values, std::string_view name) {
  check::strictly_increasing(time, "time", "s");
  check::same_size(time.size(), values.size(), "time", name);
  check::all_finite(values, name, "SI");
}

// Up-crossings of the level `mean` with hysteresis (a Schmitt trigger): armed when the record falls below
// mean - band, a crossing is the last upward pass through the mean before the record rises above
// mean + band. Each crossing is then located by a least-squares line through the samples within +-T/8 of
// it (re-centred once): near a zero crossing the sinusoid is odd about it, so the line crosses at the right
// time while the noise of ~T/(4 dt) samples averages out.
std::vector<double> up_crossings(std::span<const double> time, std::span<const double> x, double mean, double band,
                                 double period) {
  std::vector<double> out;
  bool armed = false;
  double candidate = std::numeric_limits<double>::quiet_NaN();
  const double half_window = period / 8.0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double v = x[i] - mean, v0 = x[i - 1] - mean;
    if (v < -band) {
      armed = true;
      candidate = std::numeric_limits<double>::quiet_NaN();
    }
    if (armed && v0 < 0.0 && v >= 0.0) candidate = time[i - 1] + (time[i] - time[i - 1]) * (-v0) / (v - v0);
    if (!(armed && v > band && std::isfinite(candidate))) continue;
    armed = false;
    double crossing = candidate;
    bool located = true;
    for (int pass = 0; pass < 2 && located; ++pass) {
      const auto lo = std::lower_bound(time.begin(), time.end(), crossing - half_window) - time.begin();
      const auto hi = std::upper_bound(time.begin(), time.end(), crossing + half_window) - time.begin();
      double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
      for (auto j = lo; j < hi; ++j) {
        const double dt = time[j] - crossing, dv = x[j] - mean;
        n += 1;
        st += dt;
        sv += dv;
        stt += dt * dt;
        stv += dt * dv;
      }
      const double det = n * stt - st * st;
      if (n < 3 || !(det > 0.0)) break;  // too few samples: keep the interpolated crossing
      const double slope = (n * stv - st * sv) / det;
      const double intercept = (sv - slope * st) / n;
      located = slope > 0.0 && std::abs(intercept / slope) < half_window;
      if (located) crossing -= intercept / slope;
    }
    if (located) out.push_back(crossing);
  }
  return out;
}

}  // namespace

SinusoidFit fit_sinusoid(std::span<const double> time, std::span<const double> values, double omega) {
  check::positive(omega, "omega", "rad/s");
  check_record(time, values, "values");
  if (time.size() < 4) check::fail("record length", "samples", ">= 4 (three parameters and a residual)", static_cast<double>(time.size()));
  const double duration = time.back() - time.front();
  const double period = two_pi / omega;
  if (!(duration >= period))
    check::fail("record duration", "s", ">= one wave period " + check::format_number(period) + " s", duration);

  // Normal equations of the basis (1, cos omega t, sin omega t), accumulated as sums.
  double n = 0, sc = 0, ss = 0, scc = 0, sss = 0, scs = 0, sx = 0, sxc = 0, sxs = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    const double c = std::cos(omega * time[i]), s = std::sin(omega * time[i]), x = values[i];
    n += 1;
    sc += c;
    ss += s;
    scc += c * c;
    sss += s * s;
    scs += c * s;
    sx += x;
    sxc += x * c;
    sxs += x * s;
  }
  Eigen::Matrix3d normal;
  normal << n, sc, ss, sc, scc, scs, ss, scs, sss;
  const Eigen::Vector3d rhs(sx, sxc, sxs);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(normal, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = eigen.eigenvalues();  // ascending
  if (!(ev(0) > 1e-12 * ev(2)))
    throw NumericalError("fit_sinusoid: the samples do not determine a sinusoid of omega " + check::format_number(omega) +
                         " rad/s (the sampling aliases it)");
  const Eigen::Matrix3d inverse = normal.inverse();
  const Eigen::Vector3d p = inverse * rhs;

  double rss = 0.0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    const double r = values[i] - (p(0) + p(1) * std::cos(omega * time[i]) + p(2) * std::sin(omega * time[i]));
    rss += r * r;
  }
  const double dof = static_cast<double>(time.size()) - 3.0;
  const double s2 = rss / dof;
  const Eigen::Matrix3d cov = s2 * inverse;

  SinusoidFit fit;
  fit.omega = omega;
  fit.mean = p(0);
  fit.complex_amplitude = {p(1), p(2)};
  fit.amplitude = std::abs(fit.complex_amplitude);
  fit.phase = std::arg(fit.complex_amplitude);
  fit.residual_rms = std::sqrt(s2);
  fit.mean_standard_error = std::sqrt(cov(0, 0));
  fit.samples = time.size();
  fit.cycles = duration / period;
  const double a = p(1), b = p(2), A2 = a * a + b * b;
  if (A2 > 0.0) {
    // First-order propagation of the covariance of (a, b) to |X| and arg X.
    fit.amplitude_standard_error = std::sqrt((a * a * cov(1, 1) + 2 * a * b * cov(1, 2) + b * b * cov(2, 2)) / A2);
    fit.phase_standard_error = std::sqrt((b * b * cov(1, 1) - 2 * a * b * cov(1, 2) + a * a * cov(2, 2)) / (A2 * A2));
  } else {
    fit.amplitude_standard_error = std::sqrt(0.5 * (cov(1, 1) + cov(2, 2)));
    fit.phase_standard_error = pi;
  }
  return fit;
}

double phase_lead(std::complex<double> a, std::complex<double> b) {
  if (!(std::isfinite(a.real()) && std::isfinite(a.imag()) && std::abs(a) > 0.0))
    check::fail("a", "-", "a finite non-zero complex amplitude", std::abs(a));
  if (!(std::isfinite(b.real()) && std::isfinite(b.imag()) && std::abs(b) > 0.0))
    check::fail("b", "-", "a finite non-zero complex amplitude", std::abs(b));
  return std::arg(b / a);
}

TimeShiftPhase time_shift_phase(std::span<const double> time, std::span<const double> a, std::span<const double> b,
                                double period, double hysteresis) {
  check::positive(period, "period", "s");
  check::in_range(hysteresis, 0.0, 0.9, "hysteresis", "-");
  check_record(time, a, "a");
  check_record(time, b, "b");
  const double omega = two_pi / period;
  const auto fa = fit_sinusoid(time, a, omega);
  const auto fb = fit_sinusoid(time, b, omega);
  // The band is at least 3 residual standard deviations, so that noise alone rarely re-arms the detector.
  const auto ca = up_crossings(time, a, fa.mean, std::max(hysteresis * fa.amplitude, 3 * fa.residual_rms), period);
  const auto cb = up_crossings(time, b, fb.mean, std::max(hysteresis * fb.amplitude, 3 * fb.residual_rms), period);
  double sum_sin = 0.0, sum_cos = 0.0;
  int waves = 0;
  for (double ta : ca) {
    // The nearest up-crossing of b (within one period).
    double best = std::numeric_limits<double>::infinity();
    for (double tb : cb)
      if (std::abs(tb - ta) < std::abs(best)) best = tb - ta;
    if (!(std::abs(best) <= period)) continue;
    const double phase = wrap_pi(two_pi * best / period);
    sum_sin += std::sin(phase);
    sum_cos += std::cos(phase);
    ++waves;
  }
  if (waves < 2)
    throw NumericalError("time_shift_phase: only " + std::to_string(waves) +
                         " up-crossings could be paired between the records (need 2 or more waves)");
  TimeShiftPhase out;
  out.phase = std::atan2(sum_sin, sum_cos);
  out.time_shift = out.phase * period / two_pi;
  const double resultant = std::hypot(sum_sin, sum_cos) / waves;
  out.phase_spread = std::sqrt(std::max(0.0, -2.0 * std::log(std::min(1.0, resultant))));
  out.waves = waves;
  return out;
}

double shallow_water_factor(double omega, const Environment& environment) {
  environment.validate();
  check::positive(omega, "omega", "rad/s");
  const double k = waves::wavenumber(omega, environment.depth, environment.g);
  return waves::group_velocity_ratio(k, environment.depth);
}

double drift_coefficient(double mean_force, double wave_height, double loaded_width, double omega,
                         const Environment& environment) {
  check::finite(mean_force, "mean_force", "N");
  check::positive(wave_height, "wave_height", "m");
  check::positive(loaded_width, "loaded_width", "m");
  const double n = shallow_water_factor(omega, environment);
  const double amplitude = 0.5 * wave_height;
  return mean_force / (n * environment.rho * environment.g * amplitude * amplitude * loaded_width);
}

double drift_force(double coefficient, double wave_height, double loaded_width, double omega,
                   const Environment& environment) {
  check::finite(coefficient, "coefficient", "-");
  check::positive(wave_height, "wave_height", "m");
  const double amplitude = 0.5 * wave_height;
  return drift_force_per_amplitude_squared(coefficient, loaded_width, omega, environment) * amplitude * amplitude;
}

double drift_force_per_amplitude_squared(double coefficient, double loaded_width, double omega,
                                         const Environment& environment) {
  check::finite(coefficient, "coefficient", "-");
  check::positive(loaded_width, "loaded_width", "m");
  return shallow_water_factor(omega, environment) * environment.rho * environment.g * loaded_width * coefficient;
}

double phase_difference_coefficient(double heave_phase_lead, double surge_phase_lead) {
  check::finite(heave_phase_lead, "heave_phase_lead", "rad");
  check::finite(surge_phase_lead, "surge_phase_lead", "rad");
  const double c = std::cos(heave_phase_lead - surge_phase_lead);
  return c * c;
}

RegularWaveReduction reduce_regular_wave_test(const RegularWaveTest& test, const ReductionOptions& options) {
  options.environment.validate();
  check::positive(test.period, "period", "s");
  check_record(test.time, test.wave, "wave");
  std::set<std::string> names;
  for (const Channel& c : test.channels) {
    if (c.name.empty()) throw InvalidArgument("every channel must have a name, got an empty one");
    if (!names.insert(c.name).second) throw InvalidArgument("channel names must be unique, got '" + c.name + "' twice");
    check_record(test.time, c.values, c.name);
  }
  auto find = [&](const std::string& role, const std::string& name) -> const Channel* {
    if (name.empty()) return nullptr;
    for (const Channel& c : test.channels)
      if (c.name == name) return &c;
    std::string known;
    for (const Channel& c : test.channels) known += std::string(known.empty() ? "" : ", ") + c.name;
    throw InvalidArgument(role + " channel '" + name + "' not found; the channels are: " + known);
  };
  const Channel* heave = find("heave", options.heave);
  const Channel* surge = find("surge", options.surge);
  const Channel* force = find("drift force", options.drift_force);
  if (options.loaded_width) check::positive(*options.loaded_width, "loaded_width", "m");

  RegularWaveReduction r;
  r.name = test.name;
  r.period = test.period;
  r.omega = two_pi / test.period;
  r.wave = fit_sinusoid(test.time, test.wave, r.omega);
  if (!(r.wave.amplitude > 3.0 * r.wave.amplitude_standard_error))
    throw NumericalError("the wave record of '" + test.name + "' has no clear sinusoid at T = " +
                         check::format_number(test.period) + " s (amplitude " + check::format_number(r.wave.amplitude) +
                         " m within 3 standard errors of 0)");
  r.wave_height = 2.0 * r.wave.amplitude;
  r.shallow_water_factor = shallow_water_factor(r.omega, options.environment);
  for (const Channel& c : test.channels) {
    ChannelReduction cr;
    cr.name = c.name;
    cr.quantity = c.quantity;
    cr.fit = fit_sinusoid(test.time, c.values, r.omega);
    cr.response_amplitude_operator = cr.fit.amplitude / r.wave.amplitude;
    cr.phase_lead_over_wave = cr.fit.amplitude > 0.0 ? phase_lead(cr.fit.complex_amplitude, r.wave.complex_amplitude) : 0.0;
    r.channels.push_back(cr);
  }
  auto fit_of = [&](const Channel* c) -> const SinusoidFit& {
    for (const auto& cr : r.channels)
      if (cr.name == c->name) return cr.fit;
    throw NumericalError("reduce_regular_wave_test: channel lost (unreachable)");
  };
  if (heave && surge) {
    // eps = eps_y - eps_x = lead of heave over surge (section 4.2).
    const auto& fy = fit_of(heave);
    const auto& fx = fit_of(surge);
    if (fy.amplitude > 0.0 && fx.amplitude > 0.0) {
      r.heave_surge_phase = phase_lead(fy.complex_amplitude, fx.complex_amplitude);
      r.phase_difference_coefficient = std::cos(*r.heave_surge_phase) * std::cos(*r.heave_surge_phase);
      if (options.loaded_width)
        r.phase_difference_force = drift_force(*r.phase_difference_coefficient, r.wave_height, *options.loaded_width,
                                               r.omega, options.environment);
    }
    try {
      r.heave_surge_time_shift = time_shift_phase(test.time, heave->values, surge->values, test.period);
    } catch (const NumericalError& e) {
      r.notes.push_back(std::string("time-shift method (eq. 4.2) not applied: ") + e.what());
    }
  }
  if (force) {
    const auto& ff = fit_of(force);
    r.drift_force_channel = force->name;
    r.mean_drift_force = ff.mean;
    r.mean_drift_force_standard_error = ff.mean_standard_error;
    if (options.loaded_width) {
      r.drift_coefficient =
          drift_coefficient(ff.mean, r.wave_height, *options.loaded_width, r.omega, options.environment);
      // C_D = F / (n rho g A^2 l): the errors of the mean force and of the wave amplitude A, to first order.
      const double from_force = drift_coefficient(ff.mean_standard_error, r.wave_height, *options.loaded_width,
                                                  r.omega, options.environment);
      const double from_wave = 2.0 * *r.drift_coefficient * r.wave.amplitude_standard_error / r.wave.amplitude;
      r.drift_coefficient_standard_error = std::hypot(from_force, from_wave);
    } else {
      r.notes.push_back("no loaded width l: C_D (eq. 4.1) and F_S (eq. 4.4) not computed");
    }
  }
  return r;
}

std::vector<MaximumRow> maxima(std::span<const RegularWaveReduction> reductions) {
  check::not_empty(reductions.size(), "reductions");
  std::vector<MaximumRow> rows;
  for (const auto& first : reductions.front().channels) {
    const bool drift = first.name == reductions.front().drift_force_channel;
    MaximumRow best;
    best.channel = first.name;
    best.quantity = first.quantity;
    best.measure = drift ? "mean drift force" : "amplitude";
    bool found = false;
    for (const auto& r : reductions) {
      for (const auto& c : r.channels) {
        if (c.name != first.name) continue;
        const double value = drift ? r.mean_drift_force.value_or(-std::numeric_limits<double>::infinity())
                                   : c.fit.amplitude;
        if (!found || value > best.value) {
          best.value = value;
          best.wave_height = r.wave_height;
          best.period = r.period;
          best.test = r.name;
          found = true;
        }
      }
    }
    rows.push_back(best);
  }
  return rows;
}

std::vector<MaximumRow> to_prototype(std::span<const MaximumRow> rows, const FroudeScaling& scaling) {
  std::vector<MaximumRow> out(rows.begin(), rows.end());
  for (auto& row : out) {
    row.value = scaling.to_prototype(row.value, row.quantity);
    row.wave_height = scaling.to_prototype(row.wave_height, ScaledQuantity::length);
    row.period = scaling.to_prototype(row.period, ScaledQuantity::time);
  }
  return out;
}

}  // namespace nami::hydro
