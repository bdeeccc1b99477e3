// Meshes of boxes and vertical cylinders at a draft, of spheres and hemispheres, and lids
// (include/nami/bem/body_mesh.hpp).
#include "nami/bem/body_mesh.hpp"

#include "detail/format.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "nami/core/check.hpp"
#include "nami/core/error.hpp"
#include "nami/core/constants.hpp"

namespace nami::bem {

namespace {

using Vec = Eigen::Vector3d;

int divisions(double length, double panel_size) { return std::max(1, static_cast<int>(std::ceil(length / panel_size - 1e-9))); }

// Nodes from a to b in `count` equal steps.
std::vector<double> nodes(double a, double b, int count) {
  std::vector<double> out(count + 1);
  for (int i = 0; i <= count; ++i) out[i] = a + (b - a) * i / count;
  out.back() = b;
  return out;
}

// A flat grid of panels on the parallelogram p0 + s eu + t ew at the nodes s, t in [0, 1]; normals along eu x ew.
void add_grid(std::vector<Panel>& out, const Vec& p0, const Vec& eu, const Vec& ew, const std::vector<double>& s,
              const std::vector<double>& t) {
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    for (std::size_t j = 0; j + 1 < t.size(); ++j)
      out.push_back(Panel::from_vertices(p0 + s[i] * eu + t[j] * ew, p0 + s[i + 1] * eu + t[j] * ew,
                                         p0 + s[i + 1] * eu + t[j + 1] * ew, p0 + s[i] * eu + t[j + 1] * ew));
}

// A footprint touching a horizontal face: a rectangle (dropped cells) or a circle (a ring of panels
// between the circle and a square frame around it).
struct Footprint {
  bool circle = false;
  double x = 0, y = 0;
  double half_x = 0, half_y = 0;  ///< rectangle half sides, or the circle's frame half side
  double radius = 0;
  std::size_t cylinder = 0;       ///< index of the cylinder of a circle
};

struct CircleNodes {
  std::size_t cylinder;
  std::vector<double> angles;  ///< counter-clockwise from +x [rad], increasing, in [angle0, angle0 + 2 pi)
};

// A horizontal rectangle [xa, xb] x [ya, yb] at height z with normal +z (up) or -z, footprints removed.
// `plane_x` (`plane_y`): the body is symmetric about x = 0 (y = 0), and a face across the plane gets a node line on
// it (body_mesh::mirror_planes). Segments ending on the face's edges (outside circles' frames) are graded toward them
// by `grading` (graded_nodes); a node line on a plane is not an edge, so the segments beside it are graded outward only.
void add_horizontal_face(std::vector<Panel>& out, std::vector<CircleNodes>& circles, double xa, double xb, double ya,
                         double yb, double z, bool up, std::vector<Footprint> footprints, double h, double grading,
                         bool plane_x, bool plane_y) {
  std::vector<double> bx{xa, xb}, by{ya, yb};
  if (plane_x && xa < 0 && xb > 0) bx.push_back(0.0);
  if (plane_y && ya < 0 && yb > 0) by.push_back(0.0);
  for (auto& f : footprints) {
    if (f.circle) {
      // The frame: as large as 1.2 R, within the face and half way to the other footprints.
      double s = std::min({1.2 * f.radius, f.x - xa, xb - f.x, f.y - ya, yb - f.y});
      for (const auto& g : footprints) {
        if (&g == &f) continue;
        const double chebyshev = std::max(std::abs(g.x - f.x), std::abs(g.y - f.y));
        s = std::min(s, g.circle ? 0.5 * chebyshev : chebyshev - std::max(g.half_x, g.half_y));
      }
      if (!(s >= f.radius * (1 - 1e-12)))
        throw InvalidArgument(detail::format("cylinder {} standing on (or hanging from) a box face must lie inside the face and "
                                          "clear of other footprints: radius [m] {:g} at ({:g}, {:g}) leaves a frame of {:g}",
                                          f.cylinder + 1, f.radius, f.x, f.y, s));
      f.half_x = f.half_y = std::max(s, f.radius);
    }
    for (double e : {f.x - f.half_x, f.x + f.half_x})
      if (e > xa && e < xb) bx.push_back(e);
    for (double e : {f.y - f.half_y, f.y + f.half_y})
      if (e > ya && e < yb) by.push_back(e);
  }
  // A segment inside a circle's frame keeps equal steps (the column's nodes around its circle come from them).
  auto in_frame = [&](double lo, double hi, bool along_x) {
    const double middle = 0.5 * (lo + hi);
    return std::any_of(footprints.begin(), footprints.end(), [&](const Footprint& f) {
      return f.circle && (along_x ? std::abs(middle - f.x) < f.half_x : std::abs(middle - f.y) < f.half_y);
    });
  };
  auto refine = [&](std::vector<double> b, bool along_x) {
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end(), [](double p, double q) { return std::abs(p - q) < 1e-9 * (1 + std::abs(p)); }), b.end());
    std::vector<double> all{b.front()};
    for (std::size_t i = 0; i + 1 < b.size(); ++i) {
      const bool framed = in_frame(b[i], b[i + 1], along_x), first = i == 0 && !framed, last = i + 2 == b.size() && !framed;
      const int count = divisions(b[i + 1] - b[i], h);
      const auto n = first || last ? graded_nodes(b[i], b[i + 1], count, grading,
                                                  first && last ? GradedEnds::both : first ? GradedEnds::start : GradedEnds::end)
                                   : nodes(b[i], b[i + 1], count);
      all.insert(all.end(), n.begin() + 1, n.end());
    }
    return all;
  };
  const auto X = refine(bx, true), Y = refine(by, false);
  auto inside = [](const Footprint& f, double x, double y) { return std::abs(x - f.x) < f.half_x && std::abs(y - f.y) < f.half_y; };
  auto quad = [&](const Vec& a, const Vec& b, const Vec& c, const Vec& d) {
    out.push_back(up ? Panel::from_vertices(a, b, c, d) : Panel::from_vertices(a, d, c, b));
  };
  for (std::size_t i = 0; i + 1 < X.size(); ++i)
    for (std::size_t j = 0; j + 1 < Y.size(); ++j) {
      const double xc = 0.5 * (X[i] + X[i + 1]), yc = 0.5 * (Y[j] + Y[j + 1]);
      if (std::any_of(footprints.begin(), footprints.end(), [&](const Footprint& f) { return inside(f, xc, yc); })) continue;
      quad({X[i], Y[j], z}, {X[i + 1], Y[j], z}, {X[i + 1], Y[j + 1], z}, {X[i], Y[j + 1], z});
    }
  for (const auto& f : footprints) {
    if (!f.circle) continue;
    // The frame's nodes counter-clockwise seen from above, starting at its lower-left corner.
    std::vector<Vec> frame;
    auto between = [](const std::vector<double>& g, double a, double b) {
      std::vector<double> r;
      for (double v : g)
        if (v >= a - 1e-9 * (1 + std::abs(a)) && v <= b + 1e-9 * (1 + std::abs(b))) r.push_back(v);
      return r;
    };
    const auto fx = between(X, f.x - f.half_x, f.x + f.half_x), fy = between(Y, f.y - f.half_y, f.y + f.half_y);
    for (std::size_t k = 0; k + 1 < fx.size(); ++k) frame.push_back({fx[k], fy.front(), z});
    for (std::size_t k = 0; k + 1 < fy.size(); ++k) frame.push_back({fx.back(), fy[k], z});
    for (std::size_t k = fx.size() - 1; k > 0; --k) frame.push_back({fx[k], fy.back(), z});
    for (std::size_t k = fy.size() - 1; k > 0; --k) frame.push_back({fx.front(), fy[k], z});
    const Vec centre{f.x, f.y, z};
    CircleNodes c{f.cylinder, {}};
    std::vector<Vec> ring;
    for (const auto& p : frame) {
      const Vec d = p - centre;
      ring.push_back(centre + f.radius * d / d.norm());
      c.angles.push_back(std::atan2(d.y(), d.x()));
    }
    for (std::size_t k = 0; k < frame.size(); ++k) {
      const std::size_t l = (k + 1) % frame.size();
      quad(ring[k], frame[k], frame[l], ring[l]);
    }
    // Increasing angles for the column's side.
    for (std::size_t k = 1; k < c.angles.size(); ++k)
      while (c.angles[k] <= c.angles[k - 1]) c.angles[k] += 2 * pi;
    circles.push_back(std::move(c));
  }
}

