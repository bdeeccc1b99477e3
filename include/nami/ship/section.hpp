// Linear hydrodynamics of a 2-D ship section of any (symmetric) shape in deep water or finite depth (the Green function
// of ship/detail/finite_depth_section_green.hpp) by the close-fit source
// method of Frank (1967) in its Green's-theorem (potential) form, with the irregular frequencies removed by
// the extended boundary condition of Ogilvie & Shin (1978) (docs/theory/ship.md).
//
// Frame (a ship's, seen from ahead): y horizontal to PORT, z UP, origin on the still water line at the
// centre plane; all quantities per unit length of the section (forces N/m, moments N m/m, masses kg/m).
// Degrees of freedom as capytaine's for a ship (x forward): Sway (+y), Heave (+z), Roll (right-handed about
// the x axis through the reference point (0, reference_z): positive lifts the port side). Complex amplitudes
// follow capytaine: x(t) = Re{X e^{-i omega t}}; the radiation force is omega^2 A xi + i omega B xi.
// Incident waves in the section plane: wave_direction +pi/2 travels towards +y (waves from starboard),
// -pi/2 towards -y (capytaine's angle from +x); the incident elevation is e^{i k y sin(beta)} at y = 0.
//
// Offsets: the starboard half as half-breadths y(z) >= 0 from the keel (first point, y = 0) to the
// waterline (last point, z = 0); the body is mirrored about y = 0.
#pragma once

#include <array>
#include <complex>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "nami/core/environment.hpp"

