// Deep-water free-surface Green function: the exact representation, its tables and the far field
// (docs/theory/green_functions.md, section 1; notation of include/nami/bem/deep_water_green.hpp,
// V = -Y >= 0 the non-dimensional depth of the image point).
#include "nami/bem/deep_water_green.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "bem/detail/lagrange.hpp"
#include "bem/detail/special_functions.hpp"
#include "nami/core/check.hpp"
#include "nami/core/error.hpp"
#include "nami/core/constants.hpp"

namespace nami::bem {

namespace deep_water_green {

constexpr double near_radius = 2.0;   // rho below: the exact representation
constexpr double far_radius = 28.0;   // rho above: the far-field expansion
// Terms n = 0..20 of the far-field series: its error is about 20!/28^21 = 1e-12 (the series is
// asymptotic; at rho = 20 its best truncation would leave 1e-9, too much for dF/dY ~ 1/rho^2).
constexpr int far_terms = 20;

struct RealPart {
  double f0, f0_x;  // F0 and dF0/dX
  double j0, j1;    // J0(X), J1(X)
};

// F0(X, 0) = -(pi/2) (H0 + Y0) and its X-derivative -1 + (pi/2) (H1 + Y1), with J0 and J1.
// Series up to X = 10; beyond, -pi Y0 - A0 and -1 + pi Y1 + X A1 with
// A0 = int_0^inf e^{-Xt} (1 + t^2)^(-1/2) dt = (pi/2)(H0 - Y0), A1 = int_0^inf e^{-Xt} (1 + t^2)^(1/2) dt
// = (pi / 2X)(H1 - Y1) (A&S 12.1.? integral of Struve - Neumann, DLMF 11.5.2), by Gauss-Legendre.
void surface_values(double X, double& f, double& f_x, double& j0, double& j1) {
  if (X <= 10.0) {
    const auto s = detail::small_argument_series(X);
    const double log_x = std::log(X);
    f = s.p0 - s.j0 * log_x;
    f_x = s.p1 + s.j1 * log_x - s.j0 / X;
    j0 = s.j0;
    j1 = s.j1;
    return;
  }
  static const detail::GaussLegendre rule = detail::gauss_legendre(16);
  static constexpr std::array<double, 6> breaks = {0.0, 3.0, 8.0, 16.0, 28.0, 45.0};
  double a0 = 0.0, a1 = 0.0;
  for (std::size_t p = 0; p + 1 < breaks.size(); ++p) {
    const double mid = 0.5 * (breaks[p] + breaks[p + 1]), half = 0.5 * (breaks[p + 1] - breaks[p]);
    for (std::size_t i = 0; i < rule.x.size(); ++i) {
      const double s = mid + half * rule.x[i];  // s = X t
      const double root = std::sqrt(1.0 + (s / X) * (s / X));
      const double w = half * rule.w[i] * std::exp(-s);
      a0 += w / root;
      a1 += w * root;
    }
  }
  a0 /= X;
  a1 /= X;
  const auto b = detail::bessel_any(X);
  f = -pi * b.y0 - a0;
  f_x = -1.0 + pi * b.y1 + X * a1;
  j0 = b.j0;
  j1 = b.j1;
}

// 1/n and 1/n! for the recursion below, computed once (multiplications in place of four divisions per term:
// the recursion builds half the tables and serves every near pair with X <= V).
constexpr int recursion_terms = 400;
struct RecursionCoefficients {
  double inverse[recursion_terms], inverse_factorial[recursion_terms];
  RecursionCoefficients() {
    double factorial = 1.0;
    inverse[0] = inverse_factorial[0] = 1.0;
    for (int n = 1; n < recursion_terms; ++n) {
      factorial *= n;  // inf beyond 170!: 1/n! = 0, as the division by it gave
      inverse[n] = 1.0 / n;
      inverse_factorial[n] = 1.0 / factorial;
    }
  }
};
const RecursionCoefficients& recursion_coefficients() {
  static const RecursionCoefficients instance;
  return instance;
}

// The exact real part at X >= 0, V = -Y (V may be slightly negative for the tables' ghost nodes, then
// X > 0). F0 solves dF0/dY - F0 = 1/rho, so F0 = e^{-V} [F0(X, 0) - Q], Q = int_0^V e^u (X^2+u^2)^(-1/2) du.
RealPart real_part_exact(double X, double V) {
  RealPart r{};
  const double rho = std::hypot(X, V);
  const double decay = std::exp(-V);
  if (X <= V) {
    // Q = sum_n K_n / n!, K_n = int_0^V u^n (X^2+u^2)^(-1/2) du, with n K_n = V^(n-1) rho - (n-1) X^2 K_{n-2}
    // (stable upwards for X <= V), K_0 = ln(V + rho) - ln X, K_1 = rho - X. The ln X parts of the
    // K_{2m} sum to -J0(X) ln X and cancel the one of F0(X, 0): K~_n below carry none.
    const auto s = detail::small_argument_series(X);
    double k_prev = std::log(V + rho), dk_prev = X / (rho * (V + rho));  // K~_0 and d/dX
    double k_curr = rho - X, dk_curr = X / rho - 1.0;                     // K~_1
    double sum = k_prev + k_curr, sum_x = dk_prev + dk_curr;
    double v_power = 1.0;  // V^(n-1)
    const auto& c = recursion_coefficients();
    const double x_over_rho = X / rho, x2 = X * X;
    for (int n = 2; n < recursion_terms; ++n) {
      v_power *= V;
      const double k_next = (v_power * rho - (n - 1) * x2 * k_prev) * c.inverse[n];
      const double dk_next = (v_power * x_over_rho - (n - 1) * (2.0 * X * k_prev + x2 * dk_prev)) * c.inverse[n];
      const double term = k_next * c.inverse_factorial[n];
      sum += term;
      sum_x += dk_next * c.inverse_factorial[n];
      k_prev = k_curr;
      dk_prev = dk_curr;
      k_curr = k_next;
      dk_curr = dk_next;
      if (n > V + 2.0 && std::abs(term) < 1e-17 * (1.0 + std::abs(sum))) break;
    }
    r.f0 = decay * (s.p0 - sum);
    r.f0_x = decay * (s.p1 - sum_x);
    r.j0 = s.j0;
    r.j1 = s.j1;
    return r;
  }
  // X > V: Q and dQ/dX = -X int_0^V e^u (X^2+u^2)^(-3/2) du by 16-point Gauss-Legendre on panels of
  // length <= 2 (the integrand's singularities u = +-iX lie beyond the panels' Bernstein ellipse).
  double f_surface, f_surface_x;
  surface_values(X, f_surface, f_surface_x, r.j0, r.j1);
  static const detail::GaussLegendre rule = detail::gauss_legendre(16);
  const int panels = std::max(1, static_cast<int>(std::ceil(std::abs(V) / 2.0)));
  double q = 0.0, q3 = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double a = V * p / panels, b = V * (p + 1) / panels;
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (std::size_t i = 0; i < rule.x.size(); ++i) {
      const double u = mid + half * rule.x[i];
      const double inv = 1.0 / std::sqrt(X * X + u * u);
      const double w = half * rule.w[i] * std::exp(u);
      q += w * inv;
      q3 += w * inv * inv * inv;
    }
  }
  r.f0 = decay * (f_surface - q);
  r.f0_x = decay * (f_surface_x + X * q3);
  return r;
}

// Tables of F0 and dF0/dX on X, V in [0, 28] (step 0.1, three ghost nodes each side: by parity in X,
// F0 even and dF0/dX odd; by the analytic continuation of the exact formula to V < 0), and of J0, J1.
class Tables {
 public:
  static constexpr double step = 0.1;
  static constexpr int ghost = 3;
  static constexpr int nodes = 281;                   // 0 .. 28
  static constexpr int width = nodes + 2 * ghost;     // with ghosts
  static constexpr double bessel_step = 0.05;
  static constexpr int bessel_nodes = 561;  // 0 .. 28
  static constexpr int bessel_width = bessel_nodes + 2 * ghost;

