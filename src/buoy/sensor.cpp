#include "nami/buoy/sensor.hpp"

#include <array>
#include <cmath>
#include <optional>

#include "nami/core/check.hpp"
#include "nami/waves/pressure_transfer.hpp"

namespace nami::buoy {

namespace {

using complex = std::complex<double>;

struct KindName {
  ChannelKind kind;
  std::string_view name, unit;
};
constexpr std::array<KindName, 14> kinds{{
    {ChannelKind::elevation, "elevation", "m"},
    {ChannelKind::heave_acceleration, "heave_acceleration", "m/s^2"},
    {ChannelKind::slope_x, "slope_x", "-"},
    {ChannelKind::slope_y, "slope_y", "-"},
    {ChannelKind::curvature_xx, "curvature_xx", "1/m"},
    {ChannelKind::curvature_xy, "curvature_xy", "1/m"},
    {ChannelKind::curvature_yy, "curvature_yy", "1/m"},
    {ChannelKind::displacement_x, "displacement_x", "m"},
    {ChannelKind::displacement_y, "displacement_y", "m"},
    {ChannelKind::pressure, "pressure", "Pa"},
    {ChannelKind::hung_pressure, "hung_pressure", "Pa"},
    {ChannelKind::velocity_x, "velocity_x", "m/s"},
    {ChannelKind::velocity_y, "velocity_y", "m/s"},
    {ChannelKind::velocity_z, "velocity_z", "m/s"},
}};

// sinh k(h+z)/sinh kh, cosh k(h+z)/sinh kh and coth kh written with e^{-2kh} (finite for any kh).
double sinh_ratio(double k, double h, double z) {
  if (std::isinf(h)) return std::exp(k * z);
  return std::exp(k * z) * (1.0 - std::exp(-2.0 * k * (h + z))) / (1.0 - std::exp(-2.0 * k * h));
}
double cosh_over_sinh(double k, double h, double z) {
  if (std::isinf(h)) return std::exp(k * z);
  return std::exp(k * z) * (1.0 + std::exp(-2.0 * k * (h + z))) / (1.0 - std::exp(-2.0 * k * h));
}

}  // namespace

std::string_view to_string(ChannelKind kind) {
  for (const auto& k : kinds)
    if (k.kind == kind) return k.name;
  return "unknown";
}

std::string_view unit_of(ChannelKind kind) {
  for (const auto& k : kinds)
    if (k.kind == kind) return k.unit;
  return "-";
}

ChannelKind channel_kind_from_string(std::string_view text) {
  std::string normalised(text);
  for (char& c : normalised)
    if (c == '-') c = '_';
  for (const auto& k : kinds)
    if (k.name == normalised) return k.kind;
  std::string names;
  for (const auto& k : kinds) names += (names.empty() ? "" : ", ") + std::string(k.name);
  check::fail("channel kind", "-", "one of " + names, text);
}

bool is_elevation_like(ChannelKind kind) {
  switch (kind) {
    case ChannelKind::elevation:
    case ChannelKind::heave_acceleration:
    case ChannelKind::pressure:
    case ChannelKind::hung_pressure:
    case ChannelKind::velocity_z:
      return true;
    default:
      return false;
  }
}

void validate(const Channel& c, const Environment& env) {
  env.validate();
  const std::string name = c.name.empty() ? std::string(to_string(c.kind)) : c.name;
  check::finite(c.x, name + " x", "m");
  check::finite(c.y, name + " y", "m");
  switch (c.kind) {
    case ChannelKind::pressure:
    case ChannelKind::velocity_x:
    case ChannelKind::velocity_y:
    case ChannelKind::velocity_z:
      check::finite(c.z, name + " z", "m");
      if (!(c.z <= 0.0) || (!env.is_deep() && !(c.z >= -env.depth)))
        check::fail(name + " z", "m", "in [-depth, 0] (below the still water level)", c.z);
      break;
    case ChannelKind::hung_pressure:
      check::positive(c.hang_depth, name + " hang_depth", "m");
      if (!env.is_deep() && !(c.hang_depth < env.depth))
        check::fail(name + " hang_depth", "m", "< depth = " + check::format_number(env.depth), c.hang_depth);
      break;
    default:
      break;
  }
}

namespace sensor {

// H = a + b cos theta + s sin theta of a channel at the reference point (its x and y ignored); none for the
// curvatures (second order in cos, sin).
std::optional<TransferBasis> basis_at_reference(const Channel& c, const Environment& env, double omega, double k) {
  const double h = env.depth, rho_g = env.rho * env.g;
  const complex zero(0.0, 0.0);
  auto constant = [&](complex a) { return TransferBasis{a, zero, zero}; };
  auto along_x = [&](complex b) { return TransferBasis{zero, b, zero}; };
  auto along_y = [&](complex s) { return TransferBasis{zero, zero, s}; };
  switch (c.kind) {
    case ChannelKind::elevation: return constant({1.0, 0.0});
    case ChannelKind::heave_acceleration: return constant({-omega * omega, 0.0});
    case ChannelKind::slope_x: return along_x({0.0, k});
    case ChannelKind::slope_y: return along_y({0.0, k});
    case ChannelKind::displacement_x: return along_x({0.0, cosh_over_sinh(k, h, 0.0)});
    case ChannelKind::displacement_y: return along_y({0.0, cosh_over_sinh(k, h, 0.0)});
    case ChannelKind::pressure: return constant({rho_g * waves::pressure_response_factor(k, h, c.z), 0.0});
    case ChannelKind::hung_pressure: return constant({-rho_g * waves::hung_pressure_transfer(k, h, c.hang_depth), 0.0});
    case ChannelKind::velocity_x: return along_x({omega * cosh_over_sinh(k, h, c.z), 0.0});
    case ChannelKind::velocity_y: return along_y({omega * cosh_over_sinh(k, h, c.z), 0.0});
    case ChannelKind::velocity_z: return constant({0.0, -omega * sinh_ratio(k, h, c.z)});
    default: return std::nullopt;  // curvatures: second order in cos, sin
  }
}

}  // namespace sensor

std::complex<double> transfer(const Channel& c, const Environment& env, double omega, double k, double theta) {
  if (c.x == 0.0 && c.y == 0.0)
    if (const auto basis = sensor::basis_at_reference(c, env, omega, k))  // the usual sensor: no array of one
      return theta == 0.0 ? basis->a + basis->b : basis->a + basis->b * std::cos(theta) + basis->s * std::sin(theta);
  const double cs[] = {std::cos(theta)}, sn[] = {std::sin(theta)};
  complex value[1];
  transfer_at_directions(c, env, omega, k, cs, sn, value);
  return value[0];
}

std::optional<TransferBasis> transfer_basis(const Channel& c, const Environment& env, double omega, double k) {
  if (c.x != 0.0 || c.y != 0.0) return std::nullopt;  // the phase e^{i k (x cos + y sin)} is not of first order
  return sensor::basis_at_reference(c, env, omega, k);
}

void transfer_at_directions(const Channel& c, const Environment& env, double omega, double k,
                            std::span<const double> cos_theta, std::span<const double> sin_theta,
                            std::span<std::complex<double>> out) {
  check::same_size(sin_theta.size(), cos_theta.size(), "sin theta", "cos theta");
  check::same_size(out.size(), cos_theta.size(), "transfer values", "directions");
  const std::size_t n = cos_theta.size();
  // The kind's factors (and its depth factor) once for all directions, from the channel at the reference point.
  if (const auto basis = sensor::basis_at_reference(c, env, omega, k)) {
    const auto [a, b, s] = *basis;
    for (std::size_t q = 0; q < n; ++q) out[q] = a + b * cos_theta[q] + s * sin_theta[q];
  } else {
    const double kk = k * k;
    for (std::size_t q = 0; q < n; ++q) {
      const double cs = cos_theta[q], sn = sin_theta[q];
      const double curvature = c.kind == ChannelKind::curvature_xx ? cs * cs : c.kind == ChannelKind::curvature_xy ? cs * sn : sn * sn;
      out[q] = complex(-kk * curvature, 0.0);
    }
  }
  if (c.x != 0.0 || c.y != 0.0)  // a sensor off the reference point: the phase of the wave there
    for (std::size_t q = 0; q < n; ++q) out[q] *= std::polar(1.0, k * (c.x * cos_theta[q] + c.y * sin_theta[q]));
}

double elevation_gain(const Channel& c, const Environment& env, double, double k) {
  switch (c.kind) {
    case ChannelKind::pressure: return waves::pressure_response_factor(k, env.depth, c.z);
    case ChannelKind::hung_pressure: return waves::hung_pressure_transfer(k, env.depth, c.hang_depth);
    case ChannelKind::velocity_z: return sinh_ratio(k, env.depth, c.z);
    default: return 1.0;
  }
}

}  // namespace nami::buoy
