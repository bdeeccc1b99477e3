#include "nami/core/units.hpp"

#include <cctype>
#include <cmath>
#include <numbers>

#include "nami/core/check.hpp"

namespace nami::units {

namespace {

constexpr double g0 = gravitational_unit_g;
constexpr double two_pi = 2.0 * std::numbers::pi;

// Dimensions (mass, length, time, angle).
constexpr Dimension none{0, 0, 0, 0}, angle{0, 0, 0, 1}, length{0, 1, 0, 0}, area{0, 2, 0, 0}, volume{0, 3, 0, 0},
    fourth{0, 4, 0, 0}, time{0, 0, 1, 0}, frequency{0, 0, -1, 1}, velocity{0, 1, -1, 0}, acceleration{0, 1, -2, 0},
    angular_acceleration{0, 0, -2, 1}, mass{1, 0, 0, 0}, force{1, 1, -2, 0}, moment{1, 2, -2, 0},
    pressure{1, -1, -2, 0}, power{1, 2, -3, 0}, inertia{1, 2, 0, 0}, linear_stiffness{1, 0, -2, 0},
    rotational_stiffness{1, 2, -2, -1}, linear_damping{1, 0, -1, 0}, rotational_damping{1, 2, -1, -1},
    density{1, -3, 0, 0}, spectral_density{0, 2, 1, -1};

const std::vector<Unit> table = {
    {"-", "", none, 1.0},
    {"rad", "rad", angle, 1.0},
    {"deg", "deg", angle, std::numbers::pi / 180.0},
    {"m", "m", length, 1.0},
    {"cm", "cm", length, 0.01},
    {"mm", "mm", length, 0.001},
    {"km", "km", length, 1000.0},
    {"m^2", "m2", area, 1.0},
    {"cm^2", "cm2", area, 1e-4},
    {"m^3", "m3", volume, 1.0},
    {"cm^3", "cm3", volume, 1e-6},
    {"m^4", "m4", fourth, 1.0},
    {"s", "s", time, 1.0},
    {"min", "min", time, 60.0},
    {"h", "h", time, 3600.0},
    {"rad/s", "rad_per_s", frequency, 1.0},
    {"Hz", "hz", frequency, two_pi},
    {"m/s", "m_per_s", velocity, 1.0},
    {"cm/s", "cm_per_s", velocity, 0.01},
    {"m/s^2", "m_per_s2", acceleration, 1.0},
    {"cm/s^2", "cm_per_s2", acceleration, 0.01},
    {"rad/s^2", "rad_per_s2", angular_acceleration, 1.0},
    {"kg", "kg", mass, 1.0},
    {"g", "g", mass, 0.001},
    {"t", "t", mass, 1000.0},
    {"N", "n", force, 1.0},
    {"kN", "kn", force, 1e3},
    {"MN", "mn", force, 1e6},
    {"gf", "gf", force, 1e-3 * g0},
    {"kgf", "kgf", force, g0},
    {"tf", "tf", force, 1e3 * g0},
    {"N m", "n_m", moment, 1.0},
    {"kN m", "kn_m", moment, 1e3},
    {"MN m", "mn_m", moment, 1e6},
    {"tf m", "tf_m", moment, 1e3 * g0},
    {"gf cm", "gf_cm", moment, 1e-5 * g0},
    {"Pa", "pa", pressure, 1.0},
    {"kPa", "kpa", pressure, 1e3},
    {"MPa", "mpa", pressure, 1e6},
    {"N/m^2", "n_per_m2", pressure, 1.0},
    {"kN/m^2", "kn_per_m2", pressure, 1e3},
    {"gf/cm^2", "gf_per_cm2", pressure, 1e-3 * g0 / 1e-4},
    {"tf/m^2", "tf_per_m2", pressure, 1e3 * g0},
    {"J", "j", moment, 1.0},
    {"W", "w", power, 1.0},
    {"kW", "kw", power, 1e3},
    {"kg m^2", "kg_m2", inertia, 1.0},
    {"t m^2", "t_m2", inertia, 1e3},
    {"N/m", "n_per_m", linear_stiffness, 1.0},
    {"kN/m", "kn_per_m", linear_stiffness, 1e3},
    {"MN/m", "mn_per_m", linear_stiffness, 1e6},
    {"tf/m", "tf_per_m", linear_stiffness, 1e3 * g0},
    {"gf/cm", "gf_per_cm", linear_stiffness, 1e-3 * g0 / 0.01},
    {"N m/rad", "n_m_per_rad", rotational_stiffness, 1.0},
    {"kN m/rad", "kn_m_per_rad", rotational_stiffness, 1e3},
    {"MN m/rad", "mn_m_per_rad", rotational_stiffness, 1e6},
    {"N s/m", "n_s_per_m", linear_damping, 1.0},
    {"kN s/m", "kn_s_per_m", linear_damping, 1e3},
    {"N m s/rad", "n_m_s_per_rad", rotational_damping, 1.0},
    {"kN m s/rad", "kn_m_s_per_rad", rotational_damping, 1e3},
    {"kg/m^3", "kg_per_m3", density, 1.0},
    {"t/m^3", "t_per_m3", density, 1e3},
    {"g/cm^3", "g_per_cm3", density, 1e3},
    {"m^2 s/rad", "m2_s_per_rad", spectral_density, 1.0},
    {"m^2/Hz", "m2_per_hz", spectral_density, 1.0 / two_pi},
};

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

void append_power(std::string& out, const char* symbol, double exponent) {
  if (exponent == 0.0) return;
  if (!out.empty()) out += ' ';
  out += symbol;
  if (exponent != 1.0) out += "^" + check::format_number(exponent);
}

}  // namespace

std::string to_string(const Dimension& d) {
  std::string out;
  append_power(out, "M", d.mass);
  append_power(out, "L", d.length);
  append_power(out, "T", d.time);
  append_power(out, "rad", d.angle);
  return out.empty() ? "1" : out;
}

const std::vector<Unit>& all_units() { return table; }

const Unit* find_unit(std::string_view text) {
  // Exact symbol first ("MN" is mega, not milli), then case-insensitive symbol or suffix.
  for (const Unit& u : table)
    if (u.symbol == text) return &u;
  for (const Unit& u : table)
    if (equal_ignoring_case(u.symbol, text) || (!u.suffix.empty() && equal_ignoring_case(u.suffix, text))) return &u;
  return nullptr;
}

std::string unit_list(const Dimension& dimension) {
  std::string out;
  for (const Unit& u : table)
    if (u.dimension == dimension) out += std::string(out.empty() ? "" : ", ") + std::string(u.symbol);
  return out;
}

const Unit& unit_of_dimension(std::string_view text, const Dimension& dimension, std::string_view name) {
  for (const Unit& u : table)
    if (u.dimension == dimension && (u.symbol == text)) return u;
  for (const Unit& u : table)
    if (u.dimension == dimension &&
        (equal_ignoring_case(u.symbol, text) || (!u.suffix.empty() && equal_ignoring_case(u.suffix, text))))
      return u;
  check::fail(std::string(name) + " unit", "-", "one of " + unit_list(dimension), text);
}

}  // namespace nami::units
