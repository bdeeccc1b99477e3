#include "bem/detail/special_functions.hpp"

#include <cmath>
#include <numbers>

namespace nami::bem::detail {

namespace special_functions {
// The series' ratios of consecutive terms, 1/(k+1)^2, 1/((k+1)(k+2)), 1/(k+3/2)^2, 1/((k+3/2)(k+5/2)), and the
// harmonic numbers H_k, computed once: a multiplication per term in place of five divisions (the near field of
// the deep-water Green function calls the series for every panel pair with rho < 2).
constexpr int series_terms = 80;
struct SeriesCoefficients {
  double j0[series_terms], j1[series_terms], h0[series_terms], h1[series_terms], harmonic[series_terms];
  SeriesCoefficients() {
    double sum = 0.0;
    for (int k = 0; k < series_terms; ++k) {
      const double kk = k + 1.0;
      j0[k] = 1.0 / (kk * kk);
      j1[k] = 1.0 / (kk * (kk + 1.0));
      h0[k] = 1.0 / ((k + 1.5) * (k + 1.5));
      h1[k] = 1.0 / ((k + 1.5) * (k + 2.5));
      if (k >= 1) sum += 1.0 / k;
      harmonic[k] = sum;
    }
  }
};
const SeriesCoefficients& series_coefficients() {
  static const SeriesCoefficients instance;
  return instance;
}
}  // namespace special_functions

SmallArgumentSeries small_argument_series(double x) {
  // Terms in q = x^2 / 4 with the ratios of consecutive terms, summed until they drop below 1e-17
  // of the largest. Gamma(k + 3/2) for the Struve series: Gamma(3/2) = sqrt(pi)/2, then * (k + 1/2).
  const auto& c = special_functions::series_coefficients();
  const double pi = std::numbers::pi;
  const double q = 0.25 * x * x;
  const double half_x = 0.5 * x;
  double j0 = 0.0, j1 = 0.0, h0 = 0.0, h1 = 0.0, y_sum = 0.0, y_sum_d = 0.0;
  double t_j0 = 1.0;                 // (-q)^k / (k!)^2
  double t_j1 = half_x;              // (-1)^k (x/2)^(2k+1) / (k! (k+1)!)
  const double gamma_a = 0.5 * std::sqrt(pi);   // Gamma(3/2)
  double t_h0 = half_x / (gamma_a * gamma_a);               // (-1)^k (x/2)^(2k+1) / Gamma(k+3/2)^2
  double t_h1 = q / (gamma_a * gamma_a * 1.5);              // (-1)^k (x/2)^(2k+2) / (Gamma(k+3/2) Gamma(k+5/2))
  for (int k = 0; k < special_functions::series_terms; ++k) {
    j0 += t_j0;
    j1 += t_j1;
    h0 += t_h0;
    h1 += t_h1;
    // -(-1)^(k+1) H_k q^k/(k!)^2 = H_k * t_j0 (t_j0 carries (-1)^k); derivative d/dx q^k = k q^k * 2/x (H_0 = 0).
    y_sum += c.harmonic[k] * t_j0;
    y_sum_d += c.harmonic[k] * t_j0 * k;  // times 2/x below
    const double size = std::abs(t_j0) + std::abs(t_h0) + std::abs(t_h1);
    if (k > 2 && size < 1e-17) break;
    t_j0 *= -q * c.j0[k];
    t_j1 *= -q * c.j1[k];
    t_h0 *= -q * c.h0[k];
    t_h1 *= -q * c.h1[k];
  }
  const double ln2_minus_gamma = std::numbers::ln2 - std::numbers::egamma;
  SmallArgumentSeries s;
  s.j0 = j0;
  s.j1 = j1;
  s.p0 = -0.5 * pi * h0 + ln2_minus_gamma * j0 + y_sum;
  // dH0/dx = 2/pi - H1 (A&S 12.1.7-12.1.9 give H0' = 2/pi - H1), dJ0/dx = -J1.
  s.p1 = -1.0 + 0.5 * pi * h1 - ln2_minus_gamma * j1 + (x > 0.0 ? y_sum_d * 2.0 / x : 0.0);
  return s;
}

BesselLarge bessel_large_argument(double x) {
  // A&S 9.2.5-9.2.10: J_n = sqrt(2/(pi x)) (P cos chi - Q sin chi), Y_n = sqrt(2/(pi x)) (P sin chi + Q cos chi),
  // chi = x - (n/2 + 1/4) pi; the k-th term of P - i Q is prod_{j<=k} (mu - (2j-1)^2) / (j 8x) times i^-k... 
  // written out: P = sum_k (-1)^k a_{2k}, Q = sum_k (-1)^k a_{2k+1}, a_k = prod_{j=1..k} (mu - (2j-1)^2)/(j 8 x).
  static constexpr double inverse[25] = {0.0,       1.0,       1.0 / 2,  1.0 / 3,  1.0 / 4,  1.0 / 5,  1.0 / 6,
                                         1.0 / 7,   1.0 / 8,   1.0 / 9,  1.0 / 10, 1.0 / 11, 1.0 / 12, 1.0 / 13,
                                         1.0 / 14,  1.0 / 15,  1.0 / 16, 1.0 / 17, 1.0 / 18, 1.0 / 19, 1.0 / 20,
                                         1.0 / 21,  1.0 / 22,  1.0 / 23, 1.0 / 24};
  const double inv_8x = 0.125 / x;
  auto pq = [inv_8x](double mu, double& p, double& q) {
    p = 1.0;
    q = 0.0;
    double a = 1.0;
    for (int k = 1; k <= 24; ++k) {
      const double odd = 2.0 * k - 1.0;
      a *= (mu - odd * odd) * inverse[k] * inv_8x;
      // k = 1: +Q, k = 2: -P, k = 3: -Q, k = 4: +P, ...
      switch (k % 4) {
        case 1: q += a; break;
        case 2: p -= a; break;
        case 3: q -= a; break;
        default: p += a; break;
      }
      if (std::abs(a) < 1e-17) break;
    }
  };
  const double pi = std::numbers::pi;
  const double scale = std::sqrt(2.0 / (pi * x));
  double p0, q0, p1, q1;
  pq(0.0, p0, q0);
  pq(4.0, p1, q1);
  const double chi0 = x - 0.25 * pi;
  const double c0 = std::cos(chi0), s0 = std::sin(chi0);
  // chi1 = x - 3 pi / 4 = chi0 - pi/2: cos chi1 = s0, sin chi1 = -c0.
  BesselLarge b;
  b.j0 = scale * (p0 * c0 - q0 * s0);
  b.y0 = scale * (p0 * s0 + q0 * c0);
  b.j1 = scale * (p1 * s0 + q1 * c0);
  b.y1 = scale * (-p1 * c0 + q1 * s0);
  return b;
}

BesselLarge bessel_any(double x) {
  if (x >= 20.0) return bessel_large_argument(x);
  BesselLarge b;
  b.j0 = std::cyl_bessel_j(0.0, x);
  b.j1 = std::cyl_bessel_j(1.0, x);
  b.y0 = x > 0.0 ? std::cyl_neumann(0.0, x) : -INFINITY;
  b.y1 = x > 0.0 ? std::cyl_neumann(1.0, x) : -INFINITY;
  return b;
}


}  // namespace nami::bem::detail
