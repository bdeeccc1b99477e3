// A ship's hull as stations of offsets, and its hydrostatics by integration over the stations (issue 11, step 3).
// Frame: x forward [m] (any origin, e.g. midship), z up from the still water line (z = 0, the keel at z = -T), y to
// port; each station holds the starboard half as half-breadths y(z) >= 0 from the keel to the waterline. A station
// of zero breadth (a pointed end) has no offsets.
#pragma once

#include <span>
#include <vector>

#include "nami/ship/section.hpp"

namespace nami::ship {

struct Hull {
  std::vector<double> x;                  ///< stations [m], strictly increasing (aft to fore)
  std::vector<SectionOffsets> sections;   ///< one per station; empty y and z for a pointed end
  /// InvalidArgument naming the first bad station (x not increasing or NaN, invalid offsets, fewer than 3 stations).
  void validate() const;
};

/// The classic Wigley hull y = (B/2) (1 - (2x/L)^2) (1 - (z/T)^2), x in [-L/2, L/2] (Wigley 1934; block coefficient
/// 4/9), with `stations` (odd, >= 3) equally spaced stations and `points` (>= 2) offsets per station.
Hull wigley_hull(double length, double beam, double draft, int stations, int points);

/// Integral over x of f sampled at the stations x [m]: Simpson's rule when they are equally spaced and odd in number,
/// otherwise the trapezoid rule (the rule hull_hydrostatics uses). Sizes equal, at least 2 points.
double integrate_over_stations(std::span<const double> x, std::span<const double> f);
/// The weights w_i of that rule at the stations x [m]: integrate_over_stations(x, f) = sum w_i f_i [m].
std::vector<double> station_weights(std::span<const double> x);

/// Hydrostatics of the hull upright at the still water line z = 0 [SI].
struct HullHydrostatics {
  double volume = 0.0;            ///< displaced volume [m^3]
  double displacement = 0.0;      ///< rho volume [kg]
  double lcb = 0.0;               ///< x of the centre of buoyancy [m]
  double kb = 0.0;                ///< centre of buoyancy above the keel [m]
  double waterplane_area = 0.0;   ///< [m^2]
  double lcf = 0.0;               ///< x of the centre of flotation [m]
  double bm_transverse = 0.0;     ///< I_T / volume [m]
  double km_transverse = 0.0;     ///< KB + BM_T [m]
  double bm_longitudinal = 0.0;   ///< I_L (about the centre of flotation) / volume [m]
  double draft = 0.0;             ///< deepest keel point [m]
  double block_coefficient = 0.0; ///< volume / (L_stations B T) [-], L_stations = x_last - x_first
  std::vector<double> sectional_area;  ///< immersed area at each station [m^2]
};

/// Integrates over the stations with Simpson's rule when they are equally spaced and odd in number, otherwise the
/// trapezoid rule. rho [kg/m^3] > 0.
HullHydrostatics hull_hydrostatics(const Hull& hull, double rho);

}  // namespace nami::ship
