// The sensor model of directional buoy analysis: every channel of a record is a linear function of
// the wave field with its own transfer function H(omega, k, theta) per unit complex elevation
// amplitude, in the library's convention x(t) = Re{X e^{-i omega t}} (the same transfer functions as
// nami::simulate's sensors, so that simulated records analyse back exactly):
//   elevation 1; heave acceleration -omega^2 (eqs. 6-8); slopes i k (cos, sin);
//   curvatures -k^2 (cos^2, cos sin, sin^2) (eq. 18, corrected: xy ~ cos sin, yy ~ sin^2);
//   Datawell-type surface displacements i coth(kh) (cos, sin); fixed pressure rho g K_p;
//   hung pressure -rho g Tr (eqs. 22-26); orbital velocities (PUV).
// Directions theta are going-to, counter-clockwise from +x (east), radians; x east, y north.
#pragma once

#include <complex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "nami/core/environment.hpp"

namespace nami::buoy {

enum class ChannelKind {
  elevation,           ///< eta [m]
  heave_acceleration,  ///< d^2 eta / dt^2 [m/s^2]
  slope_x,             ///< d eta / dx (east) [-]
  slope_y,             ///< d eta / dy (north) [-]
  curvature_xx,        ///< d^2 eta / dx^2 [1/m]
  curvature_xy,        ///< d^2 eta / dx dy [1/m]
  curvature_yy,        ///< d^2 eta / dy^2 [1/m]
  displacement_x,      ///< horizontal displacement of a surface-following buoy, east [m]
  displacement_y,      ///< same, north [m]
  pressure,            ///< dynamic pressure of a sensor fixed at height z (<= 0) [Pa]
  hung_pressure,       ///< pressure fluctuation of a sensor hung D below a surface-following buoy [Pa]
  velocity_x,          ///< orbital velocity east at depth z [m/s]
  velocity_y,          ///< orbital velocity north at depth z [m/s]
  velocity_z,          ///< vertical orbital velocity at depth z [m/s]
};
std::string_view to_string(ChannelKind kind);
/// Accepts the names of to_string ("slope_x") and their dashed forms ("slope-x").
ChannelKind channel_kind_from_string(std::string_view text);
/// The unit of a channel's samples ("m", "Pa", ...).
std::string_view unit_of(ChannelKind kind);

/// One channel of a record: what it measures and where.
struct Channel {
  ChannelKind kind = ChannelKind::elevation;
  double x = 0.0;           ///< position east of the reference point [m]
  double y = 0.0;           ///< position north [m]
  double z = 0.0;           ///< pressure / velocity sensors: height of the sensor, <= 0 below the still water level [m]
  double hang_depth = 0.0;  ///< hung_pressure: distance D below the buoy [m], 0 < D < depth
  std::string name = {};    ///< label (defaults to the kind's name)
};

/// Throws InvalidArgument when the channel's geometry does not fit the environment.
void validate(const Channel& channel, const Environment& environment);

/// H(omega [rad/s], k [rad/m], theta [rad]) including the phase e^{i k (x cos theta + y sin theta)}
/// of the channel's position. k is the propagating wavenumber of omega in this environment.
std::complex<double> transfer(const Channel& channel, const Environment& environment, double omega, double k,
                              double theta);
/// The same at every direction theta_q given by cos_theta[q] and sin_theta[q], into out[q] (the same values
/// as transfer(), with the depth factor computed once for all directions: the directional estimators' grids).
void transfer_at_directions(const Channel& channel, const Environment& environment, double omega, double k,
                            std::span<const double> cos_theta, std::span<const double> sin_theta,
                            std::span<std::complex<double>> out);

/// H(theta) = a + b cos theta + s sin theta: the transfer function of a first-order kind at the reference point.
struct TransferBasis {
  std::complex<double> a, b, s;
};
/// The basis of a channel at x = y = 0 whose kind is of first order in (cos theta, sin theta): every kind but
/// the curvatures. None for the curvatures or a sensor off the reference point (its phase is not of first order).
std::optional<TransferBasis> transfer_basis(const Channel& channel, const Environment& environment, double omega, double k);

/// Channels whose |H| does not depend on direction (elevation, heave acceleration, pressures,
/// vertical velocity): they give the frequency spectrum S(omega) = G_ii / |H_i|^2.
bool is_elevation_like(ChannelKind kind);

/// The dimensionless gain of an elevation-like channel relative to its high-signal value:
/// 1 for elevation and acceleration, K_p for pressure, Tr for hung pressure, sinh k(h+z)/sinh kh
/// for vertical velocity. Bands where it falls below a threshold are flagged, never divided by.
double elevation_gain(const Channel& channel, const Environment& environment, double omega, double k);

}  // namespace nami::buoy
