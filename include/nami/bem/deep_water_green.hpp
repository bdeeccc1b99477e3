// The free-surface Green function in deep water (docs/theory/green_functions.md, section 1).
//
// With nu = omega^2 / g, R the horizontal distance between x and xi, X = nu R >= 0 and
// Y = nu (z + zeta) <= 0, the wave part of G (include/nami/bem/green_function.hpp) is
//
//     G_wave = 2 nu F(X, Y),   F(X, Y) = PV int_0^inf e^{tY} J0(tX) / (t - 1) dt + i pi e^Y J0(X)
//
// (Wehausen & Laitone 1960, section 13; Newman 1985, with the time factor e^{-i omega t}: the residue
// term i pi e^Y J0 makes the waves outgoing, F ~ i pi e^Y H0^(1)(X) as X -> inf).
// The real part F0 is evaluated in three regions of rho = sqrt(X^2 + Y^2):
//   rho < 2        the exact representation F0 = e^Y [F0(X, 0) - int_0^-Y e^u (X^2 + u^2)^(-1/2) du],
//                  F0(X, 0) = -(pi/2) [H0(X) + Y0(X)] (Struve, Bessel), by series or Gauss-Legendre,
//   2 <= rho <= 28 6 x 6-point Lagrange interpolation in tables of F0 and dF0/dX (step 0.1) that are
//                  built once from the exact series,
//   rho > 28       the far-field expansion -pi e^Y Y0(X) - sum_n n! P_n(-Y/rho) / rho^(n+1).
// The imaginary part is pi e^Y J0(X) in every region, and dF/dY = F + 1/rho (exact).
#pragma once

#include <complex>
#include <memory>

#include "nami/bem/green_function.hpp"

namespace nami::bem {

/// F(X, Y) and its partial derivatives (non-dimensional).
struct DeepWaterIntegral {
  std::complex<double> value;  ///< F
  std::complex<double> d_dX;   ///< dF/dX
  std::complex<double> d_dY;   ///< dF/dY
};

/// F(X, Y) for X = nu R >= 0, Y = nu (z + zeta) <= 0, not both 0 (the logarithmic singularity);
/// throws InvalidArgument otherwise. Relative error below 1e-7 (docs/verification.md).
DeepWaterIntegral deep_water_integral(double X, double Y);

/// The same by the exact representation everywhere (series, Struve functions and Gauss-Legendre
/// quadrature of Newman's integral; a few microseconds): the tables of deep_water_integral are built
/// from it. Valid for rho < 40.
DeepWaterIntegral deep_water_integral_exact(double X, double Y);

/// The deep-water Green function at omega [rad/s] (> 0) and gravity env.g; env.depth is ignored.
class DeepWaterGreenFunction final : public GreenFunction {
 public:
  DeepWaterGreenFunction(double omega, double g);
  [[nodiscard]] WavePart wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const override;
  /// One evaluation: G_wave depends on R and z + zeta only, so grad_xi = (-dG/dx, -dG/dy, dG/dz).
  [[nodiscard]] WavePartPair wave_part_pair(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const override;
  [[nodiscard]] double omega() const override { return omega_; }
  [[nodiscard]] double wavenumber() const override { return nu_; }

 private:
  double omega_, nu_;
};

}  // namespace nami::bem
