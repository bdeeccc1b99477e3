// Finite-depth free-surface Green function: John's series, the deep-subtracted integral and its
// per-frequency tables (include/nami/bem/finite_depth_green.hpp; docs/theory/green_functions.md, section 2).
#include "nami/bem/finite_depth_green.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "bem/detail/lagrange.hpp"
#include "bem/detail/special_functions.hpp"
#include "nami/bem/deep_water_green.hpp"
#include "nami/core/check.hpp"
#include "nami/core/error.hpp"
#include "nami/waves/dispersion.hpp"
#include "nami/core/constants.hpp"

namespace nami::bem {

namespace finite_depth_green {

constexpr int evanescent_count = 80;  // enough for K0(k_m R) < 1e-15 down to R = 0.5 h

// N(k), dN/dz and dN/dzeta of the integrand N / Delta (header), all exponents <= 0.
struct Numerator {
  double n, n_z, n_zeta;
};
inline Numerator numerator(double k, double nu, double h, double z, double zeta) {
  const double a = std::exp(k * (z + zeta)), b = std::exp(k * (z - zeta - 2.0 * h)),
               c = std::exp(k * (zeta - z - 2.0 * h)), d = std::exp(-k * (z + zeta + 4.0 * h));
  return {(k + nu) * (a + b + c + d), k * (k + nu) * (a + b - c - d), k * (k + nu) * (a - b + c - d)};
}

// Delta'(k0) = 1 - e^{-2 k0 h} + 2 h (k0 + nu) e^{-2 k0 h}.
inline double delta_prime(double k, double nu, double h) {
  const double e = std::exp(-2.0 * k * h);
  return 1.0 - e + 2.0 * h * (k + nu) * e;
}

void check_points(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double h) {
  auto inside = [h](const Eigen::Vector3d& p) { return p.allFinite() && p.z() <= 0.0 && p.z() >= -h; };
  if (!inside(x) || !inside(xi))
    throw InvalidArgument("x and xi [m] must be finite points in the fluid (-h <= z <= 0, h = " +
                          check::format_number(h) + "), got x.z = " + check::format_number(x.z()) +
                          ", xi.z = " + check::format_number(xi.z()));
}

// The quadrature of the wavenumber integrals in k [rad/m]: nodes, weights and, per pole (nu, then k0), the
// Gaussian window e^{-t^2} / (k - pole), t = (k - pole) / sigma, whose principal value over [0, inf) is < 1e-16:
// subtracting residue x window from an integrand removes its pole, so the sum of weight x (integrand -
// residue x window) is the PV. Panels: ten of width sigma around each pole; elsewhere graded, no longer than
// half the distance to the nearer pole (D varies on that scale, e.g. 1/Delta ~ 1/(k^2 - k0^2) in shallow
// water) nor 2/h, up to where the slowest exponential, e^{-k h}, is below 1e-16 (k_max = 2 k0 + 38 / h).
// For the tables (tabulation_rule), when k0 h > 60 the poles' contributions are below e^{-60} relative
// (residues ~ e^{-k0 h}, or, for A, two residues that cancel to ~ k0 h e^{-2 k0 h}): no windows, and the
// panels stop at 46 / h, short of the poles (e^{-46 k |v|} < 1e-17 for the tables' exponents v <= -0.9 h).
struct WavenumberRule {
  std::vector<double> k, weight;
  int pole_count = 0;
  double poles[2] = {0.0, 0.0}, sigma[2] = {0.0, 0.0};
  std::vector<double> window[2];
};

void add_panel(WavenumberRule& rule, double a, double c) {
  static const detail::GaussLegendre gauss = detail::gauss_legendre(16);
  const double mid = 0.5 * (a + c), half = 0.5 * (c - a);
  for (std::size_t i = 0; i < gauss.x.size(); ++i) {
    rule.k.push_back(mid + half * gauss.x[i]);
    rule.weight.push_back(half * gauss.w[i]);
  }
}

WavenumberRule wavenumber_rule(double nu, double k0, double h, bool tabulation_rule) {
  WavenumberRule rule;
  const double longest = 2.0 / h;
  if (tabulation_rule && k0 * h > 60.0) {
    const double k_max = 46.0 / h;
    const int panels = static_cast<int>(std::ceil(k_max / longest));
    for (int p = 0; p < panels; ++p) add_panel(rule, k_max * p / panels, k_max * (p + 1) / panels);
    return rule;
  }
  rule.pole_count = 2;
  rule.poles[0] = nu;
  rule.poles[1] = k0;
  rule.sigma[0] = nu / 6.0;
  rule.sigma[1] = k0 / 6.0;
  const double* poles = rule.poles;
  const double* sigma = rule.sigma;
  const double k_max = 2.0 * k0 + 38.0 / h;
  // When the poles nearly coincide (k0 - nu ~ 2 k0 e^{-2 k0 h} < 1e-3 sigma, k0 h > 4.7) only k0's panels: two
  // interleaved sets would make panels of width k0 - nu whose nodes sit next to both poles, where the
  // integrand's and the windows' 1 / (k - pole) cancel to a few digits (errors up to 1e-3 at k0 h = 14 and
  // a NaN at 16 before this rule; tests/cpp/bem/test_finite_depth_green.cpp).
  const int first_pole = std::abs(k0 - nu) < 1e-3 * sigma[1] ? 1 : 0;
  std::vector<double> breaks = {0.0, k_max};
  for (int p = first_pole; p < 2; ++p)
    for (int j = -5; j <= 5; ++j) breaks.push_back(poles[p] + j * sigma[p]);
  std::sort(breaks.begin(), breaks.end());
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    const double lo = std::max(breaks[b], 0.0), hi = std::min(breaks[b + 1], k_max);
    if (!(hi > lo)) continue;
    bool window_panel = false;  // inside a pole's ten sigma-wide panels
    for (int p = first_pole; p < 2; ++p)
      window_panel = window_panel || (lo >= poles[p] - 5.0001 * sigma[p] && hi <= poles[p] + 5.0001 * sigma[p]);
    for (double a = lo; a < hi;) {
      double length = hi - a;
      if (!window_panel) {
        const double distance = std::min(std::abs(a - nu), std::abs(a - k0));
        length = std::min({length, longest, std::max(0.5 * distance, 0.5 * sigma[0])});
        if (hi - (a + length) < 1e-3 * length) length = hi - a;
      }
      add_panel(rule, a, a + length);
      a += length;
    }
  }
  for (int p = 0; p < 2; ++p) {
    rule.window[p].resize(rule.k.size());
    for (std::size_t i = 0; i < rule.k.size(); ++i) {
      const double t = (rule.k[i] - poles[p]) / sigma[p];
      rule.window[p][i] = std::exp(-t * t) / (rule.k[i] - poles[p]);
    }
  }
  return rule;
}

// One table: f(R, v) and its derivatives d/dR, d/dv on R = m s (m = -3 .. M + 3, s = h / steps_per_depth;
// m < 0 by parity: f and d/dv even in R, d/dR odd) and u = -v = u_lo + n s (n = -3 .. N + 3), interleaved.
constexpr int steps_per_depth = 30;
constexpr int ghost = 3;
struct Table {
  double step = 0.0, u_lo = 0.0;
  int r_intervals = 0, u_intervals = 0, u_nodes = 0;
  std::vector<double> data;  // (f, f_R, f_v) per node, R-major

