// Post-processing of the panel method: the rigid-body mass matrix, the hydrostatic stiffness from the
// mesh (WAMIT User Manual v7, eqs. 3.1-3.2; capytaine's compute_hydrostatic_stiffness) and the RAOs of the
// freely floating body, about the rotation centre c and in capytaine's convention
//     (-omega^2 (M + A) - i omega (B + B_ext) + C + K_mooring) xi = F_ex        (Re{xi e^{-i omega t}}).
#pragma once

#include <Eigen/Core>

#include "nami/bem/mesh.hpp"
#include "nami/bem/solver.hpp"
#include "nami/core/environment.hpp"

namespace nami::bem {

struct RigidBody {
  double mass = 0.0;                                            ///< [kg], > 0
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();  ///< [m], mesh frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();            ///< about the centre of gravity [kg m^2]
  Matrix6d mooring_stiffness = Matrix6d::Zero();                ///< K [N/m, N m/rad], about c
  Matrix6d external_damping = Matrix6d::Zero();                 ///< B_ext [N s/m, N m s/rad], about c
};

/// M about c: [[m I, -m [r]x], [m [r]x, I_G + m (|r|^2 I - r r^T)]] with r = G - c.
Matrix6d rigid_body_mass_matrix(const RigidBody& body, const Eigen::Vector3d& rotation_centre);

/// C about c: C33 = rho g A_WP, C34 = rho g S_y, C35 = -rho g S_x, C44 = rho g (I_yy + V (z_B - z_c)) - m g (z_G - z_c),
/// C55 = rho g (I_xx + V (z_B - z_c)) - m g (z_G - z_c), C45 = -rho g I_xy, C46 = -rho g V (x_B - x_c) + m g (x_G - x_c),
/// C56 = -rho g V (y_B - y_c) + m g (y_G - y_c), with the waterplane moments S, I taken about c (C43 = C34, C53 = C35, C54 = C45).
Matrix6d hydrostatic_stiffness(const MeshHydrostatics& hydrostatics, const RigidBody& body, const Eigen::Vector3d& rotation_centre,
                               const Environment& environment);

/// RAOs (wave direction, dof) per unit wave amplitude [m/m, rad/m] at one finite frequency > 0. Throws
/// InvalidArgument at omega = 0 or inf (not defined there) and NumericalError for a singular system.
Eigen::MatrixXcd raos(const FrequencyResult& result, const Matrix6d& mass, const Matrix6d& stiffness, const RigidBody& body);

/// Fills FrequencyResult::raos at every finite omega > 0 of `results` (the limits keep none), with the
/// mass matrix of `body` and the hydrostatic stiffness of `mesh`, both about the solver's rotation centre, then the
/// freely floating body's far-field drift (drift_force) and, where the solver kept the hull flow, its near-field drift
/// (drift_force_near_field, near_field_drift.hpp).
void add_raos(BemResults& results, const Mesh& mesh, const RigidBody& body);

}  // namespace nami::bem
