// Nagasaki (1982), section 5: uncoupled one-degree-of-freedom heave and surge of a 2-D floating body in
// regular waves, and the non-dimensional columns of the paper's Tables 5-6.
//
// The paper writes zeta = zeta_A e^{i(omega t)} (its section 5) while the rest of nami uses capytaine's
// Re{X e^{-i omega t}}: a phase eps in the paper's convention is -arg(X) of nami's complex amplitude X,
// relative to the incident wave crest at the section's centre x = 0. Forces enter the paper's equations
// as i |F| e^{i eps} (eqs. 5.1, 5.12), so the force phase is eps_F = -arg(F) - pi/2.
//
// Corrections (docs/theory/region_matching.md, section 11): eqs. 5.5-5.6 as printed mix sin and cos;
// the consistent pair is y_A/zeta_A (S cos eps_y - N w sin eps_y) = -F sin eps_H and
// y_A/zeta_A (S sin eps_y + N w cos eps_y) = F cos eps_H, which give 5.8 and 5.11.
#pragma once

#include "nami/core/environment.hpp"
#include "nami/hydro/motions.hpp"
#include "nami/hydro/rectangle.hpp"

namespace nami::hydro::section5 {

/// A phase in the paper's convention [rad, in (-pi, pi]] from nami's complex amplitude X.
double paper_phase(Complex X);
/// The paper's force phase eps_F [rad] (F = i |F| e^{i eps_F} in its convention).
double paper_force_phase(Complex F);

/// One uncoupled degree of freedom: (mass + added mass) x'' + N x' + C x = F, eqs. 5.1 / 5.12.
struct OneDofModel {
  double omega = 0.0;         ///< [rad/s]
  double inertia = 0.0;       ///< rho v (1 + m) [kg/m], v the displaced area [m^2/m]
  double damping = 0.0;       ///< N [kg/s/m] > 0
  double stiffness = 0.0;     ///< rho g B (heave, eq. 5.4) or 0 (surge, eq. 5.15; a mooring if any) [N/m/m]
  double force = 0.0;         ///< |F| per unit wave amplitude [N/m/m]
  double force_phase = 0.0;   ///< eps_H or eps_S [rad]
};
struct OneDofResponse {
  double amplitude = 0.0;  ///< nu = x_A / zeta_A (eqs. 5.8, 5.14) [m/m]
  double phase = 0.0;      ///< eps_y or eps_x = eps_F + atan(S/(N omega)) (eqs. 5.11, 5.17) [rad]
};
/// eqs. 5.4-5.11 (heave) and 5.14-5.17 (surge) with S = stiffness - inertia omega^2.
OneDofResponse respond(const OneDofModel& model);

/// The paper's deep-water relations between the radiated wave amplitude A (per unit motion amplitude)
/// and the damping and exciting force: N = rho g^2 A^2 / omega^3 (eq. 5.4) and F = rho g A / kappa
/// (eq. 5.1). In finite depth the exact relations carry 2 n tanh(kh) and 2 n: N = rho g^2 A^2 2n tanh(kh)/omega^3
/// and F = rho g A 2n / kappa (the Haskind relation); both are available.
enum class Relations { solver, paper_deep_water };

/// The heave and surge 1-DOF models of a solved section (freely floating in heave, free in surge).
/// Relations::solver uses the solver's damping and exciting forces; paper_deep_water rebuilds the force
/// from the damping through eqs. 5.4 and 5.1 as the paper's Table 7 does.
struct Section5Models {
  OneDofModel heave, surge;
  OneDofResponse heave_response, surge_response;
};
Section5Models section5_models(const FrequencyResult& result, const Rectangle& body, const Environment& environment,
                               int wave_direction = 0, Relations relations = Relations::solver);

/// One row of the paper's Tables 5-6, from the solver:
///   kappa_A = omega^2 B / (2 g), B = 2b;  T = 2 pi / omega;
///   m_H = A_22 / (rho v), m_S = A_11 / (rho v), v = 2 b d  (eqs. 6.48, 5.1: added mass over displaced mass);
///   N_H = B_22 / (rho v omega), N_S = B_11 / (rho v omega)  (eq. 6.49);
///   eps_H, eps_S: force phases [rad]; eps_y, eps_x: motion phases of the 1-DOF models [deg];
///   C_T = cos^2(eps_y - eps_x) (eq. 6.51); and the same phases and C_T from the coupled 3-DOF RAOs.
struct PaperRow {
  double kappa_A = 0, period = 0, omega = 0, m_H = 0, m_S = 0, N_H = 0, N_S = 0;
  double eps_H = 0, eps_S = 0;            ///< [rad]
  double eps_y_deg = 0, eps_x_deg = 0;    ///< 1-DOF models [deg]
  double C_T = 0;
  double eps_y_coupled_deg = 0, eps_x_coupled_deg = 0, C_T_coupled = 0;  ///< from the coupled RAOs
};
PaperRow paper_row(const FrequencyResult& result, const Rectangle& body, const Environment& environment,
                   const BodyProperties& properties, Relations relations = Relations::solver);

}  // namespace nami::hydro::section5
