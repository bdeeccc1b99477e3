#include "nami/hydro/drift_force.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "hydro/detail/edge_basis.hpp"
#include "hydro/detail/matching.hpp"
#include "nami/core/check.hpp"
#include "nami/waves/dispersion.hpp"

namespace nami::hydro {

double drift_force_far_field(Complex reflection, Complex transmission, double wavenumber, const Environment& env) {
  env.validate();
  const double n = waves::group_velocity_ratio(wavenumber, env.depth);
  return 0.5 * env.rho * env.g * n * (1.0 + std::norm(reflection) - std::norm(transmission));
}

double drift_force_maruo(Complex reflection, const Environment& env) {
  env.validate();
  return 0.5 * env.rho * env.g * std::norm(reflection);
}

double drift_force_near_field(const FrequencyResult& result, int wave_direction, int points) {
  if (!result.state) throw InvalidArgument("result [-] must come from RectangleSolver::solve (it carries no solution)");
  if (wave_direction != 0 && wave_direction != 1)
    throw InvalidArgument("wave_direction [-] must be 0 (beta = 0) or 1 (beta = pi), got " + std::to_string(wave_direction));
  check::integer_in_range(points, 4, 400, "points");
  const detail::SolutionState& s = *result.state;
  const detail::Geometry& geo = *s.geometry;
  const double d = geo.d, h = geo.h, rho = geo.rho, g = geo.g, w = s.omega;
  // phi = phi_s + phi_a for the wave from x = -inf; on the right side phi_s + phi_a, on the left
  // phi_s - phi_a, so <|grad phi_R|^2> - <|grad phi_L|^2> = 2 Re(d phi_s d conj(phi_a)) (phi_x = 0 on
  // the fixed sides) and the drift force is rho Re int phi_s,y conj(phi_a,y) dy - (rho w^2/g) Re(phi_s conj phi_a) at y = 0.
  const detail::GaussRule& rule = detail::gauss_legendre(points);
  std::vector<double> Y(rule.x.size()), weight(rule.x.size());
  for (std::size_t i = 0; i < rule.x.size(); ++i) {
    const double sigma = 0.5 * (rule.x[i] + 1.0);
    Y[i] = h - d + d * sigma * sigma * sigma;
    weight[i] = 0.5 * rule.w[i] * 3.0 * d * sigma * sigma;
  }
  const auto velocities = detail::side_diffraction_velocities(s, Y);
  double integral = 0.0;
  for (std::size_t i = 0; i < Y.size(); ++i) integral += weight[i] * (velocities[i].first * std::conj(velocities[i].second)).real();
  const auto [ps, pa] = detail::side_diffraction_potentials(s, h);
  const double force = rho * integral - rho * w * w / g * (ps * std::conj(pa)).real();
  // beta = pi is the mirror image: the force changes sign.
  return wave_direction == 0 ? force : -force;
}

}  // namespace nami::hydro
