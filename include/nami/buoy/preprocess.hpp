// Turning raw sensor series into wave channels before spectral analysis.
#pragma once

#include <span>
#include <vector>

#include "nami/buoy/buoy_records.hpp"
#include "nami/buoy/record.hpp"

namespace nami::buoy {

/// Heave from heave acceleration by double integration in the frequency domain (Tokuda & Eguchi
/// eqs. 6-8: a_n = -a'_n / omega_n^2) with a high-pass: components below f_cut [Hz] are removed,
/// those between f_cut and 2 f_cut are tapered by a half cosine, because the 1/omega^2 gain would
/// amplify the accelerometer's low-frequency drift and noise. The mean is removed.
std::vector<double> integrate_heave_acceleration(std::span<const double> acceleration, double time_step,
                                                 double cutoff_hz);

/// Calibration of the gimbal buoy (section 3.2): potentiometer readings v [V or counts] give the
/// tilt angles of the buoy-A plate about the buoy-frame axes, angle = gain (v - offset) [rad],
/// and the slopes along the buoy x and y axes are tan(angle).
struct GimbalCalibration {
  double gain_a = 1.0;    ///< potentiometer a (slope along the buoy x axis) [rad per unit]
  double offset_a = 0.0;  ///< reading of a at zero tilt [unit]
  double gain_b = 1.0;    ///< potentiometer b (slope along the buoy y axis) [rad per unit]
  double offset_b = 0.0;  ///< [unit]
  double declination = 0.0;  ///< magnetic declination added to the compass heading [rad], east positive
};

/// Slopes from the two gimbal potentiometers rotated from the buoy frame to east / north by the
/// compass heading psi(t) of the buoy's +y axis (clockwise from magnetic north [rad], varying in
/// time; the paper sets the compass to read north when +y points north): earth_frame_slopes
/// (buoy_records.hpp) of the tilts gain (v - offset) at the true heading psi + declination.
Slopes gimbal_slopes(std::span<const double> potentiometer_a, std::span<const double> potentiometer_b,
                          std::span<const double> heading, const GimbalCalibration& calibration);

/// Replaces the auxiliary series gimbal_a, gimbal_b and heading_deg [deg] of a record by slope_x
/// and slope_y channels at the origin.
void apply_gimbal(Record& record, const GimbalCalibration& calibration);

}  // namespace nami::buoy