// The side of a vertical cylinder between z0 and z1, nodes at `angles` (counter-clockwise, one turn).
// The panels are graded toward both ends (the bottom edge or a junction, and the waterline) by `grading`.
void add_cylinder_side(std::vector<Panel>& out, double x, double y, double radius, double z0, double z1,
                       const std::vector<double>& angles, int count, double grading) {
  const auto Z = graded_nodes(z0, z1, count, grading);
  const std::size_t n = angles.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double a = angles[k], b = angles[(k + 1) % n];
    const Vec pa{x + radius * std::cos(a), y + radius * std::sin(a), 0}, pb{x + radius * std::cos(b), y + radius * std::sin(b), 0};
    for (std::size_t j = 0; j + 1 < Z.size(); ++j) {
      const Vec dz0{0, 0, Z[j]}, dz1{0, 0, Z[j + 1]};
      out.push_back(Panel::from_vertices(pa + dz0, pb + dz0, pb + dz1, pa + dz1));
    }
  }
}

// A horizontal disk at z, normal +z (up) or -z, `rings` rings graded toward the rim by `grading`.
void add_disk(std::vector<Panel>& out, double x, double y, double radius, double z, bool up, const std::vector<double>& angles,
              int rings, double grading) {
  const auto R = graded_nodes(0.0, radius, rings, grading, GradedEnds::end);
  const std::size_t n = angles.size();
  auto point = [&](double r, double a) { return Vec{x + r * std::cos(a), y + r * std::sin(a), z}; };
  for (std::size_t i = 0; i + 1 < R.size(); ++i)
    for (std::size_t k = 0; k < n; ++k) {
      const double a = angles[k], b = angles[(k + 1) % n];
      const Vec p0 = point(R[i], a), p1 = point(R[i], b), p2 = point(R[i + 1], b), p3 = point(R[i + 1], a);
      out.push_back(up ? Panel::from_vertices(p0, p3, p2, p1) : Panel::from_vertices(p0, p1, p2, p3));
    }
}

