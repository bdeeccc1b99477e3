#include "nami/ship/parametric_hull.hpp"

#include <array>
#include <cmath>
#include <string>

#include "nami/core/check.hpp"
#include "nami/core/error.hpp"

namespace nami::ship {

namespace parametric_hull_detail {

// The curve of both the sectional areas and the waterline: 1 on the parallel middle body s <= p, 1 - t^n beyond,
// t = (s - p) / (1 - p), s = |2x/L|.
double fullness(double s, double n, double p) {
  if (s <= p) return 1.0;
  const double t = (s - p) / (1.0 - p);
  return t >= 1.0 ? 0.0 : 1.0 - std::pow(t, n);
}

// Closed forms of one half of that curve over s in [0, 1]: its area int a ds and first moment int s a ds.
double half_area(double n, double p) { return p + (1.0 - p) * n / (n + 1.0); }
double half_moment(double n, double p) {
  return 0.5 * p * p + (1.0 - p) * (p * n / (n + 1.0) + (1.0 - p) * n / (2.0 * (n + 2.0)));
}
// n from the half area A: A = p + (1 - p) r, r = n / (n + 1).
double exponent_of_area(double area, double p) {
  const double r = (area - p) / (1.0 - p);
  return r / (1.0 - r);
}

// Area of the mirrored section below the waterline from the starboard offsets: 2 int y dz along the polyline.
double polyline_area(const std::vector<double>& y, const std::vector<double>& z) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < y.size(); ++i) sum += (y[i] + y[i + 1]) * (z[i + 1] - z[i]);
  return sum;
}

// Two straight segments keel (0, -T) -> ((b/2) sigma, -T sigma) -> (b/2, 0): area sigma b T for sigma in (0, 1]
// (sigma = 1 the box, 1/2 the straight V, below 1/2 a hollow section).
SectionOffsets chine_section(double half_beam, double draft, double sigma) {
  SectionOffsets s;
  s.y = {0.0, half_beam * sigma, half_beam};
  s.z = {-draft, -draft * sigma, 0.0};
  if (sigma >= 1.0) s = SectionOffsets{{0.0, half_beam, half_beam}, {-draft, -draft, 0.0}};
  return s;
}

}  // namespace parametric_hull_detail

std::string_view to_string(ParametricSectionKind kind) {
  switch (kind) {
    case ParametricSectionKind::pointed: return "pointed";
    case ParametricSectionKind::lewis: return "lewis";
    case ParametricSectionKind::chine: return "chine";
  }
  return "?";
}