  struct Value {
    double f, f_R, f_v;
  };
  // 0 <= R <= M s, u_lo <= u <= u_lo + N s (clamped: rounding may step a hair outside).
  [[nodiscard]] Value operator()(double R, double u) const {
    const double sr = R / step, su = (u - u_lo) / step;
    const int i = std::clamp(static_cast<int>(sr), 0, r_intervals - 1);
    const int j = std::clamp(static_cast<int>(su), 0, u_intervals - 1);
    double wr[6], wu[6];
    detail::lagrange6(sr - i, wr);
    detail::lagrange6(su - j, wu);
    double f = 0.0, f_R = 0.0, f_v = 0.0;
    for (int p = 0; p < 6; ++p) {
      const double* row = &data[3 * static_cast<std::size_t>((i - 2 + p + ghost) * u_nodes + (j - 2 + ghost))];
      double a = 0.0, b = 0.0, c = 0.0;
      for (int q = 0; q < 6; ++q) {
        a += wu[q] * row[3 * q];
        b += wu[q] * row[3 * q + 1];
        c += wu[q] * row[3 * q + 2];
      }
      f += wr[p] * a;
      f_R += wr[p] * b;
      f_v += wr[p] * c;
    }
    return {f, f_R, f_v};
  }
};

// PV int g(k) e^{-k u} J0(kR) dk and its derivatives on the table's grid, for g with simple poles at
// rule.poles[p] of residue residue(p, u) e^{-pole u} x ..., i.e. residue(p, u) = lim (k - pole) g(k) e^{-k u}.
// Separable in R and u: three matrix products [J0 | -k J1](k R_m) diag(weight g) [e^{-k u_n} | k e^{-k u_n}].
template <class G, class Residue>
Table tabulate(const WavenumberRule& rule, double h, double R_max, double u_lo, double u_hi, G g, Residue residue) {
  Table t;
  t.step = h / steps_per_depth;
  t.u_lo = u_lo;
  t.r_intervals = static_cast<int>(std::lround(R_max / t.step));
  t.u_intervals = static_cast<int>(std::lround((u_hi - u_lo) / t.step));
  const int r_nodes = t.r_intervals + 1 + 2 * ghost;
  t.u_nodes = t.u_intervals + 1 + 2 * ghost;
  const auto K = static_cast<Eigen::Index>(rule.k.size());
  Eigen::MatrixXd bessel0(r_nodes - ghost, K), bessel1(r_nodes - ghost, K), decay(K, t.u_nodes), decay_k(K, t.u_nodes);
  for (Eigen::Index q = 0; q < K; ++q) {
    const double k = rule.k[static_cast<std::size_t>(q)];
    for (int m = 0; m < r_nodes - ghost; ++m) {
      double j0, j1;
      detail::bessel_j01(k * m * t.step, j0, j1);
      bessel0(m, q) = j0;
      bessel1(m, q) = -k * j1;
    }
    const double wg = rule.weight[static_cast<std::size_t>(q)] * g(k);
    for (int n = 0; n < t.u_nodes; ++n) {
      const double e = wg * std::exp(-k * (u_lo + (n - ghost) * t.step));
      decay(q, n) = e;
      decay_k(q, n) = k * e;
    }
  }
  Eigen::MatrixXd f = bessel0 * decay, f_R = bessel1 * decay, f_v = bessel0 * decay_k;
  // The windows: minus residue x J0(pole R) x (sum of weight x window), likewise for the derivatives.
  for (int p = 0; p < rule.pole_count; ++p) {
    double windows = 0.0;
    for (std::size_t q = 0; q < rule.k.size(); ++q) windows += rule.weight[q] * rule.window[p][q];
    const double pole = rule.poles[p];
    for (int m = 0; m < r_nodes - ghost; ++m) {
      double j0, j1;
      detail::bessel_j01(pole * m * t.step, j0, j1);
      for (int n = 0; n < t.u_nodes; ++n) {
        const double c = windows * residue(p, u_lo + (n - ghost) * t.step);
        f(m, n) -= c * j0;
        f_R(m, n) -= c * (-pole * j1);
        f_v(m, n) -= c * pole * j0;
      }
    }
  }
  t.data.resize(3 * static_cast<std::size_t>(r_nodes * t.u_nodes));
  for (int m = -ghost; m < r_nodes - ghost; ++m) {
    const int source = std::abs(m);
    const double parity = m < 0 ? -1.0 : 1.0;
    for (int n = 0; n < t.u_nodes; ++n) {
      double* node = &t.data[3 * static_cast<std::size_t>((m + ghost) * t.u_nodes + n)];
      node[0] = f(source, n);
      node[1] = parity * f_R(source, n);
      node[2] = f_v(source, n);
    }
  }
  return t;
}

}  // namespace finite_depth_green