  Tables() : values_(2 * width * width), bessel_(4 * bessel_width) {
    static const detail::GaussLegendre rule = detail::gauss_legendre(8);
    for (int i = 0; i < nodes + ghost; ++i) {
      const double X = i * step;
      // Down each column, Q = int_0^V e^u (X^2+u^2)^(-1/2) du grows by 8-point Gauss-Legendre over each
      // step while X > V (the integrand's poles u = +-iX are at least 10 steps away for X >= 1).
      double f_surface = 0.0, f_surface_x = 0.0, j0 = 0.0, j1 = 0.0, q = 0.0, q3 = 0.0;
      if (X >= 1.0) surface_values(X, f_surface, f_surface_x, j0, j1);
      for (int j = 0; j < width; ++j) {
        const double V = (j - ghost) * step;
        RealPart r{};
        // Nodes closer than 1 to the singularity are never in the stencil of a point with rho >= 2.
        if (std::hypot(X, V) < 1.0) {
        } else if (X >= 1.0 && V > 0.0 && X > V) {
          const double a = V - step, mid = 0.5 * (a + V), half = 0.5 * step;
          for (std::size_t k = 0; k < rule.x.size(); ++k) {
            const double u = mid + half * rule.x[k];
            const double inv = 1.0 / std::sqrt(X * X + u * u);
            const double w = half * rule.w[k] * std::exp(u);
            q += w * inv;
            q3 += w * inv * inv * inv;
          }
          const double decay = std::exp(-V);
          r.f0 = decay * (f_surface - q);
          r.f0_x = decay * (f_surface_x + X * q3);
        } else {
          r = real_part_exact(X, V);
        }
        set(i, j, r.f0, r.f0_x);
        if (i > 0 && i <= ghost) set(-i, j, r.f0, -r.f0_x);
      }
    }
    for (int i = 0; i < bessel_nodes + ghost; ++i) {
      const double x = i * bessel_step;
      detail::BesselLarge b{};
      if (x <= 10.0) {
        const auto s = detail::small_argument_series(x);
        b.j0 = s.j0;
        b.j1 = s.j1;
      }
      // Y0 and Y1 are tabulated from x = 0.5 (used from x = 1, where the stencil starts at 0.85).
      if (x > 10.0 || x >= 0.5) {
        const auto any = detail::bessel_any(x);
        if (x > 10.0) {
          b.j0 = any.j0;
          b.j1 = any.j1;
        }
        b.y0 = any.y0;
        b.y1 = any.y1;
      }
      double* node = &bessel_[4 * (i + ghost)];
      node[0] = b.j0;
      node[1] = b.j1;
      node[2] = b.y0;
      node[3] = b.y1;
      if (i > 0 && i <= ghost) {
        double* mirror = &bessel_[4 * (ghost - i)];
        mirror[0] = b.j0;
        mirror[1] = -b.j1;
        mirror[2] = mirror[3] = 0.0;  // never used (x >= 1 for Y)
      }
    }
  }

