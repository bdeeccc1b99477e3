// A frequency sweep of the floating rectangle as one dataset, laid out as capytaine's (names and
// dimensions): coordinates omega, radiating_dof, influenced_dof, wave_direction; variables added_mass,
// radiation_damping (omega, radiating_dof, influenced_dof), excitation_force, diffraction_force,
// Froude_Krylov_force (omega, wave_direction, influenced_dof), plus reflection and transmission of the
// fixed body and of the floating body, raos (omega, wave_direction, radiating_dof) and drift_force
// (omega, wave_direction). Complex values in capytaine's convention Re{X e^{-i omega t}}. Arrays are
// row-major over their dimensions in the order given.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "nami/hydro/motions.hpp"
#include "nami/hydro/rectangle.hpp"

namespace nami::hydro {

struct RectangleDataset {
  Rectangle body;
  Environment environment;
  SolverOptions options;
  ResolvedBody mass_properties;
  std::vector<double> omega;           ///< [rad/s]
  std::vector<double> wavenumber;      ///< k0 [rad/m]
  std::vector<double> wave_direction;  ///< beta [rad]: 0 and pi
  std::vector<std::string> dofs;       ///< "Surge", "Heave", "Pitch"
  std::vector<double> added_mass, radiation_damping;  ///< (omega, radiating_dof, influenced_dof)
  std::vector<Complex> excitation_force, haskind_excitation_force, diffraction_force, Froude_Krylov_force;  ///< (omega, wave_direction, influenced_dof)
  std::vector<Complex> reflection, transmission;              ///< fixed body (omega, wave_direction)
  std::vector<Complex> raos;                                  ///< (omega, wave_direction, radiating_dof) [m/m, rad/m]
  std::vector<Complex> total_reflection, total_transmission;  ///< floating body (omega, wave_direction)
  std::vector<double> drift_force;        ///< floating body, far field [N/m/m^2] (omega, wave_direction)
  std::vector<double> drift_force_fixed;  ///< fixed body, far field (omega, wave_direction)
  std::vector<double> drift_force_near_field;  ///< fixed body by pressure integration (empty unless asked)
  std::vector<double> drift_coefficient_CT;    ///< C_T of the paper's 1-DOF models (omega), beta = 0
  std::vector<ConvergenceSummary> convergence;  ///< (omega)
  /// Points (x, y) [m] where the pressure was asked for, and the linear dynamic pressure per unit wave
  /// amplitude [Pa/m] there, (omega, wave_direction, point): of the floating body (diffraction plus the
  /// radiation of its motions) and of the fixed body. On the free surface (y = 0, |x| >= b) the
  /// elevation is pressure / (rho g) (free_surface_elevation, NaN elsewhere).
  std::vector<std::array<double, 2>> points;
  std::vector<Complex> pressure, pressure_fixed, free_surface_elevation;
};

/// Solves every frequency (validated, any order) and assembles the dataset. near_field adds the
/// pressure-integrated drift of the fixed body (slower).
RectangleDataset solve_dataset(const RectangleSolver& solver, std::span<const double> omega, const BodyProperties& properties,
                               bool near_field = false, std::span<const std::array<double, 2>> points = {});

}  // namespace nami::hydro
