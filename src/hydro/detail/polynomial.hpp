// Small polynomials (the particular solutions, body velocities and their smooth extensions of the
// region-matching solution are polynomials of degree <= 4) and their exact integrals against the
// vertical modes cos(kappa Y) and cosh(k0 Y) / cosh(k0 h), robust for every kappa >= 0.
#pragma once

#include <array>
#include <cstddef>

namespace nami::hydro::detail {

/// p(z) = sum_k c[k] z^k, degree <= 8.
struct Poly {
  std::array<double, 9> c{};

  static Poly constant(double a) {
    Poly p;
    p.c[0] = a;
    return p;
  }
  [[nodiscard]] double operator()(double z) const;
  [[nodiscard]] Poly derivative() const;
  [[nodiscard]] int degree() const;
  [[nodiscard]] bool is_zero() const { return degree() < 0; }
  /// Exact integral over [a, b].
  [[nodiscard]] double integral(double a, double b) const;
  /// True when only even powers are present.
  [[nodiscard]] bool is_even() const;
};
Poly operator+(const Poly& a, const Poly& b);
Poly operator-(const Poly& a, const Poly& b);
Poly operator*(double s, const Poly& a);
/// Product (the degrees must add up to <= 8).
Poly operator*(const Poly& a, const Poly& b);

/// A function of Y = y + h on [0, h] given by one polynomial on [0, c] (under the body's keel level,
/// the aperture) and another on [c, h] (beside the body).
struct PiecewisePoly {
  Poly lower, upper;
  [[nodiscard]] double operator()(double Y, double c) const { return Y < c ? lower(Y) : upper(Y); }
};

/// int_a^b p(Y) cos(kappa Y) dY (kappa >= 0): repeated integration by parts, or the Taylor series of
/// cos where kappa |Y| is small and the parts would cancel.
double integrate_cos(const Poly& p, double kappa, double a, double b);
/// int_a^b p(Y) cosh(k Y) / cosh(k h) dY for 0 <= a <= b <= h (no overflow for large k h).
double integrate_cosh_normalised(const Poly& p, double k, double h, double a, double b);

}  // namespace nami::hydro::detail
