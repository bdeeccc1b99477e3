// Panel geometry, mesh hydrostatics by the divergence theorem and mesh checks (include/nami/bem/mesh.hpp).
#include "nami/bem/mesh.hpp"

#include "detail/format.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include "detail/panel_quadrature.hpp"
#include "detail/vertex_key.hpp"
#include "nami/core/error.hpp"

namespace nami::bem {

namespace {

bool same_point(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() <= 1e-12 * (1.0 + a.norm()); }

}  // namespace

Panel Panel::from_vertices(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                           const Eigen::Vector3d& d) {
  const std::array<Eigen::Vector3d, 4> v{a, b, c, d};
  std::vector<Eigen::Vector3d> distinct;
  for (int k = 0; k < 4; ++k) {
    if (!distinct.empty() && same_point(distinct.back(), v[k])) continue;
    distinct.push_back(v[k]);
  }
  if (distinct.size() > 1 && same_point(distinct.front(), distinct.back())) distinct.pop_back();
  Panel p;
  if (distinct.size() == 4) {
    p.vertices = v;
    p.vertex_count = 4;
  } else {
    // Fewer than 3 distinct vertices is a degenerate panel that check_mesh reports; keep its points.
    while (distinct.size() < 3) distinct.push_back(distinct.empty() ? a : distinct.back());
    p = triangle(distinct[0], distinct[1], distinct[2]);
  }
  return p;
}

Panel Panel::triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  Panel p;
  p.vertices = {a, b, c, c};
  p.vertex_count = 3;
  return p;
}

PanelGeometry panel_geometry(const Panel& panel) {
  PanelGeometry g;
  const auto& v = panel.vertices;
  Eigen::Vector3d n;
  if (panel.vertex_count == 3) {
    n = (v[1] - v[0]).cross(v[2] - v[0]);
    g.centroid = (v[0] + v[1] + v[2]) / 3.0;
  } else {
    n = (v[2] - v[0]).cross(v[3] - v[1]);
    // Area centroid of the two triangles (0,1,2) and (0,2,3).
    const double a1 = 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).norm();
    const double a2 = 0.5 * (v[2] - v[0]).cross(v[3] - v[0]).norm();
    const Eigen::Vector3d c1 = (v[0] + v[1] + v[2]) / 3.0, c2 = (v[0] + v[2] + v[3]) / 3.0;
    g.centroid = a1 + a2 > 0 ? Eigen::Vector3d((a1 * c1 + a2 * c2) / (a1 + a2)) : Eigen::Vector3d(0.25 * (v[0] + v[1] + v[2] + v[3]));
  }
  const double norm = n.norm();
  g.area = 0.5 * norm;  // projected area on the mean plane
  g.normal = norm > 0 ? Eigen::Vector3d(n / norm) : Eigen::Vector3d::Zero();
  for (int k = 0; k < panel.vertex_count; ++k) g.radius = std::max(g.radius, (v[k] - g.centroid).norm());
  return g;
}

std::vector<PanelGeometry> Mesh::geometry() const {
  std::vector<PanelGeometry> out;
  out.reserve(panels.size());
  for (const auto& p : panels) out.push_back(panel_geometry(p));
  return out;
}

MeshHydrostatics Mesh::hydrostatics() const {
  MeshHydrostatics h;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& panel : panels) {
    const auto g = panel_geometry(panel);
    h.wetted_area += g.area;
    const double nz = g.normal.z();
    for (const auto& q : detail::gauss_points(panel, g, 2)) {
      const Eigen::Vector3d& x = q.point;
      const double w = q.weight;
      h.volume += x.z() * nz * w;                       // div (0,0,z) = 1
      moment += Eigen::Vector3d(x.x() * x.z(), x.y() * x.z(), 0.5 * x.z() * x.z()) * nz * w;
      h.waterplane_area -= nz * w;                      // the waterplane closes S with n_z = +1
      h.waterplane_x -= x.x() * nz * w;
      h.waterplane_y -= x.y() * nz * w;
      h.waterplane_xx -= x.x() * x.x() * nz * w;
      h.waterplane_yy -= x.y() * x.y() * nz * w;
      h.waterplane_xy -= x.x() * x.y() * nz * w;
    }
  }
  if (h.volume != 0.0) h.buoyancy_centre = moment / h.volume;
  return h;
}

bool Mesh::pierces_free_surface(double tolerance) const {
  for (const auto& p : panels)
    for (int k = 0; k < p.vertex_count; ++k) {
      const auto& a = p.vertices[k];
      const auto& b = p.vertices[(k + 1) % p.vertex_count];
      if (std::abs(a.z()) <= tolerance && std::abs(b.z()) <= tolerance) return true;
    }
  return false;
}

double Mesh::max_panel_radius() const {
  double r = 0.0;
  for (const auto& p : panels) r = std::max(r, panel_geometry(p).radius);
  return r;
}

namespace {

std::string where(std::size_t index, const std::string& name) {
  return detail::format("mesh{} panel {}", name.empty() ? "" : " '" + name + "'", index + 1);
}

using detail::vertex_key;

}  // namespace

