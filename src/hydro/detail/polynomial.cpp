#include "hydro/detail/polynomial.hpp"

#include <cmath>

#include "hydro/detail/edge_basis.hpp"

namespace nami::hydro::detail {

double Poly::operator()(double z) const {
  double value = 0.0;
  for (int k = 8; k >= 0; --k) value = value * z + c[static_cast<std::size_t>(k)];
  return value;
}

Poly Poly::derivative() const {
  Poly d;
  for (int k = 1; k <= 8; ++k) d.c[static_cast<std::size_t>(k - 1)] = k * c[static_cast<std::size_t>(k)];
  return d;
}

int Poly::degree() const {
  for (int k = 8; k >= 0; --k)
    if (c[static_cast<std::size_t>(k)] != 0.0) return k;
  return -1;
}

double Poly::integral(double a, double b) const {
  double sum = 0.0;
  for (int k = 0; k <= 8; ++k) {
    const double ck = c[static_cast<std::size_t>(k)];
    if (ck != 0.0) sum += ck * (std::pow(b, k + 1) - std::pow(a, k + 1)) / (k + 1);
  }
  return sum;
}

bool Poly::is_even() const {
  for (int k = 1; k <= 8; k += 2)
    if (c[static_cast<std::size_t>(k)] != 0.0) return false;
  return true;
}

Poly operator+(const Poly& a, const Poly& b) {
  Poly r;
  for (std::size_t k = 0; k < r.c.size(); ++k) r.c[k] = a.c[k] + b.c[k];
  return r;
}

Poly operator-(const Poly& a, const Poly& b) {
  Poly r;
  for (std::size_t k = 0; k < r.c.size(); ++k) r.c[k] = a.c[k] - b.c[k];
  return r;
}

Poly operator*(double s, const Poly& a) {
  Poly r;
  for (std::size_t k = 0; k < r.c.size(); ++k) r.c[k] = s * a.c[k];
  return r;
}

Poly operator*(const Poly& a, const Poly& b) {
  Poly r;
  for (int i = 0; i <= a.degree(); ++i)
    for (int j = 0; j <= b.degree(); ++j)
      r.c[static_cast<std::size_t>(i + j)] += a.c[static_cast<std::size_t>(i)] * b.c[static_cast<std::size_t>(j)];
  return r;
}

namespace {

// Gauss-Legendre with 20 points: exact for the polynomial times cos/cosh to double precision while
// the phase kappa (b - a) is at most 4 (where integration by parts would cancel).
template <class F>
double gauss20(const F& f, double a, double b) {
  const GaussRule& rule = gauss_legendre(20);
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double sum = 0.0;
  for (std::size_t i = 0; i < rule.x.size(); ++i) sum += rule.w[i] * f(mid + half * rule.x[i]);
  return half * sum;
}

// cosh(k Y)/cosh(k h) and sinh(k Y)/cosh(k h) for 0 <= Y <= h without overflow.
double cosh_ratio(double k, double Y, double h) {
  return std::exp(k * (Y - h)) * (1.0 + std::exp(-2.0 * k * Y)) / (1.0 + std::exp(-2.0 * k * h));
}
double sinh_ratio(double k, double Y, double h) {
  return std::exp(k * (Y - h)) * (-std::expm1(-2.0 * k * Y)) / (1.0 + std::exp(-2.0 * k * h));
}

}  // namespace

namespace {
// p and its derivatives p^(k), k = 0..degree.
int derivatives(const Poly& p, std::array<Poly, 9>& d) {
  const int n = p.degree();
  d[0] = p;
  for (int k = 1; k <= n; ++k) d[static_cast<std::size_t>(k)] = d[static_cast<std::size_t>(k - 1)].derivative();
  return n;
}
}  // namespace

double integrate_cos(const Poly& p, double kappa, double a, double b) {
  if (p.is_zero() || b == a) return 0.0;
  if (kappa * (b - a) <= 4.0) return gauss20([&](double Y) { return p(Y) * std::cos(kappa * Y); }, a, b);
  // Antiderivative sum_k p^(k) (sin, cos, -sin, -cos)[k mod 4] / kappa^(k+1).
  std::array<Poly, 9> d;
  const int n = derivatives(p, d);
  auto antiderivative = [&](double Y) {
    const double s = std::sin(kappa * Y), co = std::cos(kappa * Y);
    const double trig[4] = {s, co, -s, -co};
    double sum = 0.0, power = kappa;
    for (int k = 0; k <= n; ++k, power *= kappa) sum += d[static_cast<std::size_t>(k)](Y) * trig[k % 4] / power;
    return sum;
  };
  return antiderivative(b) - antiderivative(a);
}

double integrate_cosh_normalised(const Poly& p, double k, double h, double a, double b) {
  if (p.is_zero() || b == a) return 0.0;
  if (k * (b - a) <= 4.0) return gauss20([&](double Y) { return p(Y) * cosh_ratio(k, Y, h); }, a, b);
  // Antiderivative sum_k (+sinh, -cosh)[k mod 2] p^(k) / k^(k+1), over cosh(k h).
  std::array<Poly, 9> d;
  const int n = derivatives(p, d);
  auto antiderivative = [&](double Y) {
    const double s = sinh_ratio(k, Y, h), co = cosh_ratio(k, Y, h);
    double sum = 0.0, power = k;
    for (int j = 0; j <= n; ++j, power *= k) sum += d[static_cast<std::size_t>(j)](Y) * (j % 2 == 0 ? s : -co) / power;
    return sum;
  };
  return antiderivative(b) - antiderivative(a);
}

}  // namespace nami::hydro::detail