// 2 pi k / count, the second half written as -2 pi (count - k) / count so that the nodes are mirrored in y = 0
// exactly (cos and sin are even and odd in floating point too).
std::vector<double> uniform_angles(int count) {
  std::vector<double> a(count);
  for (int k = 0; k < count; ++k) a[k] = 2 * k <= count ? 2 * pi * k / count : -2 * pi * (count - k) / count;
  return a;
}

int circle_panels(double radius, const MeshOptions& o) {
  const int n = std::max(o.min_circle_panels, static_cast<int>(std::ceil(2 * pi * radius / o.panel_size)));
  return 4 * ((n + 3) / 4);
}

bool touches(double a, double b) { return std::abs(a - b) <= 1e-9 * (1 + std::abs(a) + std::abs(b)); }

// Is (x, y, z) on or inside primitive p (box or cylinder) with a small tolerance?
bool on_or_inside_box(const hydro::Box& b, const Vec& p, double tol) {
  return std::abs(p.x() - b.x) <= 0.5 * b.length + tol && std::abs(p.y() - b.y) <= 0.5 * b.width + tol &&
         p.z() >= b.z_bottom - tol && p.z() <= b.z_bottom + b.height + tol;
}
bool on_or_inside_cylinder(const hydro::VerticalCylinder& c, const Vec& p, double tol) {
  return std::hypot(p.x() - c.x, p.y() - c.y) <= 0.5 * c.diameter + tol && p.z() >= c.z_bottom - tol &&
         p.z() <= c.z_bottom + c.height + tol;
}

}  // namespace

