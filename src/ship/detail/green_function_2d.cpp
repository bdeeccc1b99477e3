#include "ship/detail/green_function_2d.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "nami/core/constants.hpp"
#include "nami/core/error.hpp"
#include "nami/ship/exponential_integral.hpp"

namespace nami::ship::detail {

namespace green_function_2d {
constexpr double euler_gamma = 0.577215664901532860606512090082402431;

// H(w) = e^w E1(w) + ln w, H'(w) = e^w E1(w) and e^w from one evaluation. Where E1 itself is summed by its
// series (A&S 5.1.11; the region |w| <= 4 or |w| + Re w <= 12 of exponential_integral.cpp) the series is summed
// here once, in the form that also avoids the cancellation of the two large terms of H near w = 0:
// H = e^w (-gamma - S(w)) + (1 - e^w) ln w with S = sum_{n>=1} (-w)^n / (n n!); elsewhere the continued fraction.
HFunction h_direct(Complex w) {
  HFunction out;
  out.e = std::exp(w);
  const double r2 = std::norm(w);
  if (!(r2 <= 16.0 || std::sqrt(r2) + w.real() <= 12.0)) {
    out.dh = scaled_exponential_integral_e1(w);
    out.h = out.dh + std::log(w);
    return out;
  }
  Complex term = 1.0, sum = 0.0;
  for (int n = 1; n < 500; ++n) {
    term *= -w / static_cast<double>(n);
    const Complex add = term / static_cast<double>(n);
    sum += add;
    if (std::norm(add) <= 1e-34 * std::norm(sum) + 1e-300) break;  // |add| <= 1e-17 |sum|, no square roots
  }
  const Complex log_w = std::log(w);
  out.h = out.e * (-euler_gamma - sum) + (1.0 - out.e) * log_w;
  out.dh = out.e * (-euler_gamma - log_w - sum);
  return out;
}

// The Taylor table (docs/theory/ship.md, "The wave term by Taylor cells"): f(w) = e^w E1(w) solves f' = f - 1/w,
// so from f(w0) every Taylor coefficient c_n = f^(n)(w0) / n! follows by c_n = (c_{n-1} + (-1/w0)^n) / n, and
//   f(w0 + d) = sum_n c_n d^n,   H(w0 + d) = H(w0) + d sum_n c_n d^n / (n + 1),   e^{w0 + d} = e^{w0} sum_n d^n / n!.
// Centres on the unit lattice w0 = -(a + 1/2) + i (b + 1/2) of the quadrant Re w <= 0, Im w >= 0 (where the Green
// function's w lies), used where |w| >= 4 (and on cells of 1/4 where 1 <= |w| < 4): |d| <= 1/sqrt 2 and
// |w0| >= 3.5, so |d / w0| <= 0.2, and the series (radius |w0|, the branch point w = 0) is summed until
// (|d| / |w0|)^n < 1e-17. A point on the cut (Im w = 0, the
// value from above) is reached from its cell's centre above the cut: the Taylor series is the continuation from
// the upper half plane, which is the convention of green_function_2d.hpp.
constexpr int most_terms = 64;

struct TaylorCentre {
  Complex w0, f, h, e, q;  // f(w0), H(w0), e^{w0}, q = -1/w0
};

// One lattice: cells of side `cell` [-] covering -side * cell < Re w <= 0, 0 <= Im w < side * cell, used where
// |w| >= smallest_modulus (|d| <= cell / sqrt 2 and |w0| >= 0.88 smallest_modulus: |d / w0| <= 0.2 for cell =
// smallest_modulus / 4).
class TaylorTable {
 public:
  TaylorTable(double cell, int side, double smallest_modulus)
      : inverse_cell_(1.0 / cell), side_(side), smallest2_(smallest_modulus * smallest_modulus),
        centres_(static_cast<std::size_t>(side * side)) {
    for (int n = 1; n <= most_terms + 1; ++n) inverse_[static_cast<std::size_t>(n)] = 1.0 / n;
    for (int a = 0; a < side; ++a)
      for (int b = 0; b < side; ++b) {
        TaylorCentre& c = centres_[static_cast<std::size_t>(a * side + b)];
        c.w0 = Complex(-(a + 0.5) * cell, (b + 0.5) * cell);
        const HFunction exact = h_direct(c.w0);
        c.f = exact.dh, c.h = exact.h, c.e = exact.e, c.q = -1.0 / c.w0;
      }
  }

  // false outside the table (the caller evaluates otherwise).
  bool evaluate(Complex w, HFunction& out) const {
    const double x = -w.real() * inverse_cell_, y = w.imag() * inverse_cell_;
    if (!(x >= 0.0 && y >= 0.0 && x < side_ && y < side_) || std::norm(w) < smallest2_) return false;
    const TaylorCentre& c = centres_[static_cast<std::size_t>(static_cast<int>(x) * side_ + static_cast<int>(y))];
    const Complex d = w - c.w0;
    const double d2 = std::norm(d), ratio2 = d2 * std::norm(c.q);  // |d|^2, |d / w0|^2
    Complex qn = 1.0, cn = c.f, dn = 1.0, f = c.f, h = c.f;
    double bound = 1.0;
    for (int n = 1; n < most_terms; ++n) {
      qn *= c.q;
      cn = (cn + qn) * inverse_[static_cast<std::size_t>(n)];
      dn *= d;
      const Complex t = cn * dn;
      f += t;
      h += t * inverse_[static_cast<std::size_t>(n + 1)];
      bound *= ratio2;
      if (bound < 1e-34) break;
    }
    // e^d: terms |d|^n / n! < 1e-17 (|e^d| >= e^{-0.71})
    Complex ed = 1.0, term = 1.0;
    double size2 = 1.0;
    for (int n = 1; n < most_terms; ++n) {
      term *= d * inverse_[static_cast<std::size_t>(n)];
      ed += term;
      size2 *= d2 * inverse_[static_cast<std::size_t>(n)] * inverse_[static_cast<std::size_t>(n)];
      if (size2 < 1e-34) break;
    }
    out.dh = f;
    out.h = c.h + d * h;
    out.e = c.e * ed;
    return true;
  }

