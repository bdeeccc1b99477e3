// Near-field (pressure integration) mean drift (include/nami/bem/near_field_drift.hpp,
// docs/theory/drift_force.md section 4).
#include "nami/bem/near_field_drift.hpp"

#include <type_traits>

#include <cmath>
#include <string>

#include "detail/format.hpp"
#include "nami/bem/post_processing.hpp"
#include "nami/core/complex.hpp"
#include "nami/core/error.hpp"

namespace nami::bem {

namespace near_field_drift_detail {

using Vector3c = Eigen::Vector3cd;

// a x b of complex vectors. Not Eigen's a.cross(b): for complex scalars Eigen returns conj(a x b)
// (Eigen/src/Geometry/OrthoMethods.h), which turned the rotation's displacement alpha x r into conj(alpha) x r.
Vector3c plain_cross(const Vector3c& a, const Vector3c& b) {
  return {a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0)};
}

// <a b> for complex amplitudes of Re{a e^{-i omega t}}.
double mean(Complex a, Complex b) { return 0.5 * (a * std::conj(b)).real(); }
// <a x b> and <a . b> of complex vectors.
Eigen::Vector3d mean_cross(const Vector3c& a, const Vector3c& b) { return 0.5 * plain_cross(a, b.conjugate()).real(); }
double mean_dot(const Vector3c& a, const Vector3c& b) { return 0.5 * (a.array() * b.conjugate().array()).sum().real(); }

Vector6d generalised(const Eigen::Vector3d& force, const Eigen::Vector3d& moment) {
  Vector6d out;
  out << force, moment;
  return out;
}

// The integral over the waterplane of a function known to be a quadratic polynomial in (x, y): its coefficients
// from six values, then the waterplane's moments (exact).
// Values are evaluated into F's own (plain) result type: Eigen expressions held by auto would refer to these
// locals after the return.
template <class F>
auto waterplane_integral(const MeshHydrostatics& h, const F& f) -> std::decay_t<decltype(f(0.0, 0.0))> {
  using Value = std::decay_t<decltype(f(0.0, 0.0))>;
  const Value f00 = f(0.0, 0.0), fp0 = f(1.0, 0.0), fm0 = f(-1.0, 0.0), f0p = f(0.0, 1.0), f0m = f(0.0, -1.0), f11 = f(1.0, 1.0);
  const Value ax = 0.5 * (fp0 - fm0), ay = 0.5 * (f0p - f0m), axx = 0.5 * (fp0 + fm0) - f00, ayy = 0.5 * (f0p + f0m) - f00;
  const Value axy = f11 - f00 - ax - ay - axx - ayy;
  return f00 * h.waterplane_area + ax * h.waterplane_x + ay * h.waterplane_y + axx * h.waterplane_xx + ayy * h.waterplane_yy +
         axy * h.waterplane_xy;
}

// The second-order mean hydrostatic force and moment about c on the body-fixed wetted surface of a body displaced by
// x - c -> xi + R (x - c), R = I + [alpha]x + [alpha]x^2 / 2, from closing it with its body-fixed waterplane:
// F = -rho g integral over WP of (<X_z^(2)> e_z + <X_z (alpha x e_z)>) dA,
// M = (rho g V / 2) <alpha x (alpha x r_B)> x e_z - rho g integral over WP of (<X_z^(2)> r x e_z + <X_z (X x e_z)> +
//     <X_z alpha> r_z - <X_z (r . alpha)> e_z) dA, with r = x - c on z = 0, X = xi + alpha x r, X^(2) = alpha x (alpha x r) / 2.
Vector6d hydrostatic_part(const MeshHydrostatics& h, const Vector3c& xi, const Vector3c& alpha, const Eigen::Vector3d& c, const Environment& env) {
  const double rg = env.rho * env.g;
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
  const Vector3c alpha_ez = plain_cross(alpha, ez.cast<Complex>());
  auto displacement = [&](const Eigen::Vector3d& r) -> Vector3c { return xi + plain_cross(alpha, r.cast<Complex>()); };
  // <X^(2)> = <alpha (alpha . r) - r |alpha|^2> / 2.
  auto second_order = [&](const Eigen::Vector3d& r) -> Eigen::Vector3d {
    const Complex alpha_r = (alpha.array() * r.cast<Complex>().array()).sum();
    Eigen::Vector3d out;
    for (int d = 0; d < 3; ++d) out(d) = 0.5 * (mean(alpha(d), alpha_r) - r(d) * mean_dot(alpha, alpha));
    return out;
  };
  auto at = [&](double x, double y) { return Eigen::Vector3d(x - c.x(), y - c.y(), -c.z()); };
  Eigen::Vector3d force = -rg * waterplane_integral(h, [&](double x, double y) -> Eigen::Vector3d {
    const Eigen::Vector3d r = at(x, y);
    const Complex Xz = displacement(r).z();
    return second_order(r).z() * ez + Eigen::Vector3d(mean(Xz, alpha_ez.x()), mean(Xz, alpha_ez.y()), 0.0);
  });
  const Eigen::Vector3d rB = h.buoyancy_centre - c;
  Eigen::Vector3d moment = rg * h.volume * second_order(rB).cross(ez);
  moment -= rg * waterplane_integral(h, [&](double x, double y) -> Eigen::Vector3d {
    const Eigen::Vector3d r = at(x, y);
    const Vector3c X = displacement(r);
    const Complex Xz = X.z(), alpha_r = (alpha.array() * r.cast<Complex>().array()).sum();
    Eigen::Vector3d v = second_order(r).z() * r.cross(ez);
    v += Eigen::Vector3d(mean(Xz, X.y()), -mean(Xz, X.x()), 0.0);  // <X_z (X x e_z)>, X x e_z = (X_y, -X_x, 0)
    for (int d = 0; d < 3; ++d) v(d) += mean(Xz, alpha(d)) * r.z();
    v.z() -= mean(Xz, alpha_r);
    return v;
  });
  return generalised(force, moment);
}

}  // namespace near_field_drift_detail

