// The 2-D deep-water free-surface Green function of the section solver (frame: y horizontal, z up, still
// water z = 0, fluid z < 0; complex amplitudes Re{X e^{-i omega t}}; K = omega^2 / g):
//
//   G(p, q) = ln r - ln r' + 2 PV int_0^inf e^{k (z_p + z_q)} cos k (y_p - y_q) / (K - k) dk
//             - 2 pi i e^{K (z_p + z_q)} cos K (y_p - y_q)
//           = ln r - ln r' - 2 Re[e^w E1(w)] - 2 pi i e^w,      w = K (z_p + z_q + i |y_p - y_q|),
//
// r = |p - q|, r' = |p - q'| with q' the image of q above the surface (Wehausen & Laitone 1960, eq. 13.31 in
// 2-D; Frank 1967). It satisfies dG/dz = K G on z = 0 and radiates e^{i K |y|} waves (outgoing with e^{-i omega
// t}). The E1 form of the principal-value integral is checked against direct quadrature (tests/cpp/ship).
// Split for the panel integrals: G = ln r + ln r' + W, where ln r and ln r' are integrated over each straight
// panel in closed form and the remainder W = -2 Re[e^w E1(w) + ln w] + 2 ln K - 2 pi i e^w is smooth (its
// gradient is only logarithmically singular where p and q meet on the free surface) and integrated by
// Gauss-Legendre. d/dw [e^w E1(w) + ln w] = e^w E1(w).
#pragma once

#include <cmath>
#include <complex>

namespace nami::ship::detail {

using Complex = std::complex<double>;

/// H(w) = e^w E1(w) + ln w, its derivative H'(w) = e^w E1(w), and e^w, for Re w <= 0, Im w >= 0, w != 0.
struct HFunction {
  Complex h, dh, e;
};
/// By graded Taylor cells where 1/8 <= |w| < 40 (cells of |w| / 8 to |w| / 16), by the asymptotic series of E1 where
/// |w| >= 40 (tested against h_function_direct), by h_function_direct where |w| < 1/8.
HFunction h_function(Complex w);
/// By the series (A&S 5.1.11) or the continued fraction (5.1.22) of E1 (the reference).
HFunction h_function_direct(Complex w);

/// K [rad/m] > 0 finite with 2 ln K, computed once per frequency.
struct WaveNumber {
  explicit WaveNumber(double k) : value(k), two_log(2.0 * std::log(k)) {}
  double value, two_log;
};

struct GreenRemainder {
  Complex value;  ///< W
  Complex dy_q;   ///< dW / dy_q (source point)
  Complex dz_q;   ///< dW / dz_q
};

/// W(p, q) and its gradient with respect to the source point q, for K [rad/m] > 0 finite; z_p + z_q < 0 or
/// y_p != y_q (w != 0).
GreenRemainder green_remainder(double K, double y_p, double z_p, double y_q, double z_q);
GreenRemainder green_remainder(const WaveNumber& K, double y_p, double z_p, double y_q, double z_q);
/// The same from h_function_direct (the reference of the Taylor cells).
GreenRemainder green_remainder_direct(double K, double y_p, double z_p, double y_q, double z_q);

/// The whole G(p, q) (for checks and field points): ln r - ln r' - 2 Re[e^w E1(w)] - 2 pi i e^w.
Complex green_function(double K, double y_p, double z_p, double y_q, double z_q);

/// Straight-panel integrals of the Rankine part: int ln|p - q| ds_q and int d/dn_q ln|p - q| ds_q over the
/// segment a -> b with the unit normal n (constant). `on_panel`: p is the panel's own midpoint (principal
/// value: the normal-derivative integral is 0).
struct RankineIntegrals {
  double log = 0.0, normal = 0.0;
};
RankineIntegrals rankine_panel(double py, double pz, double ay, double az, double by, double bz, double ny, double nz, bool on_panel);

}  // namespace nami::ship::detail
