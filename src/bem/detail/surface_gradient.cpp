#include "surface_gradient.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>

#include "vertex_key.hpp"
#include "nami/core/constants.hpp"

namespace nami::bem::detail {

SurfaceGradients surface_gradients(const std::vector<Panel>& hull) {
  SurfaceGradients out{std::vector<SurfaceGradient>(hull.size()), false};
  if (hull.empty()) return out;
  std::vector<PanelGeometry> geometry;
  geometry.reserve(hull.size());
  double mean_area = 0.0;
  for (const auto& p : hull) {
    geometry.push_back(panel_geometry(p));
    mean_area += geometry.back().area;
  }
  mean_area /= static_cast<double>(hull.size());
  const double tolerance = vertex_tolerance(mean_area);
  std::map<VertexKey, std::vector<std::size_t>> at_vertex;
  for (std::size_t i = 0; i < hull.size(); ++i)
    for (int k = 0; k < hull[i].vertex_count; ++k) at_vertex[vertex_key(hull[i].vertices[static_cast<std::size_t>(k)], tolerance)].push_back(i);

  const double same_part = std::cos(pi / 4.0);
  std::vector<std::size_t> neighbours;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector3d& n = geometry[i].normal;
    neighbours.clear();
    bool at_edge = false;
    for (int k = 0; k < hull[i].vertex_count; ++k)
      for (std::size_t j : at_vertex[vertex_key(hull[i].vertices[static_cast<std::size_t>(k)], tolerance)]) {
        if (j == i) continue;
        if (geometry[j].normal.dot(n) > same_part)
          neighbours.push_back(j);
        else
          at_edge = true;
      }
    out.sharp_edges = out.sharp_edges || at_edge;
    if (at_edge) continue;
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    if (neighbours.size() < 2) continue;
    // A tangent basis (t1, t2) and the weighted normal matrix M = sum w a a^T of the offsets a = (d . t1, d . t2).
    const Eigen::Vector3d t1 = (std::abs(n.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX()).cross(n).normalized();
    const Eigen::Vector3d t2 = n.cross(t1);
    Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
    std::vector<Eigen::Vector2d> offsets;
    std::vector<double> weights, along_normal;
    for (std::size_t j : neighbours) {
      const Eigen::Vector3d d = geometry[j].centroid - geometry[i].centroid;
      const Eigen::Vector2d a(d.dot(t1), d.dot(t2));
      const double w = 1.0 / d.squaredNorm();
      M += w * a * a.transpose();
      offsets.push_back(a);
      weights.push_back(w);
      along_normal.push_back(d.dot(n));
    }
    const Eigen::Vector2d eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(M, Eigen::EigenvaluesOnly).eigenvalues();
    if (!(eigenvalues(0) > 1e-3 * eigenvalues(1))) continue;
    const Eigen::Matrix2d inverse = M.inverse();
    auto& stencil = out.panels[i];
    for (std::size_t m = 0; m < neighbours.size(); ++m) {
      const Eigen::Vector2d c = weights[m] * (inverse * offsets[m]);
      const Eigen::Vector3d w = c(0) * t1 + c(1) * t2;
      stencil.terms.emplace_back(neighbours[m], w);
      stencil.normal_part += w * along_normal[m];  // f_j - f_i - (df/dn) (d . n) is the tangential difference
    }
  }
  return out;
}

}  // namespace nami::bem::detail
