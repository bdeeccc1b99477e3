#include "nami/hydro/motions.hpp"

#include <Eigen/Dense>
#include <string>

#include "nami/core/check.hpp"
#include "nami/core/error.hpp"

namespace nami::hydro {

ResolvedBody resolve_body(const Rectangle& body, const Environment& environment, const BodyProperties& p) {
  const double b = body.half_beam, d = body.draft;
  ResolvedBody r;
  const double height = std::isnan(p.height) ? d : p.height;
  if (!(height >= d) || !std::isfinite(height)) check::fail("height", "m", ">= draft = " + check::format_number(d) + " and finite", height);
  r.mass = std::isnan(p.mass) ? environment.rho * 2.0 * b * d : check::positive(p.mass, "mass", "kg/m");
  const double kg = std::isnan(p.kg) ? 0.5 * height : check::finite(p.kg, "kg", "m");
  r.cog_x = check::finite(p.cog_x, "cog_x", "m");
  r.cog_y = kg - d;
  // Uniform rectangle 2b x height about its centre: m ((2b)^2 + height^2) / 12.
  r.inertia = std::isnan(p.gyradius) ? r.mass * (4.0 * b * b + height * height) / 12.0
                                     : r.mass * std::pow(check::non_negative(p.gyradius, "gyradius", "m"), 2);
  for (const auto& row : p.mooring)
    for (double v : row) check::finite(v, "mooring", "N/m");
  for (const auto& row : p.external_damping)
    for (double v : row) check::finite(v, "external_damping", "N s/m");
  return r;
}

Matrix3 mass_matrix(const Rectangle& body, const ResolvedBody& r) {
  const double dx = r.cog_x - body.reference_x, dy = r.cog_y - body.reference_y, m = r.mass;
  // Displacement of the centre of gravity: (xi_1 + xi_3 dy, xi_2 - xi_3 dx).
  return {{{m, 0.0, m * dy}, {0.0, m, -m * dx}, {m * dy, -m * dx, r.inertia + m * (dx * dx + dy * dy)}}};
}

Matrix3 hydrostatic_stiffness(const Rectangle& body, const Environment& env, const ResolvedBody& r) {
  const double b = body.half_beam, d = body.draft, xr = body.reference_x, yr = body.reference_y;
  const double rg = env.rho * env.g, yB = -0.5 * d;
  const double c22 = rg * 2.0 * b, c23 = rg * 2.0 * b * xr;
  const double c33 = rg * (2.0 * b * b * b / 3.0 + 2.0 * b * xr * xr) + rg * 2.0 * b * d * (yB - yr) - r.mass * env.g * (r.cog_y - yr);
  return {{{0.0, 0.0, 0.0}, {0.0, c22, c23}, {0.0, c23, c33}}};
}

MotionResult motions(const FrequencyResult& result, const Rectangle& body, const Environment& environment,
                     const BodyProperties& properties) {
  const ResolvedBody resolved = resolve_body(body, environment, properties);
  MotionResult out;
  out.mass = mass_matrix(body, resolved);
  out.hydrostatic = hydrostatic_stiffness(body, environment, resolved);
  const double w = result.omega;
  Eigen::Matrix3cd Z;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const auto I = static_cast<std::size_t>(i), J = static_cast<std::size_t>(j);
      Z(i, j) = -w * w * (out.mass[I][J] + result.added_mass[I][J]) -
                Complex(0.0, w) * (result.radiation_damping[I][J] + properties.external_damping[I][J]) + out.hydrostatic[I][J] +
                properties.mooring[I][J];
    }
  Eigen::PartialPivLU<Eigen::Matrix3cd> lu(Z);
  const double scale = Z.cwiseAbs().maxCoeff();
  if (!(std::abs(lu.determinant()) > 1e-13 * scale * scale * scale))
    throw NumericalError("motions: the equations of motion are singular at omega = " + check::format_number(w) +
                         " rad/s (no restoring in surge and no mass? add mooring or check the body)");
  for (int dir = 0; dir < 2; ++dir) {
    Eigen::Vector3cd F;
    for (int i = 0; i < 3; ++i) F[i] = result.excitation[static_cast<std::size_t>(dir)][static_cast<std::size_t>(i)];
    const Eigen::Vector3cd xi = lu.solve(F);
    for (int i = 0; i < 3; ++i) out.rao[static_cast<std::size_t>(dir)][static_cast<std::size_t>(i)] = xi[i];
    // Reflected: towards the side the wave comes from (-x for beta = 0); transmitted: onwards.
    const ComplexVector3& back = dir == 0 ? result.radiated_minus : result.radiated_plus;
    const ComplexVector3& ahead = dir == 0 ? result.radiated_plus : result.radiated_minus;
    Complex R = result.reflection, T = result.transmission;
    for (int i = 0; i < 3; ++i) {
      R += xi[i] * back[static_cast<std::size_t>(i)];
      T += xi[i] * ahead[static_cast<std::size_t>(i)];
    }
    out.reflection[static_cast<std::size_t>(dir)] = R;
    out.transmission[static_cast<std::size_t>(dir)] = T;
  }
  return out;
}

}  // namespace nami::hydro