std::vector<double> graded_nodes(double a, double b, int count, double grading, GradedEnds ends) {
  check::finite(a, "graded nodes start", "m");
  check::finite(b, "graded nodes end", "m");
  check::integer_in_range(count, 1, 1000000, "graded nodes count");
  check::in_range(grading, 0.0, 1.0, "edge_grading", "-");
  // The clustered fraction c(s) of the interval at s = i / count (declared in body_mesh.hpp).
  auto fraction = [&](double s) {
    switch (ends) {
      case GradedEnds::both: return (1 - grading) * s + grading * 0.5 * (1 - std::cos(pi * s));
      case GradedEnds::end: return (1 - grading) * s + grading * std::sin(0.5 * pi * s);
      case GradedEnds::start: break;
    }
    return (1 - grading) * s + grading * (1 - std::cos(0.5 * pi * s));
  };
  std::vector<double> out(count + 1);
  if (ends == GradedEnds::both) {
    // Mirrored about the midpoint exactly: x_{count - i} = a + b - x_i, the middle node (even count) on it.
    const double middle = 0.5 * (a + b), half = 0.5 * (b - a);
    for (int i = 0; 2 * i <= count; ++i) {
      const double offset = half * (1 - 2 * fraction(double(i) / count));
      out[i] = middle - offset;
      out[count - i] = middle + offset;
    }
    if (count % 2 == 0) out[count / 2] = middle;
  } else {
    for (int i = 0; i <= count; ++i) out[i] = a + (b - a) * fraction(double(i) / count);
  }
  out.front() = a;
  out.back() = b;
  return out;
}

namespace body_mesh {

// The planes x = 0 and y = 0 about which the body's description is symmetric: every box and cylinder has one of
// the same size at its mirrored position (itself, when centred on the plane). The mesh must then be symmetric
// too, panel by panel (symmetry.hpp: no panel straddling the plane, its own image), at every panel size: an odd
// count of cells across a face or side centred on the plane would put one panel on it, so faces and sides that
// cross a plane get a node line on it (issue 10: at 7.5 m the pontoon's 260 m took 35 cells and the x = 0
// plane was lost; at 5.3 m its 130 m took 25 and the y = 0 plane).
struct MirrorPlanes {
  bool x = false, y = false;
};

MirrorPlanes mirror_planes(const hydro::Body& body) {
  auto mirrored = [&](double sx, double sy) {
    const bool boxes = std::all_of(body.boxes.begin(), body.boxes.end(), [&](const hydro::Box& b) {
      return std::any_of(body.boxes.begin(), body.boxes.end(), [&](const hydro::Box& o) {
        return touches(o.x, sx * b.x) && touches(o.y, sy * b.y) && touches(o.z_bottom, b.z_bottom) && touches(o.length, b.length) &&
               touches(o.width, b.width) && touches(o.height, b.height);
      });
    });
    return boxes && std::all_of(body.cylinders.begin(), body.cylinders.end(), [&](const hydro::VerticalCylinder& c) {
             return std::any_of(body.cylinders.begin(), body.cylinders.end(), [&](const hydro::VerticalCylinder& o) {
               return touches(o.x, sx * c.x) && touches(o.y, sy * c.y) && touches(o.z_bottom, c.z_bottom) &&
                      touches(o.diameter, c.diameter) && touches(o.height, c.height);
             });
           });
  };
  return {mirrored(-1, 1), mirrored(1, -1)};
}

// The vertical side of a box above its bottom edge a -> b (along x or y, at z0) up to z1, normals along
// (b - a) x z, graded toward its edges by `grading`; cut in two at x = 0 (y = 0) when that is a mirror plane and the
// edge crosses it, each half then graded toward its outer end only (the cut is not an edge).
void add_box_side(std::vector<Panel>& out, const Vec& a, const Vec& b, double z1, double h, MirrorPlanes planes,
                  double grading) {
  const Vec up{0, 0, z1 - a.z()};
  const auto sz = graded_nodes(0.0, 1.0, divisions(up.z(), h), grading);
  const bool across_x = planes.x && a.x() * b.x() < 0, across_y = planes.y && a.y() * b.y() < 0;
  if (!across_x && !across_y) {
    add_grid(out, a, b - a, up, graded_nodes(0.0, 1.0, divisions((b - a).norm(), h), grading), sz);
    return;
  }
  Vec cut = a;  // the edge is along x or y, so the crossing is a with that coordinate 0
  (across_x ? cut.x() : cut.y()) = 0.0;
  add_grid(out, a, cut - a, up, graded_nodes(0.0, 1.0, divisions((cut - a).norm(), h), grading, GradedEnds::start), sz);
  add_grid(out, cut, b - cut, up, graded_nodes(0.0, 1.0, divisions((b - cut).norm(), h), grading, GradedEnds::end), sz);
}

}  // namespace body_mesh

