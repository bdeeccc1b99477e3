// The 3-D panel method: radiation in the six rigid-body modes and diffraction of regular waves by a body
// described by a panel mesh (docs/theory/panel_method.md).
//
// Constant-panel source formulation. With phi(x) = -(1/4 pi) integral over S of sigma G dS (G of
// include/nami/bem/green_function.hpp), the normal velocity at the centroid x_i of panel i is
//     dphi/dn(x_i) = sigma_i / 2 - (1/4 pi) sum_j sigma_j integral over panel j of dG(x_i, xi)/dn_i dS,
// which is set to the body's normal velocity (with SelfTerm::flux the self term sigma_i / 2 becomes
// (1/2 + c_i) sigma_i, c_i restoring the discrete flux identity of detail/self_term.hpp, which removes the flat
// panels' first-order error on curved hulls and at edges): n_k (radiation, unit velocity in mode k; n_4..6 = (x - c) x n
// about the rotation centre c) or -d phi_0/dn (diffraction). The 1/r and 1/r1 parts are integrated exactly
// (Hess & Smith 1964, Newman 1986), G_wave at 1 or 2 x 2 Gauss points. Irregular frequencies are removed by
// the extended boundary integral equation of the lid (interior free surface, Kleinman 1982; as capytaine:
// sources on the lid too, zero normal velocity on its side inside the body).
//
// Time convention: complex amplitudes of Re{X e^{-i omega t}} (capytaine's). Incident wave of unit amplitude
// travelling to direction beta (counter-clockwise from +x): eta = Re{exp(i (k (x cos beta + y sin beta) -
// omega t))}, phi_0 = -(i g / omega) cosh(k (z + h)) / cosh(k h) exp(i k (x cos beta + y sin beta)).
// Pressure p = i omega rho phi, forces F_j = -integral of p n_j dS; the radiation force in mode j from a
// motion xi_k is (omega^2 A_jk + i omega B_jk) xi_k, so A + i B / omega = -rho integral of phi_k n_j dS.
#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "nami/bem/green_function.hpp"
#include "nami/bem/mesh.hpp"
#include "nami/bem/symmetry.hpp"
#include "nami/core/environment.hpp"

namespace nami::bem {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Rigid-body modes in capytaine's order and names: Surge, Sway, Heave, Roll, Pitch, Yaw.
inline constexpr std::array<const char*, 6> dof_names = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};

/// Irregular-frequency removal: automatic = a lid for surface-piercing bodies at finite frequencies.
enum class LidMode { automatic, on, off };
std::string_view to_string(LidMode mode);
/// "auto", "on" or "off"; throws InvalidArgument naming the value.
LidMode lid_mode_from_string(std::string_view text);

/// The self term of the normal-velocity equation: flux = 1/2 + c_i, c restoring the discrete flux identity of
/// each panel's source through the closed double body (detail/self_term.hpp; removes the flat-panel method's
/// first-order error on curved hulls and at convex edges); flat = 1/2 alone, the classical constant-panel method
/// (capytaine's); automatic = flux unless the hull has a sharp concave edge (a column standing on a pontoon), where
/// the flux term was measured wrong (docs/theory/panel_method.md "The self term").
enum class SelfTerm { automatic, flux, flat };
std::string_view to_string(SelfTerm term);
/// "auto", "flux" or "flat"; throws InvalidArgument naming the value.
SelfTerm self_term_from_string(std::string_view text);

/// The fluid velocity on the hull with SolverOptions::hull_flow (the near-field drift's): gradient = the boundary
/// condition's normal part plus the least-squares tangential gradient of the potential at the centroids
/// (detail/surface_gradient.hpp; exact for a linear potential on any hull, where the sources' velocity has a
/// first-order error on curved hulls: the hemisphere's near-field drift within 0.14 % of the far field from 256
/// panels, against 1.0-1.6 %);
/// sources = the principal-value velocity of the source distribution plus its jump; automatic = gradient when the
/// self term used is flux and the hull has no sharp edge (two panels sharing a vertex with normals more than 45 deg
/// apart, where the flow is singular), sources otherwise: where the sources' velocity was measured better
/// (docs/theory/panel_method.md "The velocity on the hull").
enum class HullVelocity { automatic, gradient, sources };
std::string_view to_string(HullVelocity method);
/// "auto", "gradient" or "sources"; throws InvalidArgument naming the value.
HullVelocity hull_velocity_from_string(std::string_view text);

struct SolverOptions {
  Eigen::Vector3d rotation_centre = Eigen::Vector3d::Zero();  ///< c of the rotations [m], mesh frame
  int threads = 0;                  ///< assembly threads [-]; 0: all hardware threads
  LidMode lid = LidMode::automatic;
  /// automatic: solve on the planes x = 0 and y = 0 that map hull and lid onto themselves (symmetry.hpp; the
  /// same results to round-off, 1/4 to 1/16 of the LU work); off: the whole mesh.
  SymmetryMode symmetry = SymmetryMode::automatic;
  double lid_panel_size = 0.0;      ///< [m]; 0: the square root of the mean hull panel area
  double lid_depth = 0.0;           ///< lid plane at z = -lid_depth [m]; 0: a quarter of the lid panel size
  SelfTerm self_term = SelfTerm::automatic;
  int wave_quadrature = 1;          ///< Gauss points per direction for G_wave [-]: 1 (centroid) or 2 (2 x 2)
  double near_radius = 4.0;         ///< exact 1/r integrals within this many panel radii [-]
  double far_radius = 10.0;         ///< one-point 1/r beyond this many panel radii [-] (2 x 2 Gauss between)
  /// Keep the flow on the hull (FrequencyResult::hull_potential, hull_velocity) for the near-field drift
  /// (near_field_drift.hpp); with HullVelocity::sources it costs one more pass of velocity integrals (three
  /// complex numbers per hull panel and panel), with gradient only the panels next to sharp edges take it.
  bool hull_flow = false;
  HullVelocity hull_velocity = HullVelocity::automatic;

