// Fukuda's (1966, Table 2) simplified weight description -> a mass distribution along the hull (issue 11;
// docs/theory/parametric_hull.md, "Weights").
//
// The after body (aft of midship) and the fore body are each described by their mass, first and second moments about
// midship, lever arms counted POSITIVE away from midship on both sides (Fukuda's cargo-ship column; his tanker's
// "-0.0876 WL" is the same magnitude: its LCG = (0.1212 - 0.0876) L = 0.034 L is the printed LCB). These three numbers
// per half are exactly what the midship wave bending moment needs of the weights: the inertia load m(x) a(x) with a
// linear in x (heave and pitch) has the moment int (x0 - x) m a dx over a half, which involves only int m, int m s,
// int m s^2.
//
// Shape: per half, a trapezoid from midship, m(s) = m0 + m1 s for 0 <= s <= e (zero beyond), s = |x - x_mid| [m];
// its extent e <= L/2 and the two densities are solved so that the three moments are matched exactly.
#pragma once

#include <span>
#include <vector>

namespace nami::ship {

struct BodyWeight {
  double mass = 0.0;           ///< [kg] > 0
  double moment = 0.0;         ///< int m s ds [kg m] > 0, s the distance from midship
  double second_moment = 0.0;  ///< int m s^2 ds [kg m^2] > 0
};

/// Fukuda's Table 2 entries as fractions: mass of each body / W, first moment / (W L), second moment / (W L^2).
struct FukudaWeights {
  BodyWeight after, fore;
  /// From W [kg] > 0, L [m] > 0 and the six fractions of Table 2 (after, fore: weight, moment, 2nd moment).
  static FukudaWeights from_fractions(double total_mass, double length, double after_weight, double fore_weight, double after_moment,
                                      double fore_moment, double after_second, double fore_second);
};

/// One half's trapezoid: m(s) = at_midship + slope s for 0 <= s <= extent [kg/m, kg/m^2, m].
struct TrapezoidHalf {
  double at_midship = 0.0, slope = 0.0, extent = 0.0;
  [[nodiscard]] double at(double s) const { return s <= extent ? at_midship + slope * s : 0.0; }
  [[nodiscard]] double at_end() const { return at_midship + slope * extent; }
};

struct WeightDistribution {
  double midship_x = 0.0;  ///< [m]
  TrapezoidHalf after, fore;
  [[nodiscard]] double mass() const;                   ///< int m dx [kg]
  [[nodiscard]] double lcg() const;                    ///< x of the centre of gravity [m]
  [[nodiscard]] double second_moment_midship() const;  ///< int m (x - x_mid)^2 dx [kg m^2]
  /// m(x) [kg/m]; at x = midship_x the mean of the two halves' limits.
  [[nodiscard]] double mass_per_length(double x) const;
};

/// The trapezoids of the two bodies over the half lengths L/2 aft and fore of midship_x [m]. InvalidArgument naming
/// the body and the moment when a half cannot be matched by a non-negative trapezoid of extent <= L/2 (the moments
/// must satisfy Cauchy-Schwarz and leave the radius of gyration inside the half).
WeightDistribution fukuda_weight_distribution(const FukudaWeights& weights, double length, double midship_x = 0.0);

/// Masses per length at the stations x [m] (increasing, midship among them) for StripTheory::loads: m(x_i) corrected by
/// a factor (1 + c0 + c1 s + c2 s^2) per half so that the hull's rule (integrate_over_stations, the midship station
/// shared half and half) returns each half's three moments exactly. InvalidArgument when midship is not a station or a
/// corrected mass would be negative.
std::vector<double> station_masses(const WeightDistribution& distribution, const FukudaWeights& weights, std::span<const double> x);

}  // namespace nami::ship
