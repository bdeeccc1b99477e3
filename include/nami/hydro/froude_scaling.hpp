// Froude scaling between a model and its prototype (full scale). With the scale lambda = L_prototype /
// L_model, the same gravity at both scales and the density ratio r = rho_prototype / rho_model, every
// quantity of dimension M^a L^b T^c scales by
//     r^a lambda^(3a + b + c/2)
// (mass r lambda^3, length lambda, time lambda^1/2): force r lambda^3, pressure r lambda, moment r lambda^4,
// angle 1, velocity lambda^1/2, acceleration 1, frequency lambda^-1/2. Nagasaki (1982) Table 1 notes:
// "dimension scale 1/200, weight scale 1/200^3, period scale 1/sqrt(200)", fresh water at both scales.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "nami/core/units.hpp"

namespace nami::hydro {

using units::Dimension;

/// The quantities of a model test, each with its dimension and SI unit.
enum class ScaledQuantity {
  dimensionless,         ///< ratios, coefficients, RAOs of like quantities [-]
  angle,                 ///< [rad]
  length,                ///< [m]
  area,                  ///< [m^2]
  volume,                ///< [m^3]
  time,                  ///< [s] (periods)
  frequency,             ///< [rad/s] or [Hz]
  velocity,              ///< [m/s]
  acceleration,          ///< [m/s^2]
  angular_velocity,      ///< [rad/s]
  angular_acceleration,  ///< [rad/s^2]
  mass,                  ///< [kg]
  force,                 ///< [N] (weights)
  moment,                ///< [N m]
  pressure,              ///< [Pa]
  energy,                ///< [J]
  power,                 ///< [W]
  mass_moment_of_inertia,  ///< [kg m^2]
  linear_stiffness,      ///< [N/m]
  rotational_stiffness,  ///< [N m/rad]
  linear_damping,        ///< [N s/m]
  rotational_damping,    ///< [N m s/rad]
  force_per_length,      ///< [N/m] (2-D forces)
  drift_coefficient,     ///< mean drift force per wave amplitude squared [N/m^2]
  wave_spectral_density, ///< S(omega) [m^2 s/rad]
};

/// Every quantity, in declaration order.
std::vector<ScaledQuantity> scaled_quantities();
std::string_view to_string(ScaledQuantity quantity);
/// Accepts the names above with '-' or '_' ("mass-moment-of-inertia"); throws InvalidArgument listing them.
ScaledQuantity scaled_quantity_from_string(std::string_view text);
/// The quantity's dimension (exponents of mass, length, time and angle; angles do not scale).
Dimension dimension_of(ScaledQuantity quantity);
/// The quantity's SI unit as text ("N m/rad").
std::string_view si_unit(ScaledQuantity quantity);

/// Froude scaling for a geometric scale lambda = L_prototype / L_model (> 0; 200 for 1:200) and a density
/// ratio rho_prototype / rho_model (> 0; 1 when both are in the same water, 1025/1000 for sea water at full
/// scale and fresh water in the tank).
class FroudeScaling {
 public:
  explicit FroudeScaling(double scale, double density_ratio = 1.0);

  [[nodiscard]] double scale() const { return scale_; }
  [[nodiscard]] double density_ratio() const { return density_ratio_; }

  /// prototype value / model value for a quantity of this dimension: r^a lambda^(3a + b + c/2) (the angle
  /// exponent does not scale).
  [[nodiscard]] double factor(const Dimension& dimension) const;
  [[nodiscard]] double factor(ScaledQuantity quantity) const;

  /// A model value (SI) to the prototype (SI), and back.
  [[nodiscard]] double to_prototype(double model_value, ScaledQuantity quantity) const;
  [[nodiscard]] double to_model(double prototype_value, ScaledQuantity quantity) const;
  [[nodiscard]] double to_prototype(double model_value, const Dimension& dimension) const;
  [[nodiscard]] double to_model(double prototype_value, const Dimension& dimension) const;

 private:
  double scale_, density_ratio_;
};

}  // namespace nami::hydro
