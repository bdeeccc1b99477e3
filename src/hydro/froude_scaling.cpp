#include "nami/hydro/froude_scaling.hpp"

#include <array>
#include <cctype>
#include <cmath>

#include "nami/core/check.hpp"

namespace nami::hydro {

namespace {

struct QuantityInfo {
  ScaledQuantity quantity;
  std::string_view name;
  Dimension dimension;
  std::string_view unit;
};

// Dimensions as exponents of (mass, length, time, angle).
constexpr std::array<QuantityInfo, 25> table = {{
    {ScaledQuantity::dimensionless, "dimensionless", {0, 0, 0, 0}, "-"},
    {ScaledQuantity::angle, "angle", {0, 0, 0, 1}, "rad"},
    {ScaledQuantity::length, "length", {0, 1, 0}, "m"},
    {ScaledQuantity::area, "area", {0, 2, 0}, "m^2"},
    {ScaledQuantity::volume, "volume", {0, 3, 0}, "m^3"},
    {ScaledQuantity::time, "time", {0, 0, 1}, "s"},
    {ScaledQuantity::frequency, "frequency", {0, 0, -1, 1}, "rad/s"},
    {ScaledQuantity::velocity, "velocity", {0, 1, -1}, "m/s"},
    {ScaledQuantity::acceleration, "acceleration", {0, 1, -2}, "m/s^2"},
    {ScaledQuantity::angular_velocity, "angular-velocity", {0, 0, -1, 1}, "rad/s"},
    {ScaledQuantity::angular_acceleration, "angular-acceleration", {0, 0, -2, 1}, "rad/s^2"},
    {ScaledQuantity::mass, "mass", {1, 0, 0}, "kg"},
    {ScaledQuantity::force, "force", {1, 1, -2}, "N"},
    {ScaledQuantity::moment, "moment", {1, 2, -2}, "N m"},
    {ScaledQuantity::pressure, "pressure", {1, -1, -2}, "Pa"},
    {ScaledQuantity::energy, "energy", {1, 2, -2}, "J"},
    {ScaledQuantity::power, "power", {1, 2, -3}, "W"},
    {ScaledQuantity::mass_moment_of_inertia, "mass-moment-of-inertia", {1, 2, 0}, "kg m^2"},
    {ScaledQuantity::linear_stiffness, "linear-stiffness", {1, 0, -2}, "N/m"},
    {ScaledQuantity::rotational_stiffness, "rotational-stiffness", {1, 2, -2, -1}, "N m/rad"},
    {ScaledQuantity::linear_damping, "linear-damping", {1, 0, -1}, "N s/m"},
    {ScaledQuantity::rotational_damping, "rotational-damping", {1, 2, -1, -1}, "N m s/rad"},
    {ScaledQuantity::force_per_length, "force-per-length", {1, 0, -2}, "N/m"},
    {ScaledQuantity::drift_coefficient, "drift-coefficient", {1, -1, -2}, "N/m^2"},
    {ScaledQuantity::wave_spectral_density, "wave-spectral-density", {0, 2, 1, -1}, "m^2 s/rad"},
}};

const QuantityInfo& info(ScaledQuantity q) {
  for (const auto& entry : table)
    if (entry.quantity == q) return entry;
  throw InvalidArgument("unknown scaled quantity");
}

std::string normalised(std::string_view text) {
  std::string out;
  for (char c : text) out += c == '_' || c == ' ' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::vector<ScaledQuantity> scaled_quantities() {
  std::vector<ScaledQuantity> out;
  for (const auto& entry : table) out.push_back(entry.quantity);
  return out;
}

std::string_view to_string(ScaledQuantity quantity) { return info(quantity).name; }

ScaledQuantity scaled_quantity_from_string(std::string_view text) {
  const std::string key = normalised(text);
  for (const auto& entry : table)
    if (entry.name == key) return entry.quantity;
  std::string names;
  for (const auto& entry : table) names += std::string(names.empty() ? "" : ", ") + std::string(entry.name);
  check::fail("quantity", "-", "one of " + names, text);
}

Dimension dimension_of(ScaledQuantity quantity) { return info(quantity).dimension; }

std::string_view si_unit(ScaledQuantity quantity) { return info(quantity).unit; }

FroudeScaling::FroudeScaling(double scale, double density_ratio)
    : scale_(check::positive(scale, "scale", "-")),
      density_ratio_(check::positive(density_ratio, "density_ratio", "-")) {}

double FroudeScaling::factor(const Dimension& d) const {
  check::finite(d.mass, "dimension.mass", "-");
  check::finite(d.length, "dimension.length", "-");
  check::finite(d.time, "dimension.time", "-");
  // Mass scales as r lambda^3, length as lambda, time as lambda^(1/2) (same g at both scales).
  return std::pow(density_ratio_, d.mass) * std::pow(scale_, 3.0 * d.mass + d.length + 0.5 * d.time);
}

double FroudeScaling::factor(ScaledQuantity quantity) const { return factor(dimension_of(quantity)); }

double FroudeScaling::to_prototype(double model_value, ScaledQuantity quantity) const {
  return to_prototype(model_value, dimension_of(quantity));
}

double FroudeScaling::to_model(double prototype_value, ScaledQuantity quantity) const {
  return to_model(prototype_value, dimension_of(quantity));
}

double FroudeScaling::to_prototype(double model_value, const Dimension& dimension) const {
  check::finite(model_value, "model value", "SI");
  return model_value * factor(dimension);
}

double FroudeScaling::to_model(double prototype_value, const Dimension& dimension) const {
  check::finite(prototype_value, "prototype value", "SI");
  return prototype_value / factor(dimension);
}

}  // namespace nami::hydro
