#include "nami/buoy/buoy_records.hpp"

#include <cmath>

#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"

namespace nami::buoy {

namespace {
void check_frames(std::span<const double> a, std::span<const double> b, std::span<const double> heading,
                  const char* name_a, const char* name_b, const char* unit) {
  check::same_size(a.size(), b.size(), name_a, name_b);
  check::same_size(a.size(), heading.size(), name_a, "heading");
  check::all_finite(a, name_a, unit);
  check::all_finite(b, name_b, unit);
  check::all_finite(heading, "heading", "rad");
}
}  // namespace

Slopes earth_frame_slopes(std::span<const double> tilt_x, std::span<const double> tilt_y,
                          std::span<const double> heading) {
  check_frames(tilt_x, tilt_y, heading, "tilt_x", "tilt_y", "rad");
  Slopes s;
  s.east.resize(tilt_x.size());
  s.north.resize(tilt_x.size());
  for (std::size_t n = 0; n < tilt_x.size(); ++n) {
    if (!(std::abs(tilt_x[n]) < pi / 2)) check::fail("tilt_x", "rad", "in (-pi/2, pi/2)", tilt_x[n]);
    if (!(std::abs(tilt_y[n]) < pi / 2)) check::fail("tilt_y", "rad", "in (-pi/2, pi/2)", tilt_y[n]);
    const double sx = std::tan(tilt_x[n]), sy = std::tan(tilt_y[n]);
    const double c = std::cos(heading[n]), sn = std::sin(heading[n]);
    s.east[n] = sx * c + sy * sn;  // x' = (cos psi, -sin psi), y' = (sin psi, cos psi) in (east, north)
    s.north[n] = -sx * sn + sy * c;
  }
  return s;
}

Tilts buoy_frame_tilts(std::span<const double> slope_east, std::span<const double> slope_north,
                       std::span<const double> heading) {
  check_frames(slope_east, slope_north, heading, "slope_east", "slope_north", "-");
  Tilts t;
  t.x.resize(slope_east.size());
  t.y.resize(slope_east.size());
  for (std::size_t n = 0; n < slope_east.size(); ++n) {
    const double c = std::cos(heading[n]), sn = std::sin(heading[n]);
    t.x[n] = std::atan(slope_east[n] * c - slope_north[n] * sn);
    t.y[n] = std::atan(slope_east[n] * sn + slope_north[n] * c);
  }
  return t;
}

}  // namespace nami::buoy
