// The edge-behaviour basis of the Galerkin matching (docs/theory/region_matching.md, section 4):
// on the aperture x = b, -h < y < -d, with t = (y + h)/(h - d) in [0, 1], the horizontal velocity is
// expanded in
//     W_p(t) = (1 - t^2)^(-1/3) C_{2p}^(1/6)(t),   p = 0, 1, ...
// (Gegenbauer polynomials of order 1/6): the weight reproduces the r^(-1/3) velocity at the 270-degree
// corner (x = b, y = -d), the even polynomials the symmetry about the sea bed. Everything the matching
// needs about W_p is in closed form:
//   F_p(a)  = int_0^1 W_p(t) cos(a t) dt = beta_p a^(-1/6) J_(2p+1/6)(a)           (Gradshteyn 7.321)
//   FI_p(a) = int_0^1 W_p(t) cosh(a t) dt = |beta_p| a^(-1/6) I_(2p+1/6)(a)
//   beta_p  = pi 2^(-1/6) (-1)^p Gamma(2p + 1/3) / ((2p)! Gamma(1/6)),
// and the slowly converging sums over the cos(m pi r t) modes are summed in closed form (log kernels,
// Weber-Schafheitlin integrals) by model_sum() and gap_model_sum().
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace nami::hydro::detail {

inline constexpr double edge_order = 1.0 / 6.0;  ///< Gegenbauer order lambda = 1/6 (weight exponent lambda - 1/2 = -1/3)

/// beta_p (signed, (-1)^p); p >= 0.
double edge_beta(int p);
/// int_0^1 (1 - t^2)^(-1/3) dt = B(1/2, 2/3)/2 = F_0(0).
double edge_weight_half_integral();

/// J_(nu0 + k)(x) for k = 0 .. count-1 (x > 0), nu0 = 1/6: Hankel's expansion or the library for the
/// first two orders, then the upward recurrence where it is stable (order < x) and the library where
/// it is not.
void bessel_j_chain(double x, int count, double* out);
/// e^(-x) I_(1/6 + k)(x) for k = 0 .. count-1 (x > 0).
void bessel_i_scaled_chain(double x, int count, double* out);

/// F_p(a) for p = 0 .. P-1 into F (a >= 0; F_p(0) = delta_p0 F_0(0)).
void edge_cos_transform(double a, int P, double* F);
/// F_p(a) and dF_p/da for p = 0 .. P-1 (a > 0).
void edge_cos_transform_derivative(double a, int P, double* F, double* dF);
/// e^(-a) FI_p(a) for p = 0 .. P-1 (a >= 0).
void edge_cosh_transform_scaled(double a, int P, double* F);

/// C_(2p)^(1/6)(t) for p = 0 .. P-1.
void edge_polynomials(double t, int P, double* out);
/// W_p(t) for p = 0 .. P-1 (|t| < 1).
void edge_functions(double t, int P, double* out);

/// Gauss rule on [-1, 1] for the weight (1 - t^2)^(-1/3) (Golub-Welsch), exact for polynomials of
/// degree < 2n. Cached per n; thread-safe.
struct GaussRule {
  std::vector<double> x, w;
};
const GaussRule& gauss_gegenbauer(int n);
/// Gauss-Legendre rule on [-1, 1] (n points), cached; thread-safe.
const GaussRule& gauss_legendre(int n);

/// int_0^1 W_p(t) t^(2k) dt for p < P, k <= K: moments(p, k).
Eigen::MatrixXd edge_even_moments(int P, int K);

/// L_pq = int int_{[-1,1]^2} W_p(t) W_q(s) log|t - s| dt ds in closed form (P x P).
Eigen::MatrixXd edge_log_kernel(int P);

/// R_pq(r) = sum_{m>=1} F_p(m pi r) F_q(m pi r) / m for 0 < r < 1, in closed form:
/// -(1/4)[L_pq + log(pi r) I_p I_q + int int W_p W_q log(sin(x)/x), x = pi r (t - s)/2].
Eigen::MatrixXd model_sum(int P, double r);
/// T_pq = sum_{n>=1} F_p(n pi) F_q(n pi) / n (r = 1, the gap modes), universal constants computed once
/// (the image singularity at the corner peeled off: a Laplace-transform integral of I-Bessel products).
/// Thread-safe cache; returns the leading P x P block.
Eigen::MatrixXd gap_model_sum(int P);

/// F_p(n pi) for n = 0 .. count-1, p < P, universal (cached): row n, column p.
const Eigen::MatrixXd& gap_cos_transforms(int P, int count);

}  // namespace nami::hydro::detail
