#include "nami/simulate/sea.hpp"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <limits>
#include "nami/simulate/random.hpp"

#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/waves/dispersion.hpp"
#include "nami/waves/pressure_transfer.hpp"

namespace nami::simulate {

namespace {

using complex = std::complex<double>;

// Smallest n >= minimum whose prime factors are 2, 3 and 5 (fast FFT sizes).
std::size_t fast_fft_size(std::size_t minimum) {
  for (std::size_t n = std::max<std::size_t>(minimum, 2);; ++n) {
    std::size_t m = n;
    for (std::size_t p : {2u, 3u, 5u})
      while (m % p == 0) m /= p;
    if (m == 1) return n;
  }
}

void validate(const SeaOptions& o) {
  check::positive(o.duration, "duration", "s");
  check::positive(o.time_step, "time_step", "s");
  check::non_negative(o.omega_min, "omega_min", "rad/s");
  check::non_negative(o.omega_max, "omega_max", "rad/s");
  if (o.omega_max > 0.0 && !(o.omega_max > o.omega_min))
    check::fail("omega_max", "rad/s", "> omega_min = " + check::format_number(o.omega_min), o.omega_max);
  if (!o.directions.empty()) check::strictly_increasing(o.directions, "directions", "rad");
  if (o.duration / o.time_step > 1e9) check::fail("duration / time_step", "-", "<= 1e9 samples", o.duration / o.time_step);
}

// Ratios of hyperbolic functions written with e^{-2kh} so that they stay finite for large kh:
// cosh k(h+z) / cosh kh, sinh k(h+z) / sinh kh, cosh k(h+z) / sinh kh, and coth kh.
struct DepthRatios {
  double cosh_cosh, sinh_sinh, cosh_sinh, coth;
};
DepthRatios depth_ratios(double k, double depth, double z) {
  const double decay = std::exp(k * z);
  if (std::isinf(depth)) return {decay, decay, decay, 1.0};
  const double a = std::exp(-2.0 * k * (depth + z)), b = std::exp(-2.0 * k * depth);
  return {decay * (1.0 + a) / (1.0 + b), decay * (1.0 - a) / (1.0 - b), decay * (1.0 + a) / (1.0 - b),
          (1.0 + b) / (1.0 - b)};
}

double checked_depth_coordinate(const Environment& env, double z) {
  env.validate();
  check::finite(z, "z", "m");
  if (!(z <= 0.0) || (!env.is_deep() && !(z >= -env.depth)))
    check::fail("z", "m", "in [-depth, 0] (below the still water level)", z);
  return z;
}

}  // namespace

std::string_view to_string(AmplitudeMethod method) {
  return method == AmplitudeMethod::random_phase ? "random-phase" : "random-amplitude";
}

AmplitudeMethod amplitude_method_from_string(std::string_view text) {
  if (text == "random-phase" || text == "random_phase") return AmplitudeMethod::random_phase;
  if (text == "random-amplitude" || text == "random_amplitude") return AmplitudeMethod::random_amplitude;
  check::fail("method", "-", "random-phase or random-amplitude", text);
}

double WaveComponents::variance() const {
  double sum = 0.0;
  for (const auto& a : amplitude) sum += 0.5 * std::norm(a);
  return sum;
}

WaveComponents discretise(const spectra::Spectrum& spectrum, const spectra::Spreading& spreading,
                          double mean_direction, const Environment& environment, const SeaOptions& options) {
  validate(options);
  environment.validate();
  check::finite(mean_direction, "mean_direction", "rad");
  WaveComponents sea;
  sea.environment = environment;
  sea.time_step = options.time_step;
  sea.fft_size = fast_fft_size(static_cast<std::size_t>(std::ceil(options.duration / options.time_step - 1e-9)));
  const double d_omega = two_pi / (static_cast<double>(sea.fft_size) * options.time_step);
  const double nyquist = pi / options.time_step;
  const auto [support_lo, support_hi] = spectrum.support();
  const double lo = std::max(options.omega_min, support_lo);
  const double hi = std::min({options.omega_max > 0.0 ? options.omega_max : nyquist, support_hi, nyquist});

  std::vector<double> relative;
  for (double d : options.directions) relative.push_back(d - mean_direction);
  SeededRandom random(options.seed);
  for (std::size_t j = 1; j < sea.fft_size / 2; ++j) {
    const double omega = static_cast<double>(j) * d_omega;
    if (omega < lo || omega > hi) continue;
    const double s = spectrum.density(omega);
    if (!(s > 0.0)) continue;
    const double k = waves::wavenumber(omega, environment.depth, environment.g);
    std::vector<double> weights{1.0};
    if (!options.directions.empty()) weights = spreading.weights(relative, omega);
    for (std::size_t l = 0; l < weights.size(); ++l) {
      // Variance of the component: E(omega, theta) d omega d theta = S d omega w_l.
      const double variance = s * d_omega * weights[l];
      complex a;
      if (options.method == AmplitudeMethod::random_phase) {
        a = std::polar(std::sqrt(2.0 * variance), two_pi * random.uniform());
      } else {
        const double x = random.normal(), y = random.normal();
        a = std::sqrt(variance) * complex(x, y);
      }
      if (weights[l] == 0.0) continue;
      sea.index.push_back(j);
      sea.omega.push_back(omega);
      sea.wavenumber.push_back(k);
      sea.direction.push_back(options.directions.empty() ? mean_direction : options.directions[l]);
      sea.amplitude.push_back(a);
    }
  }
  if (sea.index.empty())
    throw InvalidArgument("the sea has no components: the spectrum vanishes on the frequency grid between " +
                          check::format_number(lo) + " and " + check::format_number(hi) + " rad/s");
  return sea;
}

WaveComponents discretise(const spectra::Spectrum& spectrum, double direction, const Environment& environment,
                          const SeaOptions& options) {
  SeaOptions long_crested = options;
  long_crested.directions.clear();
  return discretise(spectrum, spectra::LongCrested{}, direction, environment, long_crested);
}

Record record(const WaveComponents& sea, std::span<const Sensor> sensors, std::size_t samples) {
  if (samples == 0 || samples > sea.fft_size)
    check::fail("samples", "-", "in [1, " + std::to_string(sea.fft_size) + "] (the sea's FFT size)",
                static_cast<double>(samples));
  Record out;
  out.time_step = sea.time_step;
  out.time.resize(samples);
  for (std::size_t n = 0; n < samples; ++n) out.time[n] = static_cast<double>(n) * sea.time_step;
  Eigen::FFT<double> fft;
  std::vector<complex> coefficients(sea.fft_size), synthesis;
  for (const Sensor& sensor : sensors) {
    check::finite(sensor.x, sensor.name + " x", "m");
    check::finite(sensor.y, sensor.name + " y", "m");
    if (!sensor.transfer) throw InvalidArgument("sensor '" + sensor.name + "' has no transfer function");
    std::fill(coefficients.begin(), coefficients.end(), complex(0.0, 0.0));
    for (std::size_t c = 0; c < sea.index.size(); ++c) {
      const double th = sea.direction[c], k = sea.wavenumber[c];
      const double phase = k * (sensor.x * std::cos(th) + sensor.y * std::sin(th));
      coefficients[sea.index[c]] +=
          sea.amplitude[c] * sensor.transfer(sea.omega[c], k, th) * std::polar(1.0, phase);
    }
    // s(t_n) = Re{ sum_j C_j exp(-i omega_j t_n) } = Re{ sum_j C_j exp(-2 pi i j n / N) }: a forward DFT.
    fft.fwd(synthesis, coefficients);
    std::vector<double> channel(samples);
    for (std::size_t n = 0; n < samples; ++n) channel[n] = synthesis[n].real();
    out.names.push_back(sensor.name);
    out.units.push_back(sensor.unit);
    out.channels.push_back(std::move(channel));
  }
  return out;
}

Sensor elevation(double x, double y) {
  return {"elevation", "m", x, y, [](double, double, double) { return complex(1.0, 0.0); }};
}
Sensor elevation_velocity(double x, double y) {
  return {"elevation_velocity", "m/s", x, y, [](double w, double, double) { return complex(0.0, -w); }};
}
Sensor heave_acceleration(double x, double y) {
  return {"heave_acceleration", "m/s^2", x, y, [](double w, double, double) { return complex(-w * w, 0.0); }};
}
Sensor slope_x(double x, double y) {
  return {"slope_x", "-", x, y, [](double, double k, double th) { return complex(0.0, k * std::cos(th)); }};
}
Sensor slope_y(double x, double y) {
  return {"slope_y", "-", x, y, [](double, double k, double th) { return complex(0.0, k * std::sin(th)); }};
}
Sensor curvature_xx(double x, double y) {
  return {"curvature_xx", "1/m", x, y,
          [](double, double k, double th) { return complex(-k * k * std::cos(th) * std::cos(th), 0.0); }};
}
Sensor curvature_xy(double x, double y) {
  return {"curvature_xy", "1/m", x, y,
          [](double, double k, double th) { return complex(-k * k * std::cos(th) * std::sin(th), 0.0); }};
}
Sensor curvature_yy(double x, double y) {
  return {"curvature_yy", "1/m", x, y,
          [](double, double k, double th) { return complex(-k * k * std::sin(th) * std::sin(th), 0.0); }};
}

// Surface particle: eta = Re{A e^{i psi}} moves horizontally by Re{i A coth(kh) (cos th, sin th) e^{i psi}}.
Sensor surface_displacement_x(const Environment& env, double x, double y) {
  env.validate();
  const double h = env.depth;
  return {"displacement_x", "m", x, y,
          [h](double, double k, double th) { return complex(0.0, depth_ratios(k, h, 0.0).coth * std::cos(th)); }};
}
Sensor surface_displacement_y(const Environment& env, double x, double y) {
  env.validate();
  const double h = env.depth;
  return {"displacement_y", "m", x, y,
          [h](double, double k, double th) { return complex(0.0, depth_ratios(k, h, 0.0).coth * std::sin(th)); }};
}

Sensor dynamic_pressure(const Environment& env, double z, double x, double y) {
  checked_depth_coordinate(env, z);
  const double rho_g = env.rho * env.g, h = env.depth;
  return {"dynamic_pressure", "Pa", x, y,
          [=](double, double k, double) { return complex(rho_g * depth_ratios(k, h, z).cosh_cosh, 0.0); }};
}
Sensor hung_pressure(const Environment& env, double hang_depth, double x, double y) {
  env.validate();
  waves::hung_pressure_transfer(0.1, env.depth, hang_depth);  // validates D against the depth
  const double rho_g = env.rho * env.g, h = env.depth;
  return {"hung_pressure", "Pa", x, y, [=](double, double k, double) {
            return complex(-rho_g * waves::hung_pressure_transfer(k, h, hang_depth), 0.0);
          }};
}

Sensor velocity_x(const Environment& env, double z, double x, double y) {
  checked_depth_coordinate(env, z);
  const double h = env.depth;
  return {"velocity_x", "m/s", x, y,
          [=](double w, double k, double th) { return complex(w * depth_ratios(k, h, z).cosh_sinh * std::cos(th), 0.0); }};
}
Sensor velocity_y(const Environment& env, double z, double x, double y) {
  checked_depth_coordinate(env, z);
  const double h = env.depth;
  return {"velocity_y", "m/s", x, y,
          [=](double w, double k, double th) { return complex(w * depth_ratios(k, h, z).cosh_sinh * std::sin(th), 0.0); }};
}
Sensor velocity_z(const Environment& env, double z, double x, double y) {
  checked_depth_coordinate(env, z);
  const double h = env.depth;
  return {"velocity_z", "m/s", x, y,
          [=](double w, double k, double) { return complex(0.0, -w * depth_ratios(k, h, z).sinh_sinh); }};
}

}  // namespace nami::simulate