void check_mesh(const Mesh& mesh, double tolerance, double area_tolerance) {
  if (mesh.panels.empty()) throw InvalidArgument("mesh" + (mesh.name.empty() ? "" : " '" + mesh.name + "'") + " has no panels");
  const auto geometry = mesh.geometry();
  double mean_area = 0.0;
  for (std::size_t i = 0; i < mesh.panels.size(); ++i) {
    for (int k = 0; k < 4; ++k)
      if (!mesh.panels[i].vertices[k].allFinite())
        throw InvalidArgument(detail::format("{}: vertex {} [m] must be finite, got ({}, {}, {})", where(i, mesh.name), k + 1,
                                          mesh.panels[i].vertices[k].x(), mesh.panels[i].vertices[k].y(),
                                          mesh.panels[i].vertices[k].z()));
    mean_area += geometry[i].area;
  }
  mean_area /= static_cast<double>(mesh.panels.size());
  for (std::size_t i = 0; i < mesh.panels.size(); ++i) {
    if (!(geometry[i].area > area_tolerance * mean_area))
      throw InvalidArgument(detail::format("{}: degenerate, area [m^2] must be > {:g} (mean panel area times {:g}), got {:g}",
                                        where(i, mesh.name), area_tolerance * mean_area, area_tolerance, geometry[i].area));
    for (int k = 0; k < mesh.panels[i].vertex_count; ++k)
      if (mesh.panels[i].vertices[k].z() > tolerance)
        throw InvalidArgument(detail::format("{}: vertex {} lies above the free surface, z [m] must be <= 0, got {:g}",
                                          where(i, mesh.name), k + 1, mesh.panels[i].vertices[k].z()));
  }
  // Duplicated panels: the same centroid (to a fraction of the panel size) and the same area.
  std::map<detail::VertexKey, std::size_t> seen;
  const double length = std::sqrt(mean_area);
  for (std::size_t i = 0; i < mesh.panels.size(); ++i) {
    const auto [it, inserted] = seen.emplace(vertex_key(geometry[i].centroid, 1e-6 * length), i);
    if (!inserted && std::abs(geometry[it->second].area - geometry[i].area) <= 1e-6 * geometry[i].area)
      throw InvalidArgument(detail::format("{}: duplicates panel {} (same centroid and area)", where(i, mesh.name), it->second + 1));
  }
  // Normals: the enclosed volume must be positive.
  if (!(mesh.hydrostatics().volume > 0))
    throw InvalidArgument(detail::format("mesh{}: normals point into the body (enclosed volume [m^3] must be > 0, got {:g}); "
                                      "list vertices counter-clockwise seen from the fluid",
                                      mesh.name.empty() ? "" : " '" + mesh.name + "'", mesh.hydrostatics().volume));
  // A panel whose edges run the same way as its neighbours' (a shared edge is traversed in opposite
  // directions by two consistently oriented panels) has its normal flipped; name the one with most such edges.
  const double vertex_tolerance = detail::vertex_tolerance(mean_area);
  using Key = detail::VertexKey;
  std::map<std::pair<Key, Key>, std::size_t> directed;
  std::vector<int> conflicts(mesh.panels.size(), 0);
  for (std::size_t i = 0; i < mesh.panels.size(); ++i) {
    const auto& p = mesh.panels[i];
    for (int k = 0; k < p.vertex_count; ++k) {
      const auto edge = std::make_pair(vertex_key(p.vertices[k], vertex_tolerance), vertex_key(p.vertices[(k + 1) % p.vertex_count], vertex_tolerance));
      const auto [it, inserted] = directed.emplace(edge, i);
      if (!inserted) {
        ++conflicts[i];
        ++conflicts[it->second];
      }
    }
  }
  const auto worst = std::max_element(conflicts.begin(), conflicts.end());
  if (*worst > 0)
    throw InvalidArgument(detail::format("{}: its normal points into the body (its edges run the same way as its neighbours'); "
                                         "list its vertices counter-clockwise seen from the fluid",
                                         where(static_cast<std::size_t>(worst - conflicts.begin()), mesh.name)));
  // Waterline: oriented edges on z = 0 must form closed loops (every waterline vertex has as many
  // edges leaving as arriving).
  std::map<Key, std::pair<int, std::size_t>> balance;
  for (std::size_t i = 0; i < mesh.panels.size(); ++i) {
    const auto& p = mesh.panels[i];
    for (int k = 0; k < p.vertex_count; ++k) {
      const auto& a = p.vertices[k];
      const auto& b = p.vertices[(k + 1) % p.vertex_count];
      if (std::abs(a.z()) > tolerance || std::abs(b.z()) > tolerance) continue;
      auto& from = balance[vertex_key(a, vertex_tolerance)];
      from.first += 1;
      from.second = i;
      auto& to = balance[vertex_key(b, vertex_tolerance)];
      to.first -= 1;
      to.second = i;
    }
  }
  for (const auto& [k, b] : balance)
    if (b.first != 0)
      throw InvalidArgument(detail::format("{}: the waterline is not closed at its vertex ({:g}, {:g}, 0) [m] (a waterline edge "
                                        "without a neighbour)",
                                        where(b.second, mesh.name), static_cast<double>(std::get<0>(k)) * vertex_tolerance,
                                        static_cast<double>(std::get<1>(k)) * vertex_tolerance));
}

Mesh flipped_normals(const Mesh& mesh) {
  Mesh out = mesh;
  for (auto& p : out.panels) {
    const auto v = p.vertices;
    p = p.vertex_count == 3 ? Panel::triangle(v[0], v[2], v[1]) : Panel::from_vertices(v[0], v[3], v[2], v[1]);
  }
  return out;
}

Mesh mirrored(const Mesh& mesh, bool mirror_x) {
  Mesh out = mesh;
  auto reflect = [&](Eigen::Vector3d x) {
    (mirror_x ? x.x() : x.y()) *= -1.0;
    return x;
  };
  for (auto* list : {&out.panels, &out.lid_panels})
    for (auto& p : *list) {
      const auto v = p.vertices;
      p = p.vertex_count == 3 ? Panel::triangle(reflect(v[0]), reflect(v[2]), reflect(v[1]))
                              : Panel::from_vertices(reflect(v[0]), reflect(v[3]), reflect(v[2]), reflect(v[1]));
    }
  return out;
}

}  // namespace nami::bem