  // F0 and dF0/dX at 0 <= X, V <= 28.
  void interpolate(double X, double V, double& f0, double& f0_x) const {
    const double sx = X / step, sv = V / step;
    const int i = std::min(static_cast<int>(sx), nodes - 2), j = std::min(static_cast<int>(sv), nodes - 2);
    double wx[6], wv[6];
    detail::lagrange6(sx - i, wx);
    detail::lagrange6(sv - j, wv);
    double a = 0.0, b = 0.0;
    for (int p = 0; p < 6; ++p) {
      const double* row = &values_[2 * ((i - 2 + p + ghost) * width + (j - 2 + ghost))];
      double ra = 0.0, rb = 0.0;
      for (int q = 0; q < 6; ++q) {
        ra += wv[q] * row[2 * q];
        rb += wv[q] * row[2 * q + 1];
      }
      a += wx[p] * ra;
      b += wx[p] * rb;
    }
    f0 = a;
    f0_x = b;
  }

  // J0 and J1 at 0 <= x <= 28.
  void bessel(double x, double& j0, double& j1) const {
    const double s = x / bessel_step;
    const int i = std::min(static_cast<int>(s), bessel_nodes - 2);
    double w[6];
    detail::lagrange6(s - i, w);
    const double* p = &bessel_[4 * (i - 2 + ghost)];
    double a = 0.0, b = 0.0;
    for (int k = 0; k < 6; ++k) {
      a += w[k] * p[4 * k];
      b += w[k] * p[4 * k + 1];
    }
    j0 = a;
    j1 = b;
  }

