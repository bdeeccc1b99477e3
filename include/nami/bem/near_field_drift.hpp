// The near-field mean drift force and moment of the panel method: direct integration of the second-order
// mean pressure over the mean wetted surface and the waterline (Pinkster 1980; Faltinsen 1990, ch. 5; WAMIT
// User Manual v7, the mean drift by pressure integration of its .9 file), in all six dofs, for the fixed and the
// freely floating body; docs/theory/drift_force.md, section 4; docs/verification.md, "Issue 10: near-field drift" and
// "Issue 10 (nearfloat)". The rotation is completed to second order about the rotation centre c (the RAOs' reference
// point): the horizontal drift does not depend on c, the heave force, roll and pitch moments do (section 4).
//
// Per unit wave amplitude squared, time averages <a b> = Re(a conj(b)) / 2 of complex amplitudes of
// Re{X e^{-i omega t}}, n the normal out of the body, N = (n, (x - c) x n) the generalised normal about the
// rotation centre c, X = xi + alpha x (x - c) the body's first-order displacement (xi translation, alpha
// rotation vector: the RAOs), Phi the total first-order potential (incident + diffracted + radiated):
//   waterline:   -(rho g / 2) integral over the waterline of <zeta_r^2> N / sqrt(1 - n_z^2) dl,
//                zeta_r = (i omega / g) Phi(z = 0) - X_z  (the relative wave elevation; the slant height of
//                the strip of hull between z = 0 and zeta_r divides by sqrt(1 - n_z^2), 1 on wall sides);
//   velocity:    (rho / 2) integral over S of <|grad Phi|^2> N dS;
//   motion:      rho integral over S of <X . grad dPhi/dt> N dS;
//   rotation:    <alpha x F1> (force) and <xi x F1 + alpha x M1> (moment), (F1, M1) the first-order hydrodynamic
//                force and moment about c (excitation + radiation); with the hydrostatic terms below this is
//                Pinkster's alpha x (M x_G'') for a free body;
//   hydrostatic: the second-order change of the hydrostatic force on the body-fixed surface (the exact
//                rotation x - c -> xi + R (x - c), R = I + [alpha]x + [alpha]x^2 / 2: rotation vector), from the
//                waterplane integrals: docs/theory/drift_force.md, eqs. (N6)-(N7).
// The fluid velocity on the hull is the solver's (solver.hpp, SolverOptions::hull_flow and hull_velocity: the
// potential's tangential gradient on smooth hulls, the source distribution's velocity next to sharp edges);
// Phi at a waterline segment is the adjacent panel's centroid value extrapolated with that velocity.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "nami/bem/mesh.hpp"
#include "nami/bem/solver.hpp"
#include "nami/core/environment.hpp"

namespace nami::bem {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// One segment of the mean waterline: a hull panel's edge on z = 0.
struct WaterlineSegment {
  std::size_t panel = 0;   ///< index of the hull panel the edge belongs to
  Eigen::Vector3d a, b;    ///< end points [m] (z = 0)
};

/// The hull panels' edges lying on z = 0 (within `tolerance` [m]).
std::vector<WaterlineSegment> waterline_segments(const Mesh& mesh, double tolerance = 1e-6);

/// The five parts of the near-field mean drift, each (Surge, Sway, Heave [N/m^2], Roll, Pitch, Yaw [N m/m^2]).
struct NearFieldDrift {
  Vector6d waterline = Vector6d::Zero(), velocity = Vector6d::Zero(), motion = Vector6d::Zero(), rotation = Vector6d::Zero(),
           hydrostatic = Vector6d::Zero();
  [[nodiscard]] Vector6d total() const { return waterline + velocity + motion + rotation + hydrostatic; }
};

/// The near-field mean drift per unit wave amplitude squared in the wave of column `heading` of `result`
/// (solved with SolverOptions::hull_flow on `mesh`), the body fixed (motion = nullptr) or moving with the
/// complex displacements `motion` (6 dofs per unit wave amplitude [m/m, rad/m], about `centre` [m], the
/// solver's rotation centre). Throws InvalidArgument when the result has no hull flow for this mesh or heading,
/// or a waterline panel is horizontal.
NearFieldDrift near_field_drift(const Mesh& mesh, const FrequencyResult& result, std::size_t heading, const Eigen::VectorXcd* motion,
                                const Environment& environment, const Eigen::Vector3d& centre);

/// Fills FrequencyResult::drift_force_near_field, the freely floating body's near-field drift, at every finite
/// omega > 0 of `results` solved on `mesh` with SolverOptions::hull_flow and with RAOs (add_raos calls it); the
/// fixed body's drift_force_near_field_fixed is the solver's.
void add_near_field_drift(BemResults& results, const Mesh& mesh);

}  // namespace nami::bem
