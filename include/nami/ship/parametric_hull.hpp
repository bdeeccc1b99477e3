// A ship's hull generated from its main particulars L, B, T, Cb, Cw, Cm and LCB (issue 11; docs/theory/parametric_hull.md).
//
// Sectional-area curve: A(x) = Cm B T a(s), s = |2x/L| from midship (0) to the perpendiculars (1), one exponent per
// half: a = 1 for s <= p (the parallel middle body), a = 1 - ((s - p)/(1 - p))^n beyond; n_aft and n_fore are solved so
// that the hull's own integration rule over the stations (Simpson's, hull_hydrostatics) returns the volume Cb L B T and
// the centre of buoyancy LCB. Waterline: half-breadth (B/2) w(s) of the same form with the exponents kappa n_aft and
// kappa n_fore, kappa solved for the waterplane area Cw L B (sigma tends to Cm / kappa at the ends). Each station is a Lewis form of its breadth, the draft T and
// sigma = A / (b T), its offsets scaled across (y only) so that the polygon's area is exactly A; where (B/2T, sigma) is
// outside the conventional Lewis range, a two-segment chine section of the same breadth, draft and area (the stated
// fallback). The end stations (s = 1) are pointed.
//
// Frame: hull.hpp's (x forward from midship, z up from the still water line); the perpendiculars at x = -L/2 (AP) and
// x = +L/2 (FP).
#pragma once

#include <string>
#include <vector>

#include "nami/ship/hull.hpp"

namespace nami::ship {

struct ParametricHullParticulars {
  double length = 0.0;                  ///< between perpendiculars L [m] > 0
  double beam = 0.0;                    ///< B [m] > 0
  double draft = 0.0;                   ///< T [m] > 0
  double block_coefficient = 0.0;       ///< Cb = V / (L B T) [-], in (0.5 Cm (1 + p), Cm)
  double waterplane_coefficient = 0.0;  ///< Cw = A_WP / (L B) [-], in (Cb, 1)
  double midship_coefficient = 1.0;     ///< Cm = A_mid / (B T) [-], in (0, 1]
  double lcb = 0.0;                     ///< centre of buoyancy forward of midship [m]
  double parallel_middle_body = 0.0;    ///< fraction of L [-] in [0, 0.8], centred on midship
  int stations = 21;                    ///< equally spaced from AP to FP [-], odd, >= 5 (4k + 1 keeps midship on a Simpson panel edge)
  int points = 24;                      ///< offsets per Lewis section [-] >= 3
};

enum class ParametricSectionKind { pointed, lewis, chine };
std::string_view to_string(ParametricSectionKind kind);

struct ParametricHull {
  Hull hull;
  double sac_exponent_aft = 0.0, sac_exponent_fore = 0.0;  ///< n of the sectional-area curve [-] (> 1)
  double waterline_exponent_aft = 0.0, waterline_exponent_fore = 0.0;  ///< kappa n_aft, kappa n_fore of the waterline [-]
  std::vector<ParametricSectionKind> kind;                   ///< per station
  std::vector<double> area_coefficient;                      ///< sigma = A / (b T) per station [-] (0 at the ends)
};

/// InvalidArgument naming the parameter (with its unit, range and value) for any input outside the ranges above, an
/// LCB that the two exponents cannot reach, or a waterline too fine for the sections (sigma > 1 at a station).
ParametricHull parametric_hull(const ParametricHullParticulars& particulars);

}  // namespace nami::ship