// A on u = -v in [2h, 4h] (v = z + zeta - 2h), B on u in [h, 4h] (header).
struct FiniteDepthGreenFunction::Tables {
  finite_depth_green::Table a, b;
};

FiniteDepthGreenFunction::FiniteDepthGreenFunction(double omega, const Environment& env)
    : omega_(check::positive(omega, "omega", "rad/s")),
      g_(check::positive(env.g, "g", "m/s^2")),
      h_(check::positive(env.depth, "depth", "m")),
      nu_(omega * omega / env.g),
      k0_(waves::wavenumber(omega, env.depth, env.g)),
      evanescent_(waves::evanescent_wavenumbers(omega, env.depth, finite_depth_green::evanescent_count, env.g)) {
  using namespace finite_depth_green;
  const double h = h_, nu = nu_, k0 = k0_;
  const auto rule = wavenumber_rule(nu, k0, h, true);
  const double dp = delta_prime(k0, nu, h);
  const double R_max = table_radius * h;
  auto tables = std::make_shared<Tables>();
  // A: g = (k + nu)^2 / ((k - nu) Delta), residues -2 nu e^{2 nu h} at nu and (k0 + nu) e^{2 k0 h} / Delta'(k0)
  // at k0 (with Delta(k0) = 0), each times e^{-pole u}, written without overflow.
  tables->a = tabulate(
      rule, h, R_max, 2.0 * h, 4.0 * h,
      [&](double k) { return (k + nu) * (k + nu) / ((k - nu) * ((k - nu) - (k + nu) * std::exp(-2.0 * k * h))); },
      [&](int p, double u) {
        return p == 0 ? -2.0 * nu * std::exp(nu * (2.0 * h - u)) : (k0 + nu) * std::exp(k0 * (2.0 * h - u)) / dp;
      });
  // B: g = (k + nu) / Delta, residue (k0 + nu) / Delta'(k0) at k0 only.
  tables->b = tabulate(
      rule, h, R_max, h, 4.0 * h, [&](double k) { return (k + nu) / ((k - nu) - (k + nu) * std::exp(-2.0 * k * h)); },
      [&](int p, double u) { return p == 0 ? 0.0 : (k0 + nu) * std::exp(-k0 * u) / dp; });
  tables_ = std::move(tables);
}

