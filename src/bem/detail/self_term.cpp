#include "self_term.hpp"

#include <array>
#include <cmath>
#include <map>

#include "nami/bem/symmetry.hpp"
#include "nami/core/constants.hpp"
#include "threads.hpp"

namespace nami::bem::detail {

std::vector<double> flux_consistent_self_terms(std::span<const Panel> hull, const RankineZones& zones, int threads) {
  const std::size_t n = hull.size();
  std::vector<PanelData> panels, images;
  panels.reserve(n);
  images.reserve(n);
  for (const auto& p : hull) {
    panels.push_back(panel_data(p));
    images.push_back(panel_data(mirrored_in_free_surface(p)));
  }
  // c is the same on a panel and its mirror images: one column per orbit.
  const PanelSymmetry symmetry = find_symmetry(hull);
  const int group = symmetry.group_size();
  std::vector<double> out(n, 0.0);
  run_in_threads(symmetry.orbits.size(), threads, [&](std::size_t r) {
    const std::size_t j = symmetry.orbits[r][0];
    double flux = 0.0;  // sum_i A_i K'_ij
    for (std::size_t i = 0; i < n; ++i) {
      const auto& g = panels[i].geometry;
      const auto direct = rankine(panels[j], g.centroid, zones, i == j);
      const auto mirror = rankine(images[j], g.centroid, zones);
      flux += g.area * g.normal.dot(direct.gradient + mirror.gradient);
    }
    const double c = 0.5 + flux / (4.0 * pi * panels[j].geometry.area);
    for (int e = 0; e < group; ++e) out[symmetry.orbits[r][static_cast<std::size_t>(e)]] = c;
  });
  return out;
}

bool has_sharp_concave_edge(std::span<const Panel> hull, double angle) {
  double extent = 0.0;
  for (const auto& p : hull)
    for (int k = 0; k < p.vertex_count; ++k) extent = std::max(extent, p.vertices[k].cwiseAbs().maxCoeff());
  const double quantum = 1e-9 * std::max(extent, 1e-300);
  auto key = [&](const Eigen::Vector3d& v) {
    return std::array<long long, 3>{std::llround(v.x() / quantum), std::llround(v.y() / quantum), std::llround(v.z() / quantum)};
  };
  // Edges (their two end vertices, ordered) and the panels along them.
  std::map<std::array<long long, 6>, std::vector<std::size_t>> at_edge;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const int m = hull[i].vertex_count;
    for (int k = 0; k < m; ++k) {
      auto a = key(hull[i].vertices[k]), b = key(hull[i].vertices[(k + 1) % m]);
      if (a == b) continue;
      if (b < a) std::swap(a, b);
      at_edge[{a[0], a[1], a[2], b[0], b[1], b[2]}].push_back(i);
    }
  }
  std::vector<PanelGeometry> geometry;
  geometry.reserve(hull.size());
  for (const auto& p : hull) geometry.push_back(panel_geometry(p));
  const double min_cos = std::cos(angle);
  for (const auto& [edge, list] : at_edge)
    for (std::size_t a = 0; a < list.size(); ++a)
      for (std::size_t b = a + 1; b < list.size(); ++b) {
        const auto &gi = geometry[list[a]], &gj = geometry[list[b]];
        if (gi.normal.dot(gj.normal) < min_cos && (gi.centroid - gj.centroid).dot(gj.normal) > 0 &&
            (gj.centroid - gi.centroid).dot(gi.normal) > 0)
          return true;
      }
  return false;
}

}  // namespace nami::bem::detail
