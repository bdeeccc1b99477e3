// The free-surface Green function in water of finite depth h (docs/theory/green_functions.md, section 2).
//
// John's (1950) integral form, in the notation of include/nami/bem/green_function.hpp (Wehausen &
// Laitone 1960, section 13; time factor e^{-i omega t}):
//
//   G = 1/r + 1/r2 + PV int_0^inf N(k) / Delta(k) J0(kR) dk + i pi N(k0) / Delta'(k0) J0(k0 R),
//   N(k) = (k + nu) [e^{k(z+zeta)} + e^{k(z-zeta-2h)} + e^{k(zeta-z-2h)} + e^{-k(z+zeta+4h)}],
//   Delta(k) = (k - nu) - (k + nu) e^{-2kh},
//
// r2 the distance to the source's image in the seabed, (xi_x, xi_y, -2h - zeta). Two exact methods
// (the references; the default is the fast method below):
//   R >= 0.5 h   John's (1950) eigenfunction series (also Newman 1985)
//                G = 2 pi C0 cosh k0(z+h) cosh k0(zeta+h) [i J0(k0 R) - Y0(k0 R)]
//                    + 4 sum_m C_m cos k_m(z+h) cos k_m(zeta+h) K0(k_m R),
//                C0 = (k0^2 - nu^2) / ((k0^2 - nu^2) h + nu), C_m = (k_m^2 + nu^2) / ((k_m^2 + nu^2) h - nu),
//                k_m the evanescent roots of nu = -k tan(kh) (waves::evanescent_wavenumbers), summed
//                while k_m R <= 40 (K0 < 1e-18);
//   R < 0.5 h    the integral with the deep-water function at nu subtracted (which carries the
//                logarithmic singularity at the free surface), the remainder's two poles (nu and k0)
//                removed by Gaussian-windowed pole terms whose principal values vanish, and the rest
//                integrated by composite 16-point Gauss-Legendre quadrature (one panel set when the
//                poles are closer than 1e-3 sigma, k0 h > 4.7).
// The seabed image 1/r2 is part of G_wave (singular where x and xi both approach the seabed). Both
// methods hold at every k0 h (tested from 0.01 to 300); there is no hand-over to the deep-water function,
// whose difference from this one falls only algebraically with h (tests: faster than h^-2).
//
// The fast method (the default below R = table_radius h; docs/theory/green_functions.md, section 2.3):
// the integral's remainder N / Delta - (k + nu) e^{k(z+zeta)} / (k - nu) is a sum of four exponentials
// e^{k v} in the combinations v1 = z + zeta - 2h, v2,3 = +-(z - zeta) - 2h, v4 = -(z + zeta) - 4h, all
// <= -h, so its PV integral is A(R, v1) + B(R, v2) + B(R, v3) + B(R, v4) with two functions of two
// variables,
//   A(R, v) = PV int (k + nu)^2 e^{kv} J0(kR) / ((k - nu) Delta(k)) dk,
//   B(R, v) = PV int (k + nu) e^{kv} J0(kR) / Delta(k) dk,
// smooth (harmonic, singular only at distance >= h). Per frequency they are tabulated with their R- and
// v-derivatives on a square grid of step h / 30 by the integral method's quadrature (one matrix product
// per table), and read by 6 x 6-point Lagrange interpolation; with the deep-water function at nu, the
// seabed image and the exact residue term, G_wave costs about one deep-water evaluation plus four
// interpolations (~0.8 us, 4-7 ms per frequency to build). Beyond table_radius h, John's series.
#pragma once

#include <memory>
#include <vector>

#include "nami/bem/green_function.hpp"

namespace nami::bem {

/// Which method FiniteDepthGreenFunction uses at a given R/h.
enum class FiniteDepthMethod { automatic, john_series, integral, tabulated };

class FiniteDepthGreenFunction final : public GreenFunction {
 public:
  /// omega [rad/s] > 0, env.depth [m] finite and > 0, env.g [m/s^2] > 0.
  FiniteDepthGreenFunction(double omega, const Environment& env);
  [[nodiscard]] WavePart wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const override;
  /// One evaluation (tables or John's series) for both gradients: grad_xi has the opposite horizontal part and
  /// the zeta-derivative, which the same terms give with z and zeta exchanged.
  [[nodiscard]] WavePartPair wave_part_pair(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const override;
  [[nodiscard]] double omega() const override { return omega_; }
  [[nodiscard]] double wavenumber() const override { return k0_; }
  /// The wave part by a chosen method (tests compare the two in their overlap). john_series needs R > 0.
  [[nodiscard]] WavePart wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, FiniteDepthMethod method) const;
  /// R/h above which the automatic method uses John's series (the tables' extent).
  static constexpr double table_radius = 2.0;
  /// R/h below which FiniteDepthMethod::integral is accurate (its panels are sized for kR <= k h / 2).
  static constexpr double series_threshold = 0.5;

  struct Tables;  // the per-frequency tables of A and B (src/bem/finite_depth_green.cpp)

 private:
  // source_gradient, when not null, receives grad_xi.
  [[nodiscard]] WavePart evaluate(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, FiniteDepthMethod method,
                                  Eigen::Vector3cd* source_gradient) const;
  [[nodiscard]] WavePart john_series(double R, double dx, double dy, double z, double zeta, Eigen::Vector3cd* source_gradient) const;
  [[nodiscard]] WavePart integral(double R, double dx, double dy, double z, double zeta) const;
  [[nodiscard]] WavePart tabulated(double R, double dx, double dy, double z, double zeta, Eigen::Vector3cd* source_gradient) const;
  double omega_, g_, h_, nu_, k0_;
  std::vector<double> evanescent_;  // k_m [rad/m], m = 1..
  std::shared_ptr<const Tables> tables_;
};

}  // namespace nami::bem
