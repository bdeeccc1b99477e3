// The frames of a buoy's tilt records. A gimbal (Tokuda & Eguchi 1982, section 3.2, Fig. 2) or a
// pitch-roll buoy measures its tilt about two axes fixed to its hull, and a compass gives the hull's
// heading. Convention (the paper's): the compass reads psi, the azimuth of the buoy's +y' axis
// clockwise from true north ("when the +y axis points north the compass shows north"); the +x' axis
// is 90 degrees clockwise of +y' (east when psi = 0). The tilt about each axis is the angle whose
// tangent is the surface slope along that axis: tilt_x' = atan(d eta/dx'), tilt_y' = atan(d eta/dy')
// (a rise towards +x' is a positive tilt_x'). Earth frame: x east, y north (nami's internal frame).
#pragma once

#include <span>
#include <vector>

namespace nami::buoy {

struct Slopes {
  std::vector<double> east, north;  ///< d eta/dx, d eta/dy in the earth frame [-]
};
struct Tilts {
  std::vector<double> x, y;  ///< tilts about the buoy's axes [rad]
};

/// Earth-frame slopes from buoy-frame tilts [rad] and the heading psi [rad, clockwise from north],
/// all of the same length: s_east = tan(tx) cos psi + tan(ty) sin psi,
/// s_north = -tan(tx) sin psi + tan(ty) cos psi. Tilts must lie in (-pi/2, pi/2).
Slopes earth_frame_slopes(std::span<const double> tilt_x, std::span<const double> tilt_y,
                          std::span<const double> heading);
/// The inverse: buoy-frame tilts [rad] of earth-frame slopes [-] at heading psi [rad].
Tilts buoy_frame_tilts(std::span<const double> slope_east, std::span<const double> slope_north,
                       std::span<const double> heading);

}  // namespace nami::buoy