Mesh mesh_body(const hydro::Body& body, double draft, const MeshOptions& options) {
  check::positive(options.panel_size, "panel_size", "m");
  check::integer_in_range(options.min_circle_panels, 8, 100000, "min_circle_panels");
  check::in_range(options.edge_grading, 0.0, 1.0, "edge_grading", "-");
  body.validate();
  check::finite(draft, "draft", "m");
  if (!(draft > body.lowest_point()))
    check::fail("draft", "m", detail::format("> the body's lowest point {:g}", body.lowest_point()), draft);
  using namespace body_mesh;
  const double h = options.panel_size, grading = options.edge_grading;
  const MirrorPlanes planes = mirror_planes(body);
  Mesh mesh;
  mesh.name = "body";
  auto& out = mesh.panels;
  const double tol = 1e-6 * (1 + std::abs(draft));
  std::vector<std::optional<std::vector<double>>> cylinder_angles(body.cylinders.size());

  // Footprints touching a horizontal plane z_face from above (standing on it) or below (hanging).
  auto footprints_at = [&](double z_face, bool from_above, std::size_t self_box) {
    std::vector<Footprint> f;
    for (std::size_t j = 0; j < body.boxes.size(); ++j) {
      if (j == self_box) continue;
      const auto& b = body.boxes[j];
      if (touches(from_above ? b.z_bottom : b.z_bottom + b.height, z_face))
        f.push_back({false, b.x, b.y, 0.5 * b.length, 0.5 * b.width, 0.0, 0});
    }
    for (std::size_t j = 0; j < body.cylinders.size(); ++j) {
      const auto& c = body.cylinders[j];
      if (touches(from_above ? c.z_bottom : c.z_bottom + c.height, z_face))
        f.push_back({true, c.x, c.y, 0, 0, 0.5 * c.diameter, j});
    }
    return f;
  };

  for (std::size_t i = 0; i < body.boxes.size(); ++i) {
    const auto& b = body.boxes[i];
    const double top = b.z_bottom + b.height;
    if (b.z_bottom >= draft) continue;
    const double z0 = b.z_bottom - draft, z1 = std::min(top, draft) - draft;
    const double xa = b.x - 0.5 * b.length, xb = b.x + 0.5 * b.length, ya = b.y - 0.5 * b.width, yb = b.y + 0.5 * b.width;
    std::vector<CircleNodes> circles;
    add_horizontal_face(out, circles, xa, xb, ya, yb, z0, false, footprints_at(b.z_bottom, false, i), h, grading, planes.x,
                        planes.y);
    if (top < draft)
      add_horizontal_face(out, circles, xa, xb, ya, yb, z1, true, footprints_at(top, true, i), h, grading, planes.x, planes.y);
    for (auto& c : circles) cylinder_angles[c.cylinder] = std::move(c.angles);
    std::vector<Panel> sides;
    add_box_side(sides, {xb, ya, z0}, {xb, yb, z0}, z1, h, planes, grading);
    add_box_side(sides, {xa, yb, z0}, {xa, ya, z0}, z1, h, planes, grading);
    add_box_side(sides, {xb, yb, z0}, {xa, yb, z0}, z1, h, planes, grading);
    add_box_side(sides, {xa, ya, z0}, {xb, ya, z0}, z1, h, planes, grading);
    // Side panels against another primitive's face are not wetted.
    for (const auto& p : sides) {
      Vec c = panel_geometry(p).centroid;
      c.z() += draft;
      bool covered = false;
      for (std::size_t j = 0; j < body.boxes.size() && !covered; ++j) covered = j != i && on_or_inside_box(body.boxes[j], c, tol);
      for (const auto& cyl : body.cylinders) covered = covered || on_or_inside_cylinder(cyl, c, tol);
      if (!covered) out.push_back(p);
    }
  }
  for (std::size_t i = 0; i < body.cylinders.size(); ++i) {
    const auto& c = body.cylinders[i];
    const double top = c.z_bottom + c.height, radius = 0.5 * c.diameter;
    if (c.z_bottom >= draft) continue;
    const double z0 = c.z_bottom - draft, z1 = std::min(top, draft) - draft;
    const bool standing = cylinder_angles[i].has_value();
    const auto angles = standing ? *cylinder_angles[i] : uniform_angles(circle_panels(radius, options));
    add_cylinder_side(out, c.x, c.y, radius, z0, z1, angles, divisions(z1 - z0, h), grading);
    const int rings = divisions(radius, h);
    // A face of the cylinder touching another primitive is not wetted; only whole cover is supported.
    auto covered_face = [&](double z_face, bool from_above) {
      bool any = false;
      for (const auto& b : body.boxes)
        if (touches(from_above ? b.z_bottom : b.z_bottom + b.height, z_face)) {
          if (std::abs(c.x - b.x) + radius <= 0.5 * b.length + tol && std::abs(c.y - b.y) + radius <= 0.5 * b.width + tol)
            return true;
          any = true;
        }
      for (std::size_t j = 0; j < body.cylinders.size(); ++j) {
        const auto& o = body.cylinders[j];
        if (j == i || !touches(from_above ? o.z_bottom : o.z_bottom + o.height, z_face)) continue;
        if (std::hypot(o.x - c.x, o.y - c.y) + radius <= 0.5 * o.diameter + tol) return true;
        any = true;
      }
      if (any)
        throw InvalidArgument(detail::format("cylinder {} ('{}'): a face partly covered by another primitive is not supported "
                                          "by the mesher (cover it whole or not at all)",
                                          i + 1, c.name));
      return false;
    };
    if (!standing && !covered_face(c.z_bottom, false)) add_disk(out, c.x, c.y, radius, z0, false, angles, rings, grading);
    if (top < draft && !covered_face(top, true)) add_disk(out, c.x, c.y, radius, z1, true, angles, rings, grading);
  }
  if (out.empty()) throw InvalidArgument(detail::format("draft [m] {:g} leaves no wetted surface", draft));
  return mesh;
}