WavePart FiniteDepthGreenFunction::wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  return wave_part(x, xi, FiniteDepthMethod::automatic);
}

WavePart FiniteDepthGreenFunction::wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                             FiniteDepthMethod method) const {
  return evaluate(x, xi, method, nullptr);
}

WavePartPair FiniteDepthGreenFunction::wave_part_pair(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  WavePartPair out;
  const WavePart w = evaluate(x, xi, FiniteDepthMethod::automatic, &out.source_gradient);
  out.value = w.value;
  out.gradient = w.gradient;
  return out;
}

WavePart FiniteDepthGreenFunction::evaluate(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, FiniteDepthMethod method,
                                            Eigen::Vector3cd* source_gradient) const {
  using namespace finite_depth_green;
  check_points(x, xi, h_);
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double R = std::hypot(dx, dy);
  if (method == FiniteDepthMethod::automatic)
    method = R > table_radius * h_ ? FiniteDepthMethod::john_series : FiniteDepthMethod::tabulated;
  if (method == FiniteDepthMethod::tabulated && R > table_radius * h_)
    throw InvalidArgument("R [m] must be <= " + check::format_number(table_radius) + " h = " +
                          check::format_number(table_radius * h_) + " for the tabulated method, got " +
                          check::format_number(R));
  if (method == FiniteDepthMethod::john_series) {
    if (!(R > 0.0)) throw InvalidArgument("R [m] must be > 0 for John's series, got " + check::format_number(R));
    return john_series(R, dx, dy, x.z(), xi.z(), source_gradient);
  }
  if (R == 0.0 && x.z() == 0.0 && xi.z() == 0.0)
    throw InvalidArgument("x and xi [m] must not coincide on the free surface z = 0 (the logarithmic "
                          "singularity of G_wave), got both at z = 0 and R = 0");
  if (R == 0.0 && x.z() == -h_ && xi.z() == -h_)
    throw InvalidArgument("x and xi [m] must not coincide on the seabed z = -h (the singularity of the "
                          "seabed image 1/r2), got both at z = -h and R = 0");
  if (method == FiniteDepthMethod::tabulated) return tabulated(R, dx, dy, x.z(), xi.z(), source_gradient);
  if (source_gradient) *source_gradient = integral(R, -dx, -dy, xi.z(), x.z()).gradient;  // reciprocity
  return integral(R, dx, dy, x.z(), xi.z());
}

