#include "self_term.hpp"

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

}  // namespace nami::bem::detail