  /// True when valid; otherwise false with the reason (naming the option, its unit and its value) in *why.
  bool IsValid(std::string* why) const;
};

/// One frequency's hydrodynamic coefficients (dofs in dof_names order, about the rotation centre).
struct FrequencyResult {
  double omega = 0.0;        ///< [rad/s] (0 and +inf are the exact limits)
  double wavenumber = 0.0;   ///< k0 [rad/m]
  Matrix6d added_mass = Matrix6d::Zero();         ///< A(radiating, influenced) [kg, kg m, kg m^2]
  Matrix6d radiation_damping = Matrix6d::Zero();  ///< B(radiating, influenced) [kg/s, kg m/s, kg m^2/s]
  /// Per unit wave amplitude, (wave direction, influenced dof) [N/m, N m/m].
  Eigen::MatrixXcd froude_krylov, diffraction, excitation, excitation_haskind;
  Eigen::MatrixXcd raos;  ///< (wave direction, dof) [m/m, rad/m]; filled by the caller (post_processing.hpp), else empty
  /// Kochin functions (kochin.hpp) at the M directions theta_m = 2 pi m / M [rad], empty at omega = 0 and inf:
  /// (M, dof) of the radiation potentials per unit velocity [m^2, m^3/rad], (M, wave direction) of the
  /// diffraction potential per unit wave amplitude [m^2/s].
  Eigen::MatrixXcd kochin_radiation, kochin_diffraction;
  /// Far-field mean drift per unit wave amplitude squared, (wave direction, [Surge, Sway, Yaw]) [N/m^2, N/m^2,
  /// N m/m^2], yaw about the rotation centre's vertical axis: of the fixed body (solver), and of the freely
  /// floating body with `raos` (filled with them by add_raos, else empty).
  Eigen::MatrixXd drift_force_fixed, drift_force;
  /// With SolverOptions::hull_flow, at finite omega > 0: the potential at each hull panel's centroid, (panel,
  /// 6 + wave direction): the six radiation potentials per unit velocity [m^2/s per m/s, per rad/s], then the
  /// incident plus diffracted potential per unit wave amplitude [m^2/s per m]; and its gradient, the fluid
  /// velocity on the fluid side, (3 panel + x|y|z, same columns) [m/s per unit]. Empty otherwise.
  Eigen::MatrixXcd hull_potential, hull_velocity;
  /// Near-field (pressure integration, Pinkster 1980) mean drift per unit wave amplitude squared, (wave direction,
  /// dof Surge..Yaw) [N/m^2, N m/m^2] about the rotation centre: of the fixed body, and of the freely floating body
  /// with `raos` (near_field_drift.hpp; empty unless computed).
  Eigen::MatrixXd drift_force_near_field_fixed, drift_force_near_field;
  bool lid_used = false;
  std::size_t lid_panels = 0;
  SelfTerm self_term = SelfTerm::flat;  ///< the self term used (flux or flat)
  HullVelocity hull_velocity_method = HullVelocity::sources;  ///< with hull_flow: the velocity used (gradient or sources)
  bool symmetry_x = false;  ///< solved on the plane of symmetry x = 0
  bool symmetry_y = false;  ///< solved on the plane of symmetry y = 0
};

struct BemResults {
  std::vector<double> omega;            ///< [rad/s]
  std::vector<double> wave_directions;  ///< going-to, counter-clockwise from +x [rad]
  Environment environment;
  SolverOptions options;
  std::size_t panels = 0;
  std::vector<FrequencyResult> frequencies;  ///< one per omega
};

/// Solves radiation and diffraction at one frequency with the Green function `green`. Headings are
/// ignored at omega = +inf (no incident wave: the exciting forces are 0).
/// `self_terms`: the c_i of SelfTerm::flux computed beforehand for this mesh and options (solve() does it once for
/// all frequencies), used when the self term resolves to flux; empty: computed here.
FrequencyResult solve_frequency(const Mesh& mesh, const GreenFunction& green, std::span<const double> wave_directions,
                                const Environment& environment, const SolverOptions& options,
                                std::span<const double> self_terms = {});

/// Every frequency: omega = 0 and omega = +inf use the exact limits (LimitGreenFunction, deep water
/// only), other values nami::bem::green_function(omega, env). Throws InvalidArgument for a negative or
/// NaN frequency, a non-finite direction, an invalid mesh (check_mesh) or options; NumericalError when a
/// coefficient comes out non-finite.
BemResults solve(const Mesh& mesh, std::span<const double> omegas, std::span<const double> wave_directions,
                 const Environment& environment, const SolverOptions& options = {});

}  // namespace nami::bem