std::vector<Panel> lid_panels(const Mesh& mesh, double panel_size, double z) {
  check::positive(panel_size, "lid panel_size", "m");
  check::finite(z, "lid z", "m");
  if (z > 0) check::fail("lid z", "m", "<= 0", z);
  struct Edge {
    double x0, y0, x1, y1;
  };
  std::vector<Edge> edges;
  const double tol = 1e-6 * (1 + mesh.max_panel_radius());
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (const auto& p : mesh.panels)
    for (int k = 0; k < p.vertex_count; ++k) {
      const auto& a = p.vertices[k];
      const auto& b = p.vertices[(k + 1) % p.vertex_count];
      if (std::abs(a.z()) > tol || std::abs(b.z()) > tol) continue;
      edges.push_back({a.x(), a.y(), b.x(), b.y()});
      xmin = std::min({xmin, a.x(), b.x()});
      xmax = std::max({xmax, a.x(), b.x()});
      ymin = std::min({ymin, a.y(), b.y()});
      ymax = std::max({ymax, a.y(), b.y()});
    }
  std::vector<Panel> lid;
  if (edges.empty()) return lid;
  // Even-odd rule: a point is inside when a ray to +x crosses the waterline an odd number of times.
  auto inside = [&](double x, double y) {
    bool in = false;
    for (const auto& e : edges)
      if ((e.y0 > y) != (e.y1 > y) && x < e.x0 + (y - e.y0) * (e.x1 - e.x0) / (e.y1 - e.y0)) in = !in;
    return in;
  };
  // A waterline symmetric about x = 0 (y = 0) gets a grid with the same symmetry, exactly: an even number of
  // cells and mirrored nodes, so that the solver can use the plane (symmetry.hpp).
  auto grid = [&](double lo, double hi) {
    int count = divisions(hi - lo, panel_size);
    const bool symmetric = std::abs(lo + hi) <= tol;
    if (!symmetric) return nodes(lo, hi, count);
    count += count % 2;
    auto out = nodes(-0.5 * (hi - lo), 0.5 * (hi - lo), count);
    for (int i = 0; i < count / 2; ++i) out[count - i] = -out[i];
    out[count / 2] = 0.0;
    return out;
  };
  const auto X = grid(xmin, xmax), Y = grid(ymin, ymax);
  const int nx = static_cast<int>(X.size()) - 1, ny = static_cast<int>(Y.size()) - 1;
  const double shrink = 1e-6 * panel_size;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double x0 = X[i] + shrink, x1 = X[i + 1] - shrink, y0 = Y[j] + shrink, y1 = Y[j + 1] - shrink;
      if (inside(x0, y0) && inside(x1, y0) && inside(x1, y1) && inside(x0, y1) && inside(0.5 * (x0 + x1), 0.5 * (y0 + y1)))
        lid.push_back(Panel::from_vertices({X[i], Y[j], z}, {X[i + 1], Y[j], z}, {X[i + 1], Y[j + 1], z}, {X[i], Y[j + 1], z}));
    }
  return lid;
}