ParametricHull parametric_hull(const ParametricHullParticulars& q) {
  using namespace parametric_hull_detail;
  const double L = check::positive(q.length, "length L", "m");
  const double B = check::positive(q.beam, "beam B", "m");
  const double T = check::positive(q.draft, "draft T", "m");
  check::in_range(q.midship_coefficient, 1e-6, 1.0, "midship coefficient Cm", "-");
  const double Cm = q.midship_coefficient;
  const double p = check::in_range(q.parallel_middle_body, 0.0, 0.8, "parallel middle body fraction of L", "-");
  const double low = 0.5 * (1.0 + p);  // the half area at n = 1 (a straight run: a kink at the shoulder below it)
  const double Cb = check::finite(q.block_coefficient, "block coefficient Cb", "-");
  if (!(Cb < Cm))
    check::fail("block coefficient Cb", "-", "< Cm = " + check::format_number(Cm) + " (the prismatic coefficient Cb/Cm below 1)", Cb);
  if (!(Cb > low * Cm))
    check::fail("block coefficient Cb", "-",
                "> Cm (1 + p) / 2 = " + check::format_number(low * Cm) + " (a sectional-area curve without a kink at the shoulder)", Cb);
  const double Cw = check::finite(q.waterplane_coefficient, "waterplane coefficient Cw", "-");
  if (!(Cw > Cb)) check::fail("waterplane coefficient Cw", "-", "> Cb = " + check::format_number(Cb), Cw);
  if (!(Cw < 1.0)) check::fail("waterplane coefficient Cw", "-", "< 1", Cw);
  const double lcb = check::finite(q.lcb, "LCB (forward of midship)", "m");
  check::integer_in_range(q.stations, 5, 1001, "stations");
  if (q.stations % 2 == 0) check::fail("stations", "-", "odd (a station at midship, Simpson's rule)", q.stations);
  check::integer_in_range(q.points, 3, 100000, "points");

  ParametricHull out;
  const int N = q.stations;
  for (int i = 0; i < N; ++i) out.hull.x.push_back(L * (-0.5 + static_cast<double>(i) / (N - 1)));
  const std::vector<double> w = station_weights(out.hull.x);
  const double Cp = Cb / Cm, c = lcb / (0.5 * L);  // targets in s units: mean of a over [-1, 1], centroid

  // 1. Closed-form start: half areas A_a + A_f = 2 Cp, moments M_f - M_a = 2 Cp c; bisection on A_f.
  const double top = 1.0 - 1e-9, bottom = low + 1e-9;
  double lo = std::max(bottom, 2.0 * Cp - top), hi = std::min(top, 2.0 * Cp - bottom);
  auto imbalance = [&](double af) {
    return half_moment(exponent_of_area(af, p), p) - half_moment(exponent_of_area(2.0 * Cp - af, p), p) - 2.0 * Cp * c;
  };
  if (!(lo < hi) || imbalance(lo) > 0.0 || imbalance(hi) < 0.0) {
    const double reach_aft = lo < hi ? imbalance(lo) + 2.0 * Cp * c : 0.0, reach_fore = lo < hi ? imbalance(hi) + 2.0 * Cp * c : 0.0;
    check::fail("LCB (forward of midship)", "m",
                "within the reach of the sectional-area curve for Cb/Cm = " + check::format_number(Cp) + ": [" +
                    check::format_number(0.25 * L * reach_aft / Cp) + ", " + check::format_number(0.25 * L * reach_fore / Cp) + "]",
                lcb);
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (imbalance(mid) < 0.0 ? lo : hi) = mid;
  }
  const double af = 0.5 * (lo + hi);
  std::array<double, 2> t{std::log(exponent_of_area(2.0 * Cp - af, p) - 1.0), std::log(exponent_of_area(af, p) - 1.0)};

  // 2. Newton on (ln(n_aft - 1), ln(n_fore - 1)) with the stations' own rule: volume and LCB exact for that rule.
  std::vector<double> a(N);
  auto residual = [&](const std::array<double, 2>& u) {
    double vol = 0.0, mom = 0.0;
    for (int i = 0; i < N; ++i) {
      const double x = out.hull.x[i];
      a[i] = fullness(std::abs(2.0 * x / L), 1.0 + std::exp(x < 0.0 ? u[0] : u[1]), p);
      vol += w[i] * a[i];
      mom += w[i] * a[i] * x;
    }
    return std::array<double, 2>{vol / L - Cp, mom / (0.5 * L * L) - Cp * c};
  };
  auto size = [](const std::array<double, 2>& r) { return std::hypot(r[0], r[1]); };
  auto r = residual(t);
  for (int it = 0; it < 60 && size(r) > 1e-14; ++it) {
    double J[2][2];
    for (int k = 0; k < 2; ++k) {
      auto u = t;
      u[k] += 1e-7;
      const auto rk = residual(u);
      J[0][k] = (rk[0] - r[0]) / 1e-7, J[1][k] = (rk[1] - r[1]) / 1e-7;
    }
    const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    if (!(std::abs(det) > 0.0)) break;
    const std::array<double, 2> step{(J[1][1] * r[0] - J[0][1] * r[1]) / det, (J[0][0] * r[1] - J[1][0] * r[0]) / det};
    double lambda = 1.0;
    for (int halving = 0; halving < 30; ++halving, lambda *= 0.5) {
      const std::array<double, 2> u{t[0] - lambda * step[0], t[1] - lambda * step[1]};
      const auto ru = residual(u);
      if (size(ru) < size(r)) {
        t = u, r = ru;
        break;
      }
    }
  }
  if (!(size(r) <= 1e-11))
    throw NumericalError("parametric hull: the sectional-area curve's exponents did not reach Cb and LCB on " + std::to_string(N) +
                         " stations (residual " + check::format_number(size(r)) + "); use more stations");
  r = residual(t);  // leaves a[] at the solution
  out.sac_exponent_aft = 1.0 + std::exp(t[0]);
  out.sac_exponent_fore = 1.0 + std::exp(t[1]);

  // 3. The waterline: exponents kappa n_aft and kappa n_fore, kappa by bisection on ln kappa for the rule's waterplane
  // area (increasing in kappa). sigma = A / (b T) tends to Cm / kappa at the ends and stays below Cm when kappa >= 1.
  auto waterplane = [&](double u) {
    double sum = 0.0;
    for (int i = 0; i < N; ++i) {
      const double x = out.hull.x[i];
      sum += w[i] * fullness(std::abs(2.0 * x / L), std::exp(u) * (x < 0.0 ? out.sac_exponent_aft : out.sac_exponent_fore), p);
    }
    return sum / L;
  };
  double ulo = -12.0, uhi = 12.0;
  if (!(waterplane(ulo) < Cw && waterplane(uhi) > Cw))
    check::fail("waterplane coefficient Cw", "-",
                "reachable on " + std::to_string(N) + " stations: (" + check::format_number(waterplane(ulo)) + ", " +
                    check::format_number(waterplane(uhi)) + ")",
                Cw);
  for (int it = 0; it < 200 && uhi - ulo > 1e-14; ++it) {
    const double mid = 0.5 * (ulo + uhi);
    (waterplane(mid) < Cw ? ulo : uhi) = mid;
  }
  const double kappa = std::exp(0.5 * (ulo + uhi));
  out.waterline_exponent_aft = kappa * out.sac_exponent_aft;
  out.waterline_exponent_fore = kappa * out.sac_exponent_fore;

  // 4. The sections.
  for (int i = 0; i < N; ++i) {
    const double x = out.hull.x[i], s = std::abs(2.0 * x / L);
    const double half_beam = 0.5 * B * fullness(s, x < 0.0 ? out.waterline_exponent_aft : out.waterline_exponent_fore, p), area = Cm * B * T * a[i];
    if (i == 0 || i == N - 1 || !(half_beam > 0.0) || !(area > 0.0)) {
      out.hull.sections.emplace_back();
      out.kind.push_back(ParametricSectionKind::pointed);
      out.area_coefficient.push_back(0.0);
      continue;
    }
    const double sigma = area / (2.0 * half_beam * T);
    if (sigma > 1.0 + 1e-12)
      check::fail("waterplane coefficient Cw", "-",
                  "large enough for the sections: at x = " + check::format_number(x) + " m the area " + check::format_number(area) +
                      " m^2 exceeds breadth x draft " + check::format_number(2.0 * half_beam * T) + " m^2 (sigma = " +
                      check::format_number(sigma) + " > 1)",
                  Cw);
    out.area_coefficient.push_back(sigma);
    SectionOffsets section;
    ParametricSectionKind kind = ParametricSectionKind::lewis;
    try {
      section = lewis_offsets(lewis_form(2.0 * half_beam, T, sigma), q.points);
      // The polygon inscribed in the Lewis contour falls short of its area by O(points^-2): scale the interior
      // half-breadths (the area is linear in them) so that it is exact.
      std::vector<double> bare = section.y;
      for (std::size_t k = 1; k + 1 < bare.size(); ++k) bare[k] = 0.0;
      const double a0 = polyline_area(bare, section.z), a1 = polyline_area(section.y, section.z);
      const double f = (area - a0) / (a1 - a0);
      for (std::size_t k = 1; k + 1 < section.y.size(); ++k) section.y[k] *= f;
    } catch (const InvalidArgument&) {
      section = chine_section(half_beam, T, std::min(sigma, 1.0));
      kind = ParametricSectionKind::chine;
    }
    out.hull.sections.push_back(std::move(section));
    out.kind.push_back(kind);
  }
  out.hull.validate();
  return out;
}

}  // namespace nami::ship