  // J0, J1, Y0, Y1 at 1 <= x <= 28.
  detail::BesselLarge bessel_all(double x) const {
    const double s = x / bessel_step;
    const int i = std::min(static_cast<int>(s), bessel_nodes - 2);
    double w[6];
    detail::lagrange6(s - i, w);
    const double* p = &bessel_[4 * (i - 2 + ghost)];
    detail::BesselLarge b{};
    for (int k = 0; k < 6; ++k) {
      b.j0 += w[k] * p[4 * k];
      b.j1 += w[k] * p[4 * k + 1];
      b.y0 += w[k] * p[4 * k + 2];
      b.y1 += w[k] * p[4 * k + 3];
    }
    return b;
  }

 private:
  void set(int i, int j, double f0, double f0_x) {
    values_[2 * ((i + ghost) * width + j)] = f0;
    values_[2 * ((i + ghost) * width + j) + 1] = f0_x;
  }
  std::vector<double> values_;  // (F0, dF0/dX) interleaved, X-major
  std::vector<double> bessel_;  // (J0, J1, Y0, Y1) interleaved
};

const Tables& tables() {
  static const Tables instance;  // built once, thread-safe (C++11 static initialisation)
  return instance;
}

// The far-field recursion's constants (2n+3)/(n+2) and (n+1)/(n+2).
struct FarCoefficients {
  double a[far_terms + 1], b[far_terms + 1];
  FarCoefficients() {
    for (int n = 0; n <= far_terms; ++n) {
      a[n] = (2.0 * n + 3.0) / (n + 2.0);
      b[n] = (n + 1.0) / (n + 2.0);
    }
  }
};
const FarCoefficients& far_coefficients() {
  static const FarCoefficients instance;
  return instance;
}

DeepWaterIntegral assemble(double f0, double f0_x, double rho, double decay, double j0, double j1) {
  DeepWaterIntegral r;
  r.value = {f0, pi * decay * j0};
  r.d_dX = {f0_x, -pi * decay * j1};
  r.d_dY = {f0 + 1.0 / rho, pi * decay * j0};
  return r;
}

void check_arguments(double X, double Y) {
  if (!(X >= 0.0) || !std::isfinite(X))
    throw InvalidArgument("X = nu R [-] must be finite and >= 0, got " + check::format_number(X));
  if (!(Y <= 0.0) || !std::isfinite(Y))
    throw InvalidArgument("Y = nu (z + zeta) [-] must be finite and <= 0, got " + check::format_number(Y));
  if (X == 0.0 && Y == 0.0)
    throw InvalidArgument("X = nu R and Y = nu (z + zeta) [-] must not both be 0 (the logarithmic singularity "
                          "of the free-surface Green function), got X = 0, Y = 0");
}

}  // namespace deep_water_green

DeepWaterIntegral deep_water_integral_exact(double X, double Y) {
  using namespace deep_water_green;
  check_arguments(X, Y);
  const double V = -Y;
  const auto r = real_part_exact(X, V);
  return assemble(r.f0, r.f0_x, std::hypot(X, V), std::exp(-V), r.j0, r.j1);
}