std::vector<WaterlineSegment> waterline_segments(const Mesh& mesh, double tolerance) {
  std::vector<WaterlineSegment> out;
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const auto& p = mesh.panels[i];
    for (int k = 0; k < p.vertex_count; ++k) {
      const Eigen::Vector3d& a = p.vertices[static_cast<std::size_t>(k)];
      const Eigen::Vector3d& b = p.vertices[static_cast<std::size_t>((k + 1) % p.vertex_count)];
      if (std::abs(a.z()) <= tolerance && std::abs(b.z()) <= tolerance && (b - a).norm() > 0)
        out.push_back({i, Eigen::Vector3d(a.x(), a.y(), 0.0), Eigen::Vector3d(b.x(), b.y(), 0.0)});
    }
  }
  return out;
}

NearFieldDrift near_field_drift(const Mesh& mesh, const FrequencyResult& r, std::size_t heading, const Eigen::VectorXcd* motion,
                                const Environment& env, const Eigen::Vector3d& c) {
  using namespace near_field_drift_detail;
  const auto nb = static_cast<Eigen::Index>(mesh.size());
  const auto column = static_cast<Eigen::Index>(6 + heading);
  if (r.hull_potential.rows() != nb || r.hull_velocity.rows() != 3 * nb || r.hull_potential.cols() <= column)
    throw InvalidArgument(detail::format("near_field_drift: the result at omega = {} rad/s has no hull flow for this mesh ({} panels) and "
                                         "heading {} (solve with SolverOptions::hull_flow = true)", r.omega, nb, heading));
  if (motion && motion->size() != 6) throw InvalidArgument("motion [m/m, rad/m] must have 6 dofs, got " + std::to_string(motion->size()));
  const double omega = r.omega, rho = env.rho, g = env.g;
  Eigen::VectorXcd xi6 = motion ? *motion : Eigen::VectorXcd::Zero(6);
  const Vector3c xi = xi6.head<3>(), alpha = xi6.tail<3>();
  // The total potential and velocity on the hull: fixed-body wave plus sum_k (-i omega xi_k) (radiation k).
  const Eigen::VectorXcd velocity_amplitudes = (-I * omega) * xi6;
  const Eigen::VectorXcd phi = r.hull_potential.col(column) + r.hull_potential.leftCols(6) * velocity_amplitudes;
  const Eigen::VectorXcd u = r.hull_velocity.col(column) + r.hull_velocity.leftCols(6) * velocity_amplitudes;
  const auto geometry = mesh.geometry();
  auto normal6 = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& n) { return generalised(n, (x - c).cross(n)); };
  auto displacement = [&](const Eigen::Vector3d& x) -> Vector3c { return xi + plain_cross(alpha, (x - c).cast<Complex>()); };

  NearFieldDrift out;
  for (const auto& s : waterline_segments(mesh)) {
    const auto& pg = geometry[s.panel];
    const double slant = std::sqrt(std::max(0.0, 1.0 - pg.normal.z() * pg.normal.z()));
    if (!(slant > 1e-3))
      throw InvalidArgument(detail::format("near_field_drift: hull panel {} has an edge on the waterline but lies flat (n_z = {}): no "
                                           "waterline strip", s.panel + 1, pg.normal.z()));
    const auto i = static_cast<Eigen::Index>(s.panel);
    // Two Gauss points along the edge: zeta_r is linear along it (the centroid value extrapolated with the panel's
    // velocity, and the body's linear displacement), so zeta_r^2 (x - c) x n is integrated exactly.
    const double half = 0.5 * (s.b - s.a).norm();
    for (double t : {-1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0)}) {
      const Eigen::Vector3d x = 0.5 * (s.a + s.b) + 0.5 * t * (s.b - s.a);
      const Complex phi_wl = phi(i) + (x - pg.centroid).cast<Complex>().dot(u.segment<3>(3 * i));
      const Complex zeta_r = I * omega / g * phi_wl - displacement(x).z();
      out.waterline += -0.5 * rho * g * mean(zeta_r, zeta_r) * half / slant * normal6(x, pg.normal);
    }
  }
  for (Eigen::Index i = 0; i < nb; ++i) {
    const auto& pg = geometry[static_cast<std::size_t>(i)];
    const Vector3c ui = u.segment<3>(3 * i);
    const Vector6d N = normal6(pg.centroid, pg.normal) * pg.area;
    out.velocity += 0.5 * rho * mean_dot(ui, ui) * N;
    out.motion += rho * mean_dot(displacement(pg.centroid), (-I * omega) * ui) * N;  // grad dPhi/dt = -i omega grad Phi
  }
  if (motion) {
    // First-order hydrodynamic force and moment about c: excitation + radiation (omega^2 A + i omega B)^T xi.
    const Eigen::VectorXcd first = r.excitation.row(static_cast<Eigen::Index>(heading)).transpose() +
                                   (omega * omega * r.added_mass.transpose() + I * omega * r.radiation_damping.transpose()).cast<Complex>() * xi6;
    const Vector3c F1 = first.head<3>(), M1 = first.tail<3>();
    out.rotation = generalised(mean_cross(alpha, F1), mean_cross(xi, F1) + mean_cross(alpha, M1));
    out.hydrostatic = hydrostatic_part(mesh.hydrostatics(), xi, alpha, c, env);
  }
  return out;
}

void add_near_field_drift(BemResults& results, const Mesh& mesh) {
  const auto& c = results.options.rotation_centre;
  const auto headings = static_cast<Eigen::Index>(results.wave_directions.size());
  for (auto& f : results.frequencies) {
    if (!(f.omega > 0) || std::isinf(f.omega) || f.hull_potential.size() == 0 || f.raos.rows() != headings) continue;
    f.drift_force_near_field = Eigen::MatrixXd::Zero(headings, 6);
    for (Eigen::Index h = 0; h < headings; ++h) {
      const Eigen::VectorXcd xi = f.raos.row(h).transpose();
      f.drift_force_near_field.row(h) =
          near_field_drift(mesh, f, static_cast<std::size_t>(h), &xi, results.environment, c).total().transpose();
    }
  }
}

}  // namespace nami::bem
