#include "nami/buoy/preprocess.hpp"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>

#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"

namespace nami::buoy {

std::vector<double> integrate_heave_acceleration(std::span<const double> acceleration, double time_step,
                                                 double cutoff_hz) {
  check::positive(time_step, "time_step", "s");
  check::positive(cutoff_hz, "cutoff_hz", "Hz");
  if (acceleration.size() < 4) check::fail("acceleration samples", "-", ">= 4", static_cast<double>(acceleration.size()));
  check::all_finite(acceleration, "acceleration", "m/s^2");
  const std::size_t n = acceleration.size();
  std::vector<double> x(acceleration.begin(), acceleration.end());
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, x);
  const double df = 1.0 / (static_cast<double>(n) * time_step);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t j = k <= n / 2 ? k : n - k;  // |frequency index|
    const double f = static_cast<double>(j) * df;
    double gain = 0.0;
    if (f >= 2.0 * cutoff_hz) gain = 1.0;
    else if (f > cutoff_hz) gain = 0.5 * (1.0 - std::cos(pi * (f - cutoff_hz) / cutoff_hz));
    const double omega = two_pi * f;
    spectrum[k] = gain > 0.0 ? -spectrum[k] * gain / (omega * omega) : std::complex<double>(0.0, 0.0);
  }
  std::vector<double> heave;
  fft.inv(heave, spectrum);
  heave.resize(n);
  return heave;
}

Slopes gimbal_slopes(std::span<const double> a, std::span<const double> b, std::span<const double> heading,
                          const GimbalCalibration& c) {
  check::finite(c.gain_a, "gain_a", "rad/unit");
  check::finite(c.gain_b, "gain_b", "rad/unit");
  if (c.gain_a == 0.0) check::fail("gain_a", "rad/unit", "!= 0", c.gain_a);
  if (c.gain_b == 0.0) check::fail("gain_b", "rad/unit", "!= 0", c.gain_b);
  check::finite(c.offset_a, "offset_a", "unit");
  check::finite(c.offset_b, "offset_b", "unit");
  check::finite(c.declination, "declination", "rad");
  check::same_size(a.size(), b.size(), "potentiometer_a", "potentiometer_b");
  check::same_size(a.size(), heading.size(), "potentiometer_a", "heading");
  check::all_finite(a, "potentiometer_a", "unit");
  check::all_finite(b, "potentiometer_b", "unit");
  check::all_finite(heading, "heading", "rad");
  // The potentiometers give the tilts about the buoy's axes; the rotation to the earth frame by the
  // true heading psi + declination is the one of buoy-frame tilts (buoy_records.hpp).
  std::vector<double> tilt_x(a.size()), tilt_y(a.size()), psi(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    tilt_x[i] = c.gain_a * (a[i] - c.offset_a);
    tilt_y[i] = c.gain_b * (b[i] - c.offset_b);
    if (!(std::abs(tilt_x[i]) < 0.5 * pi && std::abs(tilt_y[i]) < 0.5 * pi))
      check::fail("gimbal tilt", "rad", "in (-pi/2, pi/2)", std::abs(tilt_x[i]) > std::abs(tilt_y[i]) ? tilt_x[i] : tilt_y[i]);
    psi[i] = heading[i] + c.declination;
  }
  return earth_frame_slopes(tilt_x, tilt_y, psi);
}

void apply_gimbal(Record& r, const GimbalCalibration& c) {
  for (const char* name : {"gimbal_a", "gimbal_b", "heading_deg"})
    if (!r.auxiliary.count(name))
      throw InvalidArgument(std::string("the gimbal buoy record needs the series '") + name +
                            "' (potentiometers a, b and the compass heading [deg])");
  std::vector<double> heading = r.auxiliary.at("heading_deg");
  for (double& h : heading) h *= deg_to_rad;
  Slopes s = gimbal_slopes(r.auxiliary.at("gimbal_a"), r.auxiliary.at("gimbal_b"), heading, c);
  r.channels.push_back({ChannelKind::slope_x, 0.0, 0.0, 0.0, 0.0, "slope_x"});
  r.samples.push_back(std::move(s.east));
  r.channels.push_back({ChannelKind::slope_y, 0.0, 0.0, 0.0, 0.0, "slope_y"});
  r.samples.push_back(std::move(s.north));
  for (const char* name : {"gimbal_a", "gimbal_b", "heading_deg"}) r.auxiliary.erase(name);
}

}  // namespace nami::buoy
