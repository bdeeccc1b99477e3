#include "nami/ship/hull.hpp"

#include <cmath>
#include <string>

#include "nami/core/check.hpp"
#include "nami/core/error.hpp"

namespace nami::ship {

namespace {

bool pointed(const SectionOffsets& s) { return s.y.empty() && s.z.empty(); }

// First moment about the waterline (z = 0) of the immersed (mirrored) section area [m^3], by the same shoelace
// closure as SectionOffsets::area: centroid z = moment / area.
double area_moment_z(const SectionOffsets& s) {
  double sum = 0.0;  // integral of z dA over the starboard half, doubled
  for (std::size_t i = 0; i + 1 < s.y.size(); ++i) {
    const double cross = s.y[i] * s.z[i + 1] - s.y[i + 1] * s.z[i];
    sum += cross * (s.z[i] + s.z[i + 1]);
  }
  return sum / 3.0;  // 2 * (1/6) sum cross (z_i + z_{i+1}); the contour (keel, waterline, centre) is counter-clockwise in (y, z)
}

// Integral over x of f sampled at the stations: Simpson when equally spaced and odd in number, else trapezoid.
double integrate_stations(std::span<const double> x, std::span<const double> f) {
  const std::size_t n = x.size();
  const double h = (x.back() - x.front()) / static_cast<double>(n - 1);
  bool uniform = n % 2 == 1;
  for (std::size_t i = 1; i < n && uniform; ++i) uniform = std::abs(x[i] - x[i - 1] - h) <= 1e-9 * std::abs(h);
  double sum = 0.0;
  if (uniform) {
    for (std::size_t i = 0; i < n; ++i) sum += f[i] * (i == 0 || i + 1 == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
    return sum * h / 3.0;
  }
  for (std::size_t i = 0; i + 1 < n; ++i) sum += 0.5 * (f[i] + f[i + 1]) * (x[i + 1] - x[i]);
  return sum;
}

}  // namespace

double integrate_over_stations(std::span<const double> x, std::span<const double> f) {
  check::same_size(x.size(), f.size(), "stations x", "integrand f");
  if (x.size() < 2) check::fail("stations", "-", ">= 2", static_cast<double>(x.size()));
  return integrate_stations(x, f);
}

std::vector<double> station_weights(std::span<const double> x) {
  std::vector<double> w(x.size()), unit(x.size(), 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    unit[i] = 1.0;
    w[i] = integrate_over_stations(x, unit);
    unit[i] = 0.0;
  }
  return w;
}

void Hull::validate() const {
  check::same_size(x.size(), sections.size(), "hull stations x", "hull sections");
  if (x.size() < 3) check::fail("hull stations", "-", ">= 3", static_cast<double>(x.size()));
  check::strictly_increasing(x, "hull station x", "m");
  bool any = false;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    if (pointed(sections[i])) continue;
    any = true;
    try {
      sections[i].validate();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("station " + std::to_string(i + 1) + " (x = " + check::format_number(x[i]) + " m): " + e.what());
    }
  }
  if (!any) throw InvalidArgument("hull: every station is pointed (no immersed section)");
}

Hull wigley_hull(double length, double beam, double draft, int stations, int points) {
  check::positive(length, "length L", "m");
  check::positive(beam, "beam B", "m");
  check::positive(draft, "draft T", "m");
  check::integer_in_range(stations, 3, 10001, "stations");
  if (stations % 2 == 0) check::fail("stations", "-", "odd (Simpson's rule)", stations);
  check::integer_in_range(points, 2, 100000, "points");
  Hull hull;
  for (int i = 0; i < stations; ++i) {
    const double xi = -1.0 + 2.0 * i / (stations - 1);  // 2x/L
    hull.x.push_back(0.5 * length * xi);
    const double half = 0.5 * beam * (1.0 - xi * xi);
    SectionOffsets s;
    if (i > 0 && i + 1 < stations) {
      for (int k = 0; k <= points; ++k) {
        const double zeta = 1.0 - static_cast<double>(k) / points;  // -z/T from 1 (keel) to 0 (waterline)
        s.y.push_back(k == 0 ? 0.0 : half * (1.0 - zeta * zeta));
        s.z.push_back(k == points ? 0.0 : -draft * zeta);
      }
    }
    hull.sections.push_back(std::move(s));
  }
  return hull;
}

HullHydrostatics hull_hydrostatics(const Hull& hull, double rho) {
  hull.validate();
  check::positive(rho, "rho", "kg/m^3");
  const std::size_t n = hull.x.size();
  std::vector<double> area(n), x_area(n), z_moment(n), breadth(n), x_breadth(n), x2_breadth(n), cube(n);
  HullHydrostatics h;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = hull.sections[i];
    if (pointed(s)) continue;
    area[i] = s.area();
    z_moment[i] = area_moment_z(s);
    const double b = s.half_beam();
    breadth[i] = 2.0 * b;
    cube[i] = 2.0 * b * b * b / 3.0;  // transverse second moment of the waterline strip, per unit length
    h.draft = std::max(h.draft, s.draft());
  }
  for (std::size_t i = 0; i < n; ++i) {
    x_area[i] = hull.x[i] * area[i];
    x_breadth[i] = hull.x[i] * breadth[i];
    x2_breadth[i] = hull.x[i] * hull.x[i] * breadth[i];
  }
  h.sectional_area = area;
  h.volume = integrate_stations(hull.x, area);
  if (!(h.volume > 0.0)) throw InvalidArgument("hull: displaced volume [m^3] must be > 0, got " + check::format_number(h.volume));
  h.displacement = rho * h.volume;
  h.lcb = integrate_stations(hull.x, x_area) / h.volume;
  h.kb = h.draft + integrate_stations(hull.x, z_moment) / h.volume;
  h.waterplane_area = integrate_stations(hull.x, breadth);
  h.lcf = integrate_stations(hull.x, x_breadth) / h.waterplane_area;
  h.bm_transverse = integrate_stations(hull.x, cube) / h.volume;
  h.km_transverse = h.kb + h.bm_transverse;
  const double i_l = integrate_stations(hull.x, x2_breadth) - h.lcf * h.lcf * h.waterplane_area;
  h.bm_longitudinal = i_l / h.volume;
  double max_beam = 0.0;
  for (double b : breadth) max_beam = std::max(max_beam, b);
  h.block_coefficient = h.volume / ((hull.x.back() - hull.x.front()) * max_beam * h.draft);
  return h;
}

}  // namespace nami::ship