namespace nami::ship {

using Complex = std::complex<double>;
using Matrix3 = std::array<std::array<double, 3>, 3>;
using ComplexVector3 = std::array<Complex, 3>;

enum SectionDof : int { sway = 0, heave = 1, roll = 2 };
/// "Sway", "Heave", "Roll".
std::string_view section_dof_name(int dof);

/// Half-breadths y [m] >= 0 at heights z [m] <= 0, keel (y = 0) first, waterline (z = 0) last.
struct SectionOffsets {
  std::vector<double> y, z;
  /// InvalidArgument naming the first offending point (sizes, NaN, y < 0, z > 0, the keel not on y = 0, the
  /// last point not on z = 0, repeated points).
  void validate() const;
  [[nodiscard]] double half_beam() const;  ///< y of the waterline point [m]
  [[nodiscard]] double draft() const;      ///< -min z [m]
  [[nodiscard]] double area() const;       ///< immersed area of the whole (mirrored) section [m^2]
};

/// Offsets of simple shapes (points per quarter contour >= 2).
SectionOffsets semicircle_offsets(double radius, int points);
SectionOffsets rectangle_offsets(double half_beam, double draft, int points_bottom, int points_side);

/// Lewis (1929) form z + i y = a (zeta + a1 / zeta + a3 / zeta^3) on |zeta| = 1 from the beam B [m], draft
/// T [m] and area coefficient sigma = area / (B T) [-] (Lewis; Journee & Adegeest 2003, eqs. 3.17-3.21).
struct LewisForm {
  double scale = 0.0;  ///< a [m]
  double a1 = 0.0, a3 = 0.0;
};
/// InvalidArgument when (B/2T, sigma) is outside the range of conventional Lewis forms: no real a3, or a
/// mapping whose derivative vanishes outside or on the unit circle (a looped or re-entrant contour).
LewisForm lewis_form(double beam, double draft, double area_coefficient);
/// Offsets of a Lewis form, `points` >= 3 on the quarter contour.
SectionOffsets lewis_offsets(const LewisForm& form, int points);
/// Heave added mass at infinite frequency (the free surface a rigid-pressure plane phi = 0) of a Lewis form in
/// closed form [kg/m]: A33 = (pi/2) rho a^2 [(1 + a1)^2 + 3 a3^2] (Landweber & de Macagno 1957).
double lewis_heave_added_mass_infinite(const LewisForm& form, double rho);

struct SectionOptions {
  /// Panels on the half contour at least (segments of the offsets are divided evenly to reach it) [-] >= 4.
  int min_panels = 48;
  /// Gauss-Legendre points per panel for the wave part of the Green function [-], 1..16.
  int quadrature_points = 4;
  /// Extended boundary condition (Green's identity = 0 at interior points on the inner waterline).
  bool remove_irregular_frequencies = true;
  /// heave_radiation() at low frequency (K zeta_max <= 4, zeta_max the largest |z_p + z_q + i |y_p - y_q|| between
  /// the section's points) sums its influence matrices as a power series in K, frequency-independent coefficients
  /// computed once per section (docs/theory/ship.md); false: the Green function at every point pair (the reference).
  bool low_frequency_series = true;
  /// Height of the roll axis above the still water line [m] (0: in the waterline).
  double reference_z = 0.0;
  [[nodiscard]] bool IsValid(std::string* why) const;
};

/// The radiation and diffraction solution at one frequency, per unit length.
struct SectionResult {
  double omega = 0.0;       ///< [rad/s]
  double wavenumber = 0.0;  ///< K = omega^2 / g [rad/m]
  /// A_ij [kg/m, kg m/m, kg m^2/m]: force i from acceleration of mode j; B_ij the same from velocity.
  Matrix3 added_mass{}, radiation_damping{};
  /// Exciting force per unit wave amplitude [N/m/m, N m/m/m], index 0: beta = +pi/2, 1: beta = -pi/2,
  /// by pressure integration (Froude-Krylov + diffraction), and by the Haskind relation.
  std::array<ComplexVector3, 2> excitation{}, haskind_excitation{}, froude_krylov{}, diffraction{};
};

/// Heave added mass A_33 [kg/m] and radiation damping B_33 [kg/s/m] per unit length.
struct HeaveCoefficients {
  double added_mass = 0.0, radiation_damping = 0.0;
};

class SectionSolver {
 public:
  /// InvalidArgument for bad offsets or options, a depth [m] not greater than the draft, or NaN in the environment.
  /// In finite depth the incident wave has the wavenumber k0 of k0 tanh(k0 h) = omega^2 / g and heave_radiation()
  /// does not use the low-frequency series; infinite_frequency_added_mass() is deep-water only.
  SectionSolver(const SectionOffsets& offsets, const Environment& environment, const SectionOptions& options = {});
  /// omega [rad/s] > 0 finite.
  [[nodiscard]] SectionResult solve(double omega) const;
  [[nodiscard]] std::vector<SectionResult> solve(std::span<const double> omega) const;
  /// Heave radiation alone (what strip theory needs), omega [rad/s] > 0 finite: the symmetric problem on the
  /// starboard half (half the unknowns, one right-hand side, half the rows); equal to solve(omega)'s heave-heave
  /// added mass and damping to rounding (tests/cpp/ship/test_section.cpp).
  [[nodiscard]] HeaveCoefficients heave_radiation(double omega) const;
  /// Added mass at infinite frequency (phi = 0 on z = 0) [kg/m, ...], same layout.
  [[nodiscard]] Matrix3 infinite_frequency_added_mass() const;
  [[nodiscard]] const SectionOffsets& offsets() const;
  [[nodiscard]] const Environment& environment() const;
  [[nodiscard]] const SectionOptions& options() const;
  [[nodiscard]] int panels() const;  ///< on the whole contour

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

/// A frequency sweep in capytaine's layout: added_mass, radiation_damping (omega, radiating_dof, influenced_dof),
/// excitation_force, Haskind_excitation_force, Froude_Krylov_force, diffraction_force (omega, wave_direction,
/// influenced_dof), row-major in that order.
struct SectionDataset {
  SectionOffsets offsets;
  Environment environment;
  SectionOptions options;
  int panels = 0;
  std::vector<double> omega, wavenumber;
  std::vector<double> wave_direction;  ///< [rad]: +pi/2, -pi/2
  std::vector<std::string> dofs;       ///< "Sway", "Heave", "Roll"
  std::vector<double> added_mass, radiation_damping;
  std::vector<Complex> excitation_force, haskind_excitation_force, Froude_Krylov_force, diffraction_force;
};
SectionDataset solve_dataset(const SectionSolver& solver, std::span<const double> omega);

}  // namespace nami::ship