WavePart FiniteDepthGreenFunction::john_series(double R, double dx, double dy, double z, double zeta,
                                               Eigen::Vector3cd* source_gradient) const {
  using namespace finite_depth_green;
  const double h = h_, nu = nu_, k0 = k0_;
  // Propagating mode: 2 pi C0 cosh k0(z+h) cosh k0(zeta+h) = pi N(k0) / Delta'(k0) (no overflow at large k0 h).
  const auto n0 = numerator(k0, nu, h, z, zeta);
  const double dp = delta_prime(k0, nu, h);
  const double a0 = pi * n0.n / dp, a0_z = pi * n0.n_z / dp, a0_zeta = pi * n0.n_zeta / dp;
  const auto b = detail::bessel_any(k0 * R);
  std::complex<double> value{-a0 * b.y0, a0 * b.j0};
  std::complex<double> d_dR{a0 * k0 * b.y1, -a0 * k0 * b.j1};
  std::complex<double> d_dz{-a0_z * b.y0, a0_z * b.j0};
  std::complex<double> d_dzeta{-a0_zeta * b.y0, a0_zeta * b.j0};
  // Evanescent modes: 4 C_m cos k_m(z+h) cos k_m(zeta+h) K0(k_m R), until K0 is negligible.
  for (double km : evanescent_) {
    const double arg = km * R;
    if (arg > 40.0) break;
    const double cm = 4.0 * (km * km + nu * nu) / ((km * km + nu * nu) * h - nu);
    const double cz = std::cos(km * (z + h)), czeta = std::cos(km * (zeta + h));
    const double k0m = std::cyl_bessel_k(0.0, arg), k1m = std::cyl_bessel_k(1.0, arg);
    value += cm * cz * czeta * k0m;
    d_dR += -cm * cz * czeta * km * k1m;
    d_dz += -cm * km * std::sin(km * (z + h)) * czeta * k0m;
    if (source_gradient) d_dzeta += -cm * km * cz * std::sin(km * (zeta + h)) * k0m;
  }
  if (evanescent_.back() * R <= 40.0)
    throw NumericalError("John's series needs more than " + std::to_string(evanescent_count) +
                         " evanescent modes at R / h = " + check::format_number(R / h));
  // G_wave = G - 1/r - 1/r1.
  const double dz = z - zeta, sz = z + zeta;
  const double r = std::sqrt(R * R + dz * dz), r1 = std::sqrt(R * R + sz * sz);
  WavePart w;
  w.value = value - 1.0 / r - 1.0 / r1;
  const std::complex<double> radial = d_dR + R / (r * r * r) + R / (r1 * r1 * r1);  // d/dR
  w.gradient << radial * (dx / R), radial * (dy / R), d_dz + dz / (r * r * r) + sz / (r1 * r1 * r1);
  if (source_gradient) *source_gradient << -radial * (dx / R), -radial * (dy / R), d_dzeta - dz / (r * r * r) + sz / (r1 * r1 * r1);
  return w;
}

// The deep-water function at nu, the seabed image and the residue term: what the integral and the tabulated
// methods share. Adds the real parts to value, d_dR, d_dz; returns c0 = N(k0) / Delta'(k0) and its z-derivative.
namespace finite_depth_green {
struct Common {
  double value, d_dR, d_dz;  // real parts so far (d_dz: also d/dzeta, the terms so far depend on z + zeta)
  double c0, c0_z, c0_zeta;  // residue at k0 [1/m^0], d/dz, d/dzeta
};
Common common_terms(double R, double z, double zeta, double h, double nu, double k0) {
  const double Y = z + zeta;
  // The deep-water function at nu (its real part) carries the free-surface logarithm.
  const auto deep = deep_water_integral(nu * R, nu * Y);
  Common c{2.0 * nu * deep.value.real(), 2.0 * nu * nu * deep.d_dX.real(), 2.0 * nu * nu * deep.d_dY.real(), 0.0, 0.0, 0.0};
  // Seabed image.
  const double s2 = z + zeta + 2.0 * h;
  const double r2 = std::sqrt(R * R + s2 * s2);
  const double r2_3 = r2 * r2 * r2;
  c.value += 1.0 / r2;
  c.d_dR -= R / r2_3;
  c.d_dz -= s2 / r2_3;
  const auto n0 = numerator(k0, nu, h, z, zeta);
  const double dp = delta_prime(k0, nu, h);
  c.c0 = n0.n / dp;
  c.c0_z = n0.n_z / dp;
  c.c0_zeta = n0.n_zeta / dp;
  return c;
}

// G_wave from the real parts and i pi c0 J0(k0 R) (John's residue term); with source_gradient, grad_xi from
// d_dzeta (the real part's zeta-derivative).
WavePart assemble(const Common& c, double R, double dx, double dy, double k0, Eigen::Vector3cd* source_gradient = nullptr,
                  double d_dzeta = 0.0) {
  double j0, j1;
  detail::bessel_j01(k0 * R, j0, j1);
  WavePart out;
  out.value = {c.value, pi * c.c0 * j0};
  const std::complex<double> radial{c.d_dR, -pi * c.c0 * k0 * j1};
  const std::complex<double> horizontal = R > 0.0 ? radial / R : std::complex<double>(0.0);
  out.gradient << horizontal * dx, horizontal * dy, std::complex<double>{c.d_dz, pi * c.c0_z * j0};
  if (source_gradient) *source_gradient << -horizontal * dx, -horizontal * dy, std::complex<double>{d_dzeta, pi * c.c0_zeta * j0};
  return out;
}
}  // namespace finite_depth_green

