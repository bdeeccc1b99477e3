#include "rankine.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace nami::bem::detail {

PanelData panel_data(const Panel& panel) {
  PanelData d;
  d.geometry = panel_geometry(panel);
  d.vertex_count = panel.vertex_count;
  const auto& g = d.geometry;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d& x = panel.vertices[k];
    d.vertices[k] = x - (x - g.centroid).dot(g.normal) * g.normal;
  }
  d.gauss = gauss_points(panel, g, 2);
  return d;
}

Panel mirrored_in_free_surface(const Panel& panel) {
  Panel p = panel;
  for (auto& v : p.vertices) v.z() = -v.z();
  return p;
}

namespace rankine_helpers {  // (not `rankine`: the function of that name below)
// The solid angle from the vertices' offsets r_k = v_k - x and their lengths (computed once for both sums).
double solid_angle(const std::array<Eigen::Vector3d, 4>& r, const std::array<double, 4>& length, int count) {
  // Fan of triangles (v0, v_k, v_k+1); van Oosterom & Strackee: tan(Omega/2) = R1.(R2 x R3) / (r1 r2 r3 +
  // (R1.R2) r3 + (R1.R3) r2 + (R2.R3) r1) with R_i = v_i - x. Their sign is opposite to Omega's here.
  double omega = 0.0;
  const Eigen::Vector3d& r1 = r[0];
  const double n1 = length[0];
  for (int k = 1; k + 1 < count; ++k) {
    const Eigen::Vector3d &r2 = r[k], &r3 = r[k + 1];
    const double n2 = length[k], n3 = length[k + 1];
    const double numerator = r1.dot(r2.cross(r3));
    const double denominator = n1 * n2 * n3 + r1.dot(r2) * n3 + r1.dot(r3) * n2 + r2.dot(r3) * n1;
    omega -= 2.0 * std::atan2(numerator, denominator);
  }
  return omega;
}
void offsets(const PanelData& panel, const Eigen::Vector3d& x, std::array<Eigen::Vector3d, 4>& r, std::array<double, 4>& length) {
  for (int k = 0; k < panel.vertex_count; ++k) {
    r[k] = panel.vertices[k] - x;
    length[k] = r[k].norm();
  }
}
}  // namespace rankine_helpers

double solid_angle(const PanelData& panel, const Eigen::Vector3d& x) {
  std::array<Eigen::Vector3d, 4> r;
  std::array<double, 4> length{};
  rankine_helpers::offsets(panel, x, r, length);
  return rankine_helpers::solid_angle(r, length, panel.vertex_count);
}

RankineIntegral rankine_exact(const PanelData& panel, const Eigen::Vector3d& x, bool on_panel) {
  const auto& n = panel.geometry.normal;
  const double z = (x - panel.geometry.centroid).dot(n);
  const int count = panel.vertex_count;
  std::array<Eigen::Vector3d, 4> r;  // v_k - x
  std::array<double, 4> length{};    // |v_k - x|
  rankine_helpers::offsets(panel, x, r, length);
  const double omega = on_panel ? 0.0 : rankine_helpers::solid_angle(r, length, count);
  RankineIntegral out;
  for (int k = 0; k < count; ++k) {
    const int next = (k + 1) % count;
    const Eigen::Vector3d edge = panel.vertices[next] - panel.vertices[k];
    const double d = edge.norm();
    if (!(d > 0)) continue;
    const Eigen::Vector3d m = (edge / d).cross(n);
    const double sum = length[k] + length[next];
    // sum - d >= 0 by the triangle inequality; 0 only with x on the edge itself (then a_k = 0).
    const double gap = std::max(sum - d, 1e-300);
    const double log_term = std::log((sum + d) / gap);
    out.potential += r[k].dot(m) * log_term;
    out.gradient -= m * log_term;
  }
  out.potential -= z * omega;
  out.gradient -= omega * n;
  return out;
}

RankineIntegral rankine(const PanelData& panel, const Eigen::Vector3d& x, const RankineZones& zones, bool on_panel) {
  const Eigen::Vector3d offset = x - panel.geometry.centroid;
  const double distance = offset.norm();
  const double radius = panel.geometry.radius;
  // The zone is chosen on distance / radius rounded to 1e-9: a pair and its mirror image (symmetry.hpp), whose
  // distances may differ in the last bits, fall in the same zone even at a tie (a regular grid has many).
  const double ratio = std::round(distance / radius * 1e9) * 1e-9;
  if (on_panel || ratio < zones.near_radius) return rankine_exact(panel, x, on_panel);
  RankineIntegral out;
  if (ratio >= zones.far_radius) {
    out.potential = panel.geometry.area / distance;
    out.gradient = -panel.geometry.area * offset / (distance * distance * distance);
    return out;
  }
  for (const auto& q : panel.gauss) {
    const Eigen::Vector3d r = x - q.point;
    const double rn = r.norm();
    out.potential += q.weight / rn;
    out.gradient -= q.weight * r / (rn * rn * rn);
  }
  return out;
}

}  // namespace nami::bem::detail