namespace {

// Panels of the sphere's surface between polar angles theta0 and theta1 measured from the bottom pole.
Mesh sphere_band(double radius, const Vec& centre, double theta0, double theta1, int n_theta, int n_phi) {
  Mesh mesh;
  const auto phi = uniform_angles(n_phi);
  auto point = [&](double t, double p) {
    return Vec(centre + radius * Vec(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), -std::cos(t)));
  };
  for (int i = 0; i < n_theta; ++i) {
    const double t0 = theta0 + (theta1 - theta0) * i / n_theta, t1 = theta0 + (theta1 - theta0) * (i + 1) / n_theta;
    for (int k = 0; k < n_phi; ++k) {
      const double p0 = phi[k], p1 = phi[(k + 1) % n_phi];
      auto a = point(t0, p0), b = point(t0, p1), c = point(t1, p1), d = point(t1, p0);
      if (i == 0 && theta0 == 0.0) a = b = centre + Vec(0, 0, -radius);   // the pole: exactly one point
      if (i == n_theta - 1 && theta1 == pi) c = d = centre + Vec(0, 0, radius);
      mesh.panels.push_back(Panel::from_vertices(a, b, c, d));
    }
  }
  return mesh;
}

}  // namespace

Mesh mesh_sphere(double radius, const Eigen::Vector3d& centre, int n_theta, int n_phi) {
  check::positive(radius, "radius", "m");
  if (!centre.allFinite()) throw InvalidArgument("sphere centre [m] must be finite");
  check::integer_in_range(n_theta, 3, 10000, "n_theta");
  check::integer_in_range(n_phi, 4, 10000, "n_phi");
  auto mesh = sphere_band(radius, centre, 0.0, pi, n_theta, n_phi);
  mesh.name = "sphere";
  return mesh;
}

