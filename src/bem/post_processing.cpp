#include "nami/bem/post_processing.hpp"

#include <Eigen/LU>
#include <cmath>

#include "detail/format.hpp"
#include "nami/core/check.hpp"
#include "nami/core/error.hpp"
#include "nami/bem/kochin.hpp"
#include "nami/bem/near_field_drift.hpp"

namespace nami::bem {

namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& r) {
  Eigen::Matrix3d m;
  m << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return m;
}

}  // namespace

Matrix6d rigid_body_mass_matrix(const RigidBody& body, const Eigen::Vector3d& c) {
  check::positive(body.mass, "mass", "kg");
  if (!body.centre_of_gravity.allFinite()) throw InvalidArgument("centre_of_gravity [m] must be finite");
  if (!body.inertia.allFinite()) throw InvalidArgument("inertia [kg m^2] must be finite");
  const Eigen::Vector3d r = body.centre_of_gravity - c;
  const double m = body.mass;
  Matrix6d M = Matrix6d::Zero();
  M.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  M.topRightCorner<3, 3>() = -m * cross_matrix(r);
  M.bottomLeftCorner<3, 3>() = m * cross_matrix(r);
  M.bottomRightCorner<3, 3>() = body.inertia + m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  return M;
}

Matrix6d hydrostatic_stiffness(const MeshHydrostatics& h, const RigidBody& body, const Eigen::Vector3d& c, const Environment& env) {
  env.validate();
  const double rg = env.rho * env.g, mg = body.mass * env.g;
  const Eigen::Vector3d& b = h.buoyancy_centre;
  const Eigen::Vector3d& G = body.centre_of_gravity;
  // Waterplane moments about c from those about the origin.
  const double A = h.waterplane_area;
  const double sx = h.waterplane_x - c.x() * A, sy = h.waterplane_y - c.y() * A;
  const double ixx = h.waterplane_xx - 2 * c.x() * h.waterplane_x + c.x() * c.x() * A;
  const double iyy = h.waterplane_yy - 2 * c.y() * h.waterplane_y + c.y() * c.y() * A;
  const double ixy = h.waterplane_xy - c.x() * h.waterplane_y - c.y() * h.waterplane_x + c.x() * c.y() * A;
  Matrix6d C = Matrix6d::Zero();
  C(2, 2) = rg * A;
  C(2, 3) = C(3, 2) = rg * sy;
  C(2, 4) = C(4, 2) = -rg * sx;
  C(3, 3) = rg * (iyy + h.volume * (b.z() - c.z())) - mg * (G.z() - c.z());
  C(4, 4) = rg * (ixx + h.volume * (b.z() - c.z())) - mg * (G.z() - c.z());
  C(3, 4) = C(4, 3) = -rg * ixy;
  C(3, 5) = -rg * h.volume * (b.x() - c.x()) + mg * (G.x() - c.x());
  C(4, 5) = -rg * h.volume * (b.y() - c.y()) + mg * (G.y() - c.y());
  return C;
}

Eigen::MatrixXcd raos(const FrequencyResult& r, const Matrix6d& mass, const Matrix6d& stiffness, const RigidBody& body) {
  const double w = r.omega;
  if (!(w > 0) || std::isinf(w)) check::fail("omega", "rad/s", "finite and > 0 for RAOs", w);
  using Complex = std::complex<double>;
  const Eigen::Matrix<Complex, 6, 6> system =
      (-w * w * (mass + r.added_mass) + stiffness + body.mooring_stiffness).cast<Complex>() -
      Complex(0, w) * (r.radiation_damping + body.external_damping).cast<Complex>();
  const Eigen::FullPivLU<Eigen::Matrix<Complex, 6, 6>> lu(system);
  if (!lu.isInvertible())
    throw NumericalError(detail::format("RAOs at omega = {} rad/s: the equations of motion are singular (a mode without "
                                        "restoring or inertia?)", w));
  Eigen::MatrixXcd out(r.excitation.rows(), 6);
  for (Eigen::Index h = 0; h < r.excitation.rows(); ++h) out.row(h) = lu.solve(r.excitation.row(h).transpose()).transpose();
  if (!out.allFinite()) throw NumericalError(detail::format("RAOs at omega = {} rad/s are not finite", w));
  return out;
}

void add_raos(BemResults& results, const Mesh& mesh, const RigidBody& body) {
  const auto& c = results.options.rotation_centre;
  const Matrix6d M = rigid_body_mass_matrix(body, c);
  const Matrix6d C = hydrostatic_stiffness(mesh.hydrostatics(), body, c, results.environment);
  for (auto& f : results.frequencies)
    if (f.omega > 0 && std::isfinite(f.omega)) f.raos = raos(f, M, C, body);
  add_drift_forces(results);  // the freely floating body's far-field drift from these motions
  add_near_field_drift(results, mesh);  // and its near-field drift, where the solver kept the hull flow
}

}  // namespace nami::bem
