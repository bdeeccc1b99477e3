// Units at the edges (files, case files, command lines): every value inside nami is SI and radians.
// A unit has a dimension (exponents of mass, length, time and angle) and the factor that turns a value
// in it into SI. Each unit has a symbol ("gf/cm^2") and a key suffix for names ("gf_per_cm2"): '/' is
// written "_per_", a product "_", a power its digit; case-file keys and CSV columns carry it, as in
// `draft_m`, `mass_t`, `rho_kg_per_m3`, `force_gf`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace nami::units {

/// Exponents of mass, length, time and angle (radian, kept apart so that Hz and rad/s differ by 2 pi).
struct Dimension {
  double mass = 0.0, length = 0.0, time = 0.0, angle = 0.0;
  friend bool operator==(const Dimension&, const Dimension&) = default;
};
/// "M L^2 T^-2 rad^-1" style text.
std::string to_string(const Dimension& dimension);

struct Unit {
  std::string_view symbol;  ///< as printed: "kg", "gf/cm^2", "N m/rad"
  std::string_view suffix;  ///< in names: "kg", "gf_per_cm2", "n_m_per_rad"
  Dimension dimension;
  double to_si;             ///< SI value = value x to_si
};

/// Every known unit.
const std::vector<Unit>& all_units();
/// The unit whose symbol or suffix is `text` (case-insensitive), or nullptr.
const Unit* find_unit(std::string_view text);
/// The unit `text` of the given dimension; throws InvalidArgument "<name> unit [-] must be one of
/// <units of that dimension>, got <text>".
const Unit& unit_of_dimension(std::string_view text, const Dimension& dimension, std::string_view name);
/// The units of a dimension, symbols joined by ", ".
std::string unit_list(const Dimension& dimension);

/// Standard gravity used by the gravitational units (gf, kgf, tf) by definition: 9.80665 m/s^2. This is
/// the definition of the unit, not the g of any computation (that travels in nami::Environment).
inline constexpr double gravitational_unit_g = 9.80665;

}  // namespace nami::units