Mesh mesh_hemisphere(double radius, int n_theta, int n_phi) {
  check::positive(radius, "radius", "m");
  check::integer_in_range(n_theta, 1, 10000, "n_theta");
  check::integer_in_range(n_phi, 4, 10000, "n_phi");
  auto mesh = sphere_band(radius, Vec::Zero(), 0.0, 0.5 * pi, n_theta, n_phi);
  for (auto& p : mesh.panels)
    for (auto& v : p.vertices)
      if (std::abs(v.z()) < 1e-12 * radius) v.z() = 0.0;  // the waterline exactly on z = 0
  mesh.name = "hemisphere";
  return mesh;
}

Mesh mesh_vertical_cylinder(double radius, double draft, int n_r, int n_z, int n_phi, double edge_grading) {
  check::positive(radius, "radius", "m");
  check::positive(draft, "draft", "m");
  check::integer_in_range(n_r, 1, 10000, "n_r");
  check::integer_in_range(n_z, 1, 10000, "n_z");
  check::integer_in_range(n_phi, 4, 10000, "n_phi");
  check::in_range(edge_grading, 0.0, 1.0, "edge_grading", "-");
  Mesh mesh;
  mesh.name = "cylinder";
  const auto angles = uniform_angles(n_phi);
  add_cylinder_side(mesh.panels, 0, 0, radius, -draft, 0.0, angles, n_z, edge_grading);
  add_disk(mesh.panels, 0, 0, radius, -draft, false, angles, n_r, edge_grading);
  return mesh;
}

std::vector<double> parse_numbers(std::string_view text, std::string_view name, std::string_view unit) {
  std::vector<double> values;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const auto end = std::min(text.find(',', begin), text.size());
    const std::string part(text.substr(begin, end - begin));
    std::size_t used = 0;
    double v = NAN;
    try {
      v = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (part.empty() || used != part.size() || !std::isfinite(v)) check::fail(name, unit, "comma-separated finite numbers", text);
    values.push_back(v);
    begin = end + 1;
  }
  return values;
}

Mesh mesh_shape(std::string_view spec, double panel_size, double edge_grading) {
  check::positive(panel_size, "panel_size", "m");
  check::in_range(edge_grading, 0.0, 1.0, "edge_grading", "-");
  const auto colon = spec.find(':');
  const char* forms = "hemisphere:R | sphere:R,z_centre | cylinder:R,draft | box:L,B,draft";
  if (colon == std::string_view::npos) check::fail("body", "m", forms, spec);
  const std::string_view kind = spec.substr(0, colon);
  const auto values = parse_numbers(spec.substr(colon + 1), std::string("body ") + std::string(kind), "m");
  auto need = [&](std::size_t n) {
    if (values.size() != n || spec.find(':', colon + 1) != std::string_view::npos) check::fail("body", "m", forms, spec);
  };
  auto count = [&](double length) { return std::max(1, static_cast<int>(std::ceil(length / panel_size))); };
  auto around = [&](double r) { return 4 * std::max(2, (count(2 * pi * r) + 3) / 4); };
  if (kind == "hemisphere") {
    need(1);
    return mesh_hemisphere(values[0], count(0.5 * pi * values[0]), around(values[0]));
  }
  if (kind == "sphere") {
    need(2);
    return mesh_sphere(values[0], {0, 0, values[1]}, std::max(3, count(pi * values[0])), around(values[0]));
  }
  if (kind == "cylinder") {
    need(2);
    return mesh_vertical_cylinder(values[0], values[1], count(values[0]), count(values[1]), around(values[0]), edge_grading);
  }
  if (kind == "box") {
    need(3);
    hydro::Body b;
    b.boxes.push_back({"box", 0, 0, 0, values[0], values[1], values[2]});
    MeshOptions options;
    options.panel_size = panel_size;
    options.edge_grading = edge_grading;
    auto mesh = mesh_body(b, values[2], options);
    mesh.name = "box";
    return mesh;
  }
  check::fail("body", "-", forms, spec);
}

}  // namespace nami::bem