WavePart FiniteDepthGreenFunction::integral(double R, double dx, double dy, double z, double zeta) const {
  using namespace finite_depth_green;
  const double h = h_, nu = nu_, k0 = k0_;
  const double Y = z + zeta;
  auto c = common_terms(R, z, zeta, h, nu, k0);
  // Residues of the three integrands (D J0, -k D J1, dD/dz J0) at the poles nu and k0.
  double j0_nu, j1_nu, j0_k0, j1_k0;
  detail::bessel_j01(nu * R, j0_nu, j1_nu);
  detail::bessel_j01(k0 * R, j0_k0, j1_k0);
  const double e_nu = std::exp(nu * Y);
  const double res_v[2] = {-2.0 * nu * e_nu * j0_nu, c.c0 * j0_k0};
  const double res_r[2] = {2.0 * nu * nu * e_nu * j1_nu, -k0 * c.c0 * j1_k0};
  const double res_z[2] = {-2.0 * nu * nu * e_nu * j0_nu, c.c0_z * j0_k0};
  const auto rule = wavenumber_rule(nu, k0, h, false);
  double pv_v = 0.0, pv_r = 0.0, pv_z = 0.0;
  for (std::size_t i = 0; i < rule.k.size(); ++i) {
    const double k = rule.k[i];
    const double e2 = std::exp(-2.0 * k * h);
    const double delta = (k - nu) - (k + nu) * e2;
    // D = (k+nu)^2 e^{k(Y-2h)} / ((k-nu) Delta) + E / Delta (no cancellation; header's N / Delta minus
    // the deep-water integrand (k+nu) e^{kY} / (k-nu)).
    const double b1 = std::exp(k * (z - zeta - 2.0 * h)), c1 = std::exp(k * (zeta - z - 2.0 * h)),
                 d1 = std::exp(-k * (z + zeta + 4.0 * h));
    const double first = (k + nu) * (k + nu) * std::exp(k * (Y - 2.0 * h)) / ((k - nu) * delta);
    const double D = first + (k + nu) * (b1 + c1 + d1) / delta;
    const double D_z = k * first + k * (k + nu) * (b1 - c1 - d1) / delta;
    double j0, j1;
    detail::bessel_j01(k * R, j0, j1);
    double fv = D * j0, fr = -k * D * j1, fz = D_z * j0;
    for (int p = 0; p < rule.pole_count; ++p) {
      const double window = rule.window[p][i];
      fv -= res_v[p] * window;
      fr -= res_r[p] * window;
      fz -= res_z[p] * window;
    }
    const double w = rule.weight[i];
    pv_v += w * fv;
    pv_r += w * fr;
    pv_z += w * fz;
  }
  c.value += pv_v;
  c.d_dR += pv_r;
  c.d_dz += pv_z;
  return assemble(c, R, dx, dy, k0);
}

WavePart FiniteDepthGreenFunction::tabulated(double R, double dx, double dy, double z, double zeta,
                                             Eigen::Vector3cd* source_gradient) const {
  using namespace finite_depth_green;
  const double h = h_;
  auto c = common_terms(R, z, zeta, h, nu_, k0_);
  // A(R, v1) + B(R, v2) + B(R, v3) + B(R, v4), u = -v; dv/dz = +1, +1, -1, -1.
  const auto a = tables_->a(R, 2.0 * h - (z + zeta));
  const auto b2 = tables_->b(R, 2.0 * h - (z - zeta));
  const auto b3 = tables_->b(R, 2.0 * h + (z - zeta));
  const auto b4 = tables_->b(R, 4.0 * h + (z + zeta));
  c.value += a.f + b2.f + b3.f + b4.f;
  c.d_dR += a.f_R + b2.f_R + b3.f_R + b4.f_R;
  // d/dzeta: the same tables with z and zeta exchanged (dv/dzeta = +1, -1, +1, -1).
  const double d_dzeta = c.d_dz + a.f_v - b2.f_v + b3.f_v - b4.f_v;
  c.d_dz += a.f_v + b2.f_v - b3.f_v - b4.f_v;
  return assemble(c, R, dx, dy, k0_, source_gradient, d_dzeta);
}

}  // namespace nami::bem
