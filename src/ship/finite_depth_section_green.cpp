// The finite-depth correction of the 2-D section Green function (detail/finite_depth_section_green.hpp): the
// principal-value wavenumber integral of q(k) with its two simple poles (k0, from the finite-depth kernel, and K,
// from the deep-water kernel it is measured against) subtracted in closed form, then Gauss-Legendre on [0, L] and on
// the tail up to where e^{-kh} < 1e-17.
#include "ship/detail/finite_depth_section_green.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "hydro/detail/edge_basis.hpp"
#include "nami/core/check.hpp"
#include "nami/core/complex.hpp"
#include "nami/core/constants.hpp"
#include "nami/waves/dispersion.hpp"
#include "ship/detail/green_function_2d.hpp"

namespace nami::ship::detail {

namespace finite_depth_section_green {

constexpr int gauss_points = 16;

// The three integrands (value, d/dy_q, d/dz_q) at k, before the pole subtraction, and their pole numerators.
struct Integrands {
  std::array<double, 3> q{};
};

// Y = y_p - y_q, Z = z_p + z_q, W = z_p - z_q.
Integrands integrands(double k, double K, double h, double Y, double Z, double W) {
  const double e1 = std::exp(k * Z), e2 = std::exp(-k * (Z + 4.0 * h)), e3 = std::exp(k * (W - 2.0 * h)), e4 = std::exp(-k * (W + 2.0 * h));
  const double c = std::cos(k * Y), s = std::sin(k * Y), eh = std::exp(-k * h);
  const double dn = k * ((k - K) - (k + K) * std::exp(-2.0 * k * h));  // k (k sinh kh - K cosh kh) 2 e^{-kh}
  const double sum = e1 + e2 + e3 + e4, alt = e1 - e2 - e3 + e4;
  const double deep = 2.0 * e1 / (k - K);
  Integrands out;
  out.q[0] = -(k + K) * sum * c / dn - eh / k - e1 * c / k + deep * c;
  out.q[1] = -(k + K) * sum * k * s / dn - e1 * s + deep * k * s;  // d/dy_q: d cos k(y_p - y_q) / dy_q = k sin
  out.q[2] = -(k + K) * k * alt * c / dn - e1 * c + deep * k * c;
  return out;
}

}  // namespace finite_depth_section_green

FiniteDepthCorrection::FiniteDepthCorrection(double K, double depth) : K_(K), h_(depth) {
  check::positive(K, "K", "rad/m");
  check::positive(depth, "depth", "m");
  if (!std::isfinite(depth)) check::fail("depth", "m", "finite (the deep-water Green function needs no correction)", depth);
  k0_ = waves::wavenumber(std::sqrt(K), depth, 1.0);  // k0 tanh(k0 h) = K (omega^2 / g = K with g = 1)
  const double e = std::exp(-2.0 * k0_ * h_);
  dn_prime_k0_ = k0_ * (1.0 - e * (1.0 - 2.0 * h_ * (k0_ + K_)));  // d/dk of k ((k - K) - (k + K) e^{-2kh}) at k0
}

DepthCorrection FiniteDepthCorrection::operator()(double y_p, double z_p, double y_q, double z_q) const {
  using namespace finite_depth_section_green;
  const double K = K_, h = h_, k0 = k0_;
  const double Y = y_p - y_q, Z = z_p + z_q, W = z_p - z_q;
  // Residues of q at k0 (the finite-depth kernel f) and at K (the deep-water kernel 2 e^{kZ} cos kY / (k - K)).
  std::array<double, 3> r0{}, rK{};
  {
    const double e1 = std::exp(k0 * Z), e2 = std::exp(-k0 * (Z + 4.0 * h)), e3 = std::exp(k0 * (W - 2.0 * h)), e4 = std::exp(-k0 * (W + 2.0 * h));
    const double c = std::cos(k0 * Y), s = std::sin(k0 * Y);
    const double a = -(k0 + K) / dn_prime_k0_;
    r0 = {a * (e1 + e2 + e3 + e4) * c, a * (e1 + e2 + e3 + e4) * k0 * s, a * k0 * (e1 - e2 - e3 + e4) * c};
    const double eK = 2.0 * std::exp(K * Z);
    rK = {eK * std::cos(K * Y), eK * K * std::sin(K * Y), eK * K * std::cos(K * Y)};
  }
  const double top = std::max(k0, K);
  const double L = 2.5 * top;
  const double U = std::max(L, 40.0 / h);  // e^{-kh} < 5e-18 beyond
  // Subintervals no wider than 4/h (the e^{-kh} scale) nor a period of cos kY: 16 Gauss points on each.
  const double width = std::min(4.0 / h, 2.0 * pi / std::max(std::abs(Y), 1e-300));
  const auto& gauss = hydro::detail::gauss_legendre(gauss_points);
  std::array<double, 3> sum{};
  auto integrate = [&](double a, double b, bool subtract) {
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) / width)));
    const double step = (b - a) / pieces;
    for (int p = 0; p < pieces; ++p)
      for (std::size_t g = 0; g < gauss.x.size(); ++g) {
        const double k = a + step * (p + 0.5 * (1.0 + gauss.x[g]));
        const double w = 0.5 * step * gauss.w[g];
        const auto in = integrands(k, K, h, Y, Z, W);
        for (int c = 0; c < 3; ++c) sum[c] += w * (in.q[c] - (subtract ? r0[c] / (k - k0) + rK[c] / (k - K) : 0.0));
      }
  };
  integrate(0.0, L, true);
  if (U > L) integrate(L, U, false);
  const double log0 = std::log((L - k0) / k0), logK = std::log((L - K) / K);
  const double zb = Z + 2.0 * h, rb2 = Y * Y + zb * zb;
  DepthCorrection out;
  out.value = 0.5 * std::log(rb2 / (h * h)) + sum[0] + r0[0] * log0 + rK[0] * logK + I * pi * (r0[0] + rK[0]);
  out.dy_q = -Y / rb2 + sum[1] + r0[1] * log0 + rK[1] * logK + I * pi * (r0[1] + rK[1]);
  out.dz_q = zb / rb2 + sum[2] + r0[2] * log0 + rK[2] * logK + I * pi * (r0[2] + rK[2]);
  return out;
}

std::complex<double> finite_depth_green_function(double K, double depth, double y_p, double z_p, double y_q, double z_q) {
  return green_function(K, y_p, z_p, y_q, z_q) + FiniteDepthCorrection(K, depth)(y_p, z_p, y_q, z_q).value;
}

}  // namespace nami::ship::detail
