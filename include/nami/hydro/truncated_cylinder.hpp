// Linear hydrodynamics of a floating truncated vertical circular cylinder in water of finite depth by
// eigenfunction matching: radiation after Yeung (1981, Applied Ocean Research 3(3), 119-133), diffraction
// after Garrett (1971, J. Fluid Mech. 46, 129-139). Derivation in docs/theory/truncated_cylinder.md.
//
// Frame: x horizontal, z vertical UP, origin on the still water line on the cylinder's axis. The body is
// r < a, -T < z < 0 in water of depth h (T < h). The exterior r > a is expanded in the depth eigenfunctions
// cosh k0(z+h) and cos k_j(z+h) (nami::waves roots) times H^(1)_m(k0 r) and K_m(k_j r); the region under
// the body, r < a, -h < z < -T, in cos(n pi (z+h)/c) (c = h - T) times I_m(n pi r/c) and r^m, plus a
// particular solution for the bottom's velocity in heave and pitch. Angular order m = 0 is heave, m = 1
// surge and pitch. The two expansions are matched at r = a with N gap modes and round(N h / c) + 1
// exterior modes. By default (CylinderMatching::galerkin) the radial velocity on the gap is expanded in edge
// functions that carry its rho^(-1/3) singularity at the edge r = a, z = -T, and the results converge fast and
// monotonically (1e-4 at N = 40); the classical matching converges algebraically and not monotonically in N.
//
// Complex amplitudes follow capytaine: x(t) = Re{X e^{-i omega t}} (docs/conventions.md). Degrees of
// freedom Surge (x), Heave (z), Pitch (rotation about the y axis through (0, 0, reference_z); positive
// moves the +x side down, capytaine's). The incident wave travels towards +x (wave direction 0) with
// elevation Re{e^{i (k0 x - omega t)}}; by symmetry other directions only rotate surge and pitch.
#pragma once

#include <array>
#include <complex>
#include <span>
#include <string>
#include <vector>

#include "nami/core/environment.hpp"
#include "nami/hydro/rectangle.hpp"

namespace nami::hydro {

/// The body. Pitch and the pitch moment are about (0, 0, reference_z).
struct TruncatedCylinder {
  double radius = 0.0;       ///< a [m] > 0
  double draft = 0.0;        ///< T [m], 0 < T < depth
  double reference_z = 0.0;  ///< z of the rotation centre [m] (z up, 0 on the still water line)
};

/// How the two expansions are matched at r = a (docs/theory/truncated_cylinder.md).
enum class CylinderMatching {
  /// Galerkin matching in edge functions (1 - t^2)^(-1/3) C_2p^(1/6)(t) for the radial velocity on the gap, which
  /// carry the rho^(-1/3) singularity at the bottom edge: converges fast in edge_functions and in modes (section 6).
  galerkin,
  /// Classical eigenfunction matching (Yeung 1981, Garrett 1971): converges algebraically and not monotonically in modes.
  classical,
};
[[nodiscard]] std::string to_string(CylinderMatching method);
/// "galerkin" or "classical"; InvalidArgument otherwise.
[[nodiscard]] CylinderMatching cylinder_matching_from_string(const std::string& name);

struct CylinderSolverOptions {
  /// Matching method; galerkin by default.
  CylinderMatching method = CylinderMatching::galerkin;
  /// Gap modes N under the body (classical: 1..400; galerkin: 1..4000, the terms of the interior series summed
  /// term by term beside their closed-form tails; at least min(4000, 4 (h - T) / a), which a slender cylinder over a
  /// deep gap needs); the exterior uses round(N h / (h - T)) + 1 modes.
  int modes = 40;
  /// Edge functions P of the Galerkin matching (1..16); ignored by the classical matching.
  int edge_functions = 8;
  /// True when every field is in its domain; otherwise false with the reason in *why.
  [[nodiscard]] bool IsValid(std::string* why) const;
};

/// The radiation and diffraction solution at one frequency. Indices 0, 1, 2 = Surge, Heave, Pitch (Dof).
struct CylinderResult {
  double omega = 0.0;       ///< [rad/s]
  double wavenumber = 0.0;  ///< k0 [rad/m]
  int modes = 0;            ///< gap modes N used (galerkin: at least 4 (h - T) / a)
  int exterior_modes = 0;   ///< exterior modes (propagating + evanescent) used
  /// A_ij [kg, kg m, kg m^2]: force i from acceleration of mode j, about the reference point.
  Matrix3 added_mass{};
  /// B_ij [kg/s, kg m/s, kg m^2/s]: force i from velocity of mode j.
  Matrix3 radiation_damping{};
  /// Exciting force [N/m] and moment [N m/m] per unit incident wave amplitude, wave direction 0, by
  /// pressure integration of the diffraction solution (Garrett 1971).
  ComplexVector3 excitation{};
  /// Froude-Krylov part (incident-wave pressure only) and the diffraction part (excitation - FK).
  ComplexVector3 froude_krylov{}, diffraction{};
  /// Far-field amplitude of each radiation problem per unit velocity: the coefficient of
  /// cosh k0(z+h)/cosh k0h * H^(1)_m(k0 r)/H^(1)_m(k0 a) * cos(m theta) in phi [m^2/s per m/s].
  ComplexVector3 radiated_amplitude{};
};

/// The solver for one body in one environment (finite depth). Construction validates the input.
class TruncatedCylinderSolver {
 public:
  /// InvalidArgument for a <= 0, T <= 0, T >= depth, infinite depth, NaN anywhere, or bad options.
  TruncatedCylinderSolver(const TruncatedCylinder& body, const Environment& environment,
                          const CylinderSolverOptions& options = {});

  /// The solution at omega [rad/s] > 0 (k0 h <= 300).
  [[nodiscard]] CylinderResult solve(double omega) const;
  /// One result per frequency (order kept).
  [[nodiscard]] std::vector<CylinderResult> solve(std::span<const double> omega) const;

  [[nodiscard]] const TruncatedCylinder& body() const { return body_; }
  [[nodiscard]] const Environment& environment() const { return environment_; }
  [[nodiscard]] const CylinderSolverOptions& options() const { return options_; }

 private:
  TruncatedCylinder body_;
  Environment environment_;
  CylinderSolverOptions options_;
};

}  // namespace nami::hydro