 private:
  double inverse_cell_;
  int side_;
  double smallest2_;
  std::vector<TaylorCentre> centres_;
  std::array<double, most_terms + 2> inverse_{};
};

// |w| >= 4 on the unit lattice to |Re w|, Im w < 80; 1 <= |w| < 4 on cells of 1/4. Built once (thread-safe
// initialisation of statics), 6,656 direct evaluations.
const TaylorTable& outer_table() {
  static const TaylorTable table(1.0, 80, 4.0);
  return table;
}
const TaylorTable& inner_table() {
  static const TaylorTable table(0.25, 16, 1.0);
  return table;
}

Complex wave_argument(double K, double y_p, double z_p, double y_q, double z_q) {
  // |X| keeps Im w >= +0: on X = 0 the cut of E1 is approached from above, consistently with X -> 0+.
  const Complex w(K * (z_p + z_q), K * std::abs(y_p - y_q));
  if (w == Complex(0.0, 0.0)) throw InvalidArgument("green_function: p and q meet on the free surface (w = 0)");
  return w;
}

GreenRemainder remainder_from(const HFunction& hf, double K, double two_log_K, double y_p, double y_q) {
  const double sgn = y_p > y_q ? 1.0 : (y_p < y_q ? -1.0 : 0.0);
  GreenRemainder out;
  out.value = -2.0 * hf.h.real() + two_log_K - 2.0 * pi * Complex(0.0, 1.0) * hf.e;
  const Complex dY = -2.0 * K * hf.dh.real() - 2.0 * pi * Complex(0.0, 1.0) * K * hf.e;  // d/dY, Y = z_p + z_q
  const Complex dX = sgn * (2.0 * K * hf.dh.imag() + 2.0 * pi * K * hf.e);               // d/dX, X = y_p - y_q
  out.dy_q = -dX;
  out.dz_q = dY;
  return out;
}
}  // namespace green_function_2d

HFunction h_function(Complex w) {
  using namespace green_function_2d;
  HFunction out;
  if (outer_table().evaluate(w, out) || inner_table().evaluate(w, out)) return out;
  return h_direct(w);
}

HFunction h_function_direct(Complex w) { return green_function_2d::h_direct(w); }

GreenRemainder green_remainder(double K, double y_p, double z_p, double y_q, double z_q) {
  return green_remainder(WaveNumber(K), y_p, z_p, y_q, z_q);
}

GreenRemainder green_remainder(const WaveNumber& K, double y_p, double z_p, double y_q, double z_q) {
  using namespace green_function_2d;
  const Complex w = wave_argument(K.value, y_p, z_p, y_q, z_q);
  return remainder_from(h_function(w), K.value, K.two_log, y_p, y_q);
}

GreenRemainder green_remainder_direct(double K, double y_p, double z_p, double y_q, double z_q) {
  using namespace green_function_2d;
  const Complex w = wave_argument(K, y_p, z_p, y_q, z_q);
  return remainder_from(h_direct(w), K, 2.0 * std::log(K), y_p, y_q);
}

Complex green_function(double K, double y_p, double z_p, double y_q, double z_q) {
  using namespace green_function_2d;
  const Complex w = wave_argument(K, y_p, z_p, y_q, z_q);
  const double r = std::hypot(y_p - y_q, z_p - z_q);
  const double r_image = std::hypot(y_p - y_q, z_p + z_q);
  return std::log(r) - std::log(r_image) - 2.0 * scaled_exponential_integral_e1(w).real() - 2.0 * pi * Complex(0.0, 1.0) * std::exp(w);
}

RankineIntegrals rankine_panel(double py, double pz, double ay, double az, double by, double bz, double ny, double nz, bool on_panel) {
  const double L = std::hypot(by - ay, bz - az);
  const double ty = (by - ay) / L, tz = (bz - az) / L;
  const double tp = (py - ay) * ty + (pz - az) * tz;
  const double h = on_panel ? 0.0 : (py - ay) * ny + (pz - az) * nz;
  const double u1 = -tp, u2 = L - tp;
  // Angle subtended by the panel at p: atan(u2/h) - atan(u1/h), in one atan2.
  const double theta = on_panel ? 0.0 : std::atan2(h * (u2 - u1), h * h + u1 * u2);
  auto u_log = [h](double u) {
    const double r2 = u * u + h * h;
    return r2 > 0.0 ? 0.5 * u * std::log(r2) : 0.0;
  };
  RankineIntegrals out;
  // int ln sqrt(u^2 + h^2) du = u ln sqrt(u^2 + h^2) - u + h atan(u / h); d/dn_q ln|p - q| = -h / (u^2 + h^2).
  out.log = u_log(u2) - u_log(u1) - L + h * theta;
  out.normal = -theta;
  return out;
}

}  // namespace nami::ship::detail