DeepWaterIntegral deep_water_integral(double X, double Y) {
  using namespace deep_water_green;
  check_arguments(X, Y);
  const double V = -Y;
  const double rho = std::sqrt(X * X + V * V);  // X, V finite and >= 0 (checked): no overflow concern below 1e150
  const double decay = std::exp(-V);
  if (rho < near_radius) {
    const auto r = real_part_exact(X, V);
    return assemble(r.f0, r.f0_x, rho, decay, r.j0, r.j1);
  }
  if (rho <= far_radius) {
    const Tables& t = tables();
    double f0, f0_x, j0, j1;
    t.interpolate(X, V, f0, f0_x);
    t.bessel(X, j0, j1);
    return assemble(f0, f0_x, rho, decay, j0, j1);
  }
  // Far field: F0 = -pi e^{-V} Y0(X) + S, S = -sum_n n! P_n(mu) / rho^(n+1), mu = V / rho (the
  // expansion of the non-oscillating part at small wavenumbers; its error is ~ N! / rho^(N+1)).
  // dS/dX = sum_n n! X P'_{n+1}(mu) / rho^(n+3);  dS/dY = S + 1/rho.
  const double mu = V / rho, inv_rho = 1.0 / rho, inv_rho2 = inv_rho * inv_rho;
  const auto& c = far_coefficients();
  double p_prev = 1.0, p_curr = mu;        // P_n, P_{n+1}
  double dp_curr = 1.0;                    // P'_{n+1}
  double scale = inv_rho;                  // n! / rho^(n+1)
  double s_tail = 0.0, s_x = 0.0;          // S without its n = 0 term (dS/dY = S + 1/rho), dS/dX
  for (int n = 0; n <= far_terms; ++n) {
    if (n > 0) s_tail -= scale * p_prev;
    s_x += scale * dp_curr;
    // P_{n+2} = ((2n+3) mu P_{n+1} - (n+1) P_n) / (n+2);  P'_{n+2} = (n+2) P_{n+1} + mu P'_{n+1}
    const double p_next = c.a[n] * mu * p_curr - c.b[n] * p_prev;
    dp_curr = (n + 2.0) * p_curr + mu * dp_curr;
    p_prev = p_curr;
    p_curr = p_next;
    scale *= (n + 1.0) * inv_rho;
  }
  s_x *= X * inv_rho2;
  const double s = s_tail - inv_rho;
  // The oscillating part. Below X = 1 (then V > 27.9) it is below pi e^-V |Y0(X)| < 1e-11 |S| and the
  // expansion in -pi e^-V Y0(X) no longer holds (Y0 diverges while F0 stays smooth at X = 0): omitted.
  detail::BesselLarge b{};
  bool oscillating = true;
  if (X >= 28.0) {
    b = detail::bessel_large_argument(X);
  } else if (X >= 1.0) {
    b = tables().bessel_all(X);
  } else {
    tables().bessel(X, b.j0, b.j1);
    oscillating = false;
  }
  DeepWaterIntegral r;
  const double y0_term = oscillating ? -pi * decay * b.y0 : 0.0;
  const double y1_term = oscillating ? pi * decay * b.y1 : 0.0;
  r.value = {y0_term + s, pi * decay * b.j0};
  r.d_dX = {y1_term + s_x, -pi * decay * b.j1};
  r.d_dY = {y0_term + s_tail, pi * decay * b.j0};
  return r;
}

DeepWaterGreenFunction::DeepWaterGreenFunction(double omega, double g)
    : omega_(check::positive(omega, "omega", "rad/s")), nu_(omega * omega / check::positive(g, "g", "m/s^2")) {
  deep_water_green::tables();
}

WavePart DeepWaterGreenFunction::wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  const auto both = wave_part_pair(x, xi);
  return {both.value, both.gradient};
}

WavePartPair DeepWaterGreenFunction::wave_part_pair(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  if (!(x.z() <= 0.0) || !(xi.z() <= 0.0) || !x.allFinite() || !xi.allFinite())
    throw InvalidArgument("x and xi [m] must be finite points in the fluid (z <= 0), got x.z = " +
                          check::format_number(x.z()) + ", xi.z = " + check::format_number(xi.z()));
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double R = std::sqrt(dx * dx + dy * dy);
  const double X = nu_ * R, Y = nu_ * (x.z() + xi.z());
  if (X == 0.0 && Y == 0.0)
    throw InvalidArgument("x and xi [m] must not coincide on the free surface z = 0 (the logarithmic "
                          "singularity of G_wave), got both at z = 0 and R = 0");
  const auto f = deep_water_integral(X, Y);
  WavePartPair w;
  w.value = 2.0 * nu_ * f.value;
  const double scale = 2.0 * nu_ * nu_;
  const std::complex<double> horizontal = R > 0.0 ? scale * f.d_dX / R : std::complex<double>(0.0);
  const std::complex<double> vertical = scale * f.d_dY;
  w.gradient << horizontal * dx, horizontal * dy, vertical;
  w.source_gradient << -horizontal * dx, -horizontal * dy, vertical;
  return w;
}

}  // namespace nami::bem

namespace nami::bem::detail {
void bessel_j01(double x, double& j0, double& j1) {
  using namespace nami::bem::deep_water_green;
  if (x <= 28.0) {
    tables().bessel(x, j0, j1);
    return;
  }
  const auto b = bessel_large_argument(x);
  j0 = b.j0;
  j1 = b.j1;
}
}  // namespace nami::bem::detail
