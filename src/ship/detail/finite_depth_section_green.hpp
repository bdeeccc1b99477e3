// The 2-D free-surface Green function in water of finite depth h for the section solver, as the deep-water one of
// green_function_2d.hpp plus a smooth correction (docs/theory/ship.md, "Finite depth"):
//
//   G_h(p, q) = ln r + ln r_b + PV int_0^inf [f(k) - 2 e^{-k}/k] dk + i pi Res_{k0} f,
//   f(k) = -2 e^{-kh} (k + K) cosh k(z_p + h) cosh k(z_q + h) cos k(y_p - y_q) / (k (k sinh kh - K cosh kh)),
//
// r_b the distance to the image of q in the bottom z = -h, k0 tanh k0 h = K (Wehausen & Laitone 1960, sec. 13, 2-D;
// John 1950). It satisfies dG/dz = K G on z = 0, dG/dz = 0 on z = -h, and radiates e^{i k0 |y|} waves with
// e^{-i omega t}; the wave term is i pi Res = -2 pi i cosh k0(z_p + h) cosh k0(z_q + h) cos k0 (y_p - y_q) /
// (sinh k0 h cosh k0 h + k0 h). The correction Delta = G_h - G_inf (G_inf of green_function_2d.hpp at the same K) is
//
//   Delta = ln(r_b / h) + PV int_0^inf q(k) dk + i pi [Res_{k0} q + Res_K q],
//   q(k) = f(k) - e^{-kh}/k - e^{k(z_p + z_q)} cos k(y_p - y_q) / k + 2 e^{k(z_p + z_q)} cos k(y_p - y_q) / (k - K),
//
// regular at k = 0 and decaying at least as e^{-kh}: smooth wherever p and q are away from the bottom, so it is
// integrated over the panels by Gauss-Legendre like the deep-water remainder.
#pragma once

#include <complex>

namespace nami::ship::detail {

/// Delta and its gradient with respect to the source point q.
struct DepthCorrection {
  std::complex<double> value, dy_q, dz_q;
};

/// The finite-depth correction for the still-water depth h [m] > 0 and K = omega^2 / g [rad/m] > 0, with the
/// propagating root k0 [rad/m] of k0 tanh(k0 h) = K computed once.
class FiniteDepthCorrection {
 public:
  FiniteDepthCorrection(double K, double depth);
  /// Points in the fluid: -h < z_p, z_q <= 0.
  [[nodiscard]] DepthCorrection operator()(double y_p, double z_p, double y_q, double z_q) const;
  [[nodiscard]] double k0() const { return k0_; }

 private:
  double K_, h_, k0_, dn_prime_k0_;
};

/// The whole finite-depth G(p, q) [-] (for the identity tests): the deep-water function plus the correction.
std::complex<double> finite_depth_green_function(double K, double depth, double y_p, double z_p, double y_q, double z_q);

}  // namespace nami::ship::detail
