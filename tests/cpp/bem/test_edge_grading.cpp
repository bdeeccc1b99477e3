// Panel grading toward sharp edges (MeshOptions::edge_grading, graded_nodes): the nodes against their closed form,
// monotone, clustered and exactly mirrored; graded meshes keep the exact volumes and areas of the faces they tile,
// their panel count, the mesh checks and their planes of symmetry (the semi-submersible's too).
#include <cmath>
#include <limits>

#include "nami/bem/body_mesh.hpp"
#include "nami/bem/mesh.hpp"
#include "nami/bem/symmetry.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/error.hpp"
#include "nami_testing.hpp"

namespace nami::bem {
namespace test_edge_grading {

using nami::testing::near_relative;

// Sum of the panel areas of a mesh [m^2].
double wetted_area(const Mesh& mesh) {
  double area = 0.0;
  for (const auto& g : mesh.geometry()) area += g.area;
  return area;
}

TEST(EdgeGrading, NodesFollowTheirClosedForm) {
  const double a = -1.5, b = 2.5;
  const int n = 7;
  for (double g : {0.0, 0.4, 1.0}) {
    const auto both = graded_nodes(a, b, n, g), end = graded_nodes(a, b, n, g, GradedEnds::end),
               start = graded_nodes(a, b, n, g, GradedEnds::start);
    ASSERT_EQ(both.size(), std::size_t(n + 1));
    for (int i = 0; i <= n; ++i) {
      const double s = double(i) / n;
      EXPECT_NEAR(both[i], a + (b - a) * ((1 - g) * s + g * 0.5 * (1 - std::cos(pi * s))), 1e-14);
      EXPECT_NEAR(end[i], a + (b - a) * ((1 - g) * s + g * std::sin(0.5 * pi * s)), 1e-14);
      EXPECT_NEAR(start[i], a + (b - a) * ((1 - g) * s + g * (1 - std::cos(0.5 * pi * s))), 1e-14);
    }
    for (const auto* x : {&both, &end, &start}) {
      EXPECT_EQ(x->front(), a);  // the ends exactly: the steps sum to the interval
      EXPECT_EQ(x->back(), b);
      for (int i = 0; i < n; ++i) EXPECT_GT((*x)[i + 1], (*x)[i]) << "g = " << g << ", i = " << i;
    }
    for (int i = 0; i <= n; ++i) EXPECT_NEAR(both[i] - a, b - both[n - i], 1e-15) << "mirrored, g = " << g;
    // On an interval symmetric about 0 the mirror is exact, bit for bit (the symmetry planes need it).
    for (int count : {6, 7}) {
      const auto x = graded_nodes(-2.0, 2.0, count, g);
      for (int i = 0; i <= count; ++i) EXPECT_EQ(x[i], -x[count - i]) << "count " << count << ", g = " << g;
    }
  }
}

TEST(EdgeGrading, CosineSpacingClustersTowardTheEdges) {
  const int n = 10;
  const auto uniform = graded_nodes(0.0, 1.0, n, 0.0), cosine = graded_nodes(0.0, 1.0, n, 1.0);
  const auto rim = graded_nodes(0.0, 1.0, n, 1.0, GradedEnds::end);
  EXPECT_NEAR(uniform[1], 0.1, 1e-15);
  // Cosine spacing: the edge step (1 - cos(pi / n)) / 2 = (pi / n)^2 / 4 to leading order, the middle step
  // sin(pi / n) / 2 ~ pi / (2 n), their ratio tan(pi / (2 n)) (here 0.158).
  EXPECT_NEAR(cosine[1], 0.5 * (1 - std::cos(pi / n)), 1e-15);
  EXPECT_NEAR(cosine[n / 2 + 1] - cosine[n / 2], 0.5 * std::sin(pi / n), 1e-15);
  EXPECT_NEAR(cosine[1] / (cosine[n / 2 + 1] - cosine[n / 2]), std::tan(0.5 * pi / n), 1e-14);
  // Toward the rim only: steps shrink from the centre outward, the last one 1 - cos(pi / (2 n)).
  for (int i = 1; i < n; ++i) EXPECT_LT(rim[i + 1] - rim[i], rim[i] - rim[i - 1]);
  EXPECT_NEAR(1 - rim[n - 1], 1 - std::cos(0.5 * pi / n), 1e-15);
}

TEST(EdgeGrading, DefaultIsCosineSpacing) {
  // The default chosen by measurement (docs/verification.md "Issue 10: panel grading toward sharp edges").
  EXPECT_EQ(MeshOptions{}.edge_grading, 1.0);
  const auto by_default = mesh_shape("box:4,2,1", 0.5), graded = mesh_shape("box:4,2,1", 0.5, 1.0);
  ASSERT_EQ(by_default.size(), graded.size());
  for (std::size_t i = 0; i < graded.size(); ++i) EXPECT_EQ(by_default.panels[i].vertices[0], graded.panels[i].vertices[0]);
}

TEST(EdgeGrading, BadGradingIsRejected) {
  for (double g : {-0.1, 1.1, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROW(graded_nodes(0.0, 1.0, 4, g), InvalidArgument);
    EXPECT_THROW(mesh_shape("box:4,2,1", 0.5, g), InvalidArgument);
    EXPECT_THROW(mesh_vertical_cylinder(1.0, 1.0, 2, 2, 8, g), InvalidArgument);
    MeshOptions options;
    options.panel_size = 0.5;
    options.edge_grading = g;
    hydro::Body body;
    body.boxes.push_back({"box", 0, 0, 0, 4, 2, 2});
    EXPECT_THROW(mesh_body(body, 1.0, options), InvalidArgument);
  }
  EXPECT_THROW(graded_nodes(0.0, 1.0, 0, 0.5), InvalidArgument);
  EXPECT_THROW(graded_nodes(0.0, std::numeric_limits<double>::infinity(), 4, 0.5), InvalidArgument);
  try {
    mesh_shape("box:4,2,1", 0.5, 1.5);
    FAIL();
  } catch (const InvalidArgument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("edge_grading"), std::string::npos) << what;
    EXPECT_NE(what.find("1.5"), std::string::npos) << what;
  }
}

TEST(EdgeGrading, GradedBoxTilesItsFacesExactly) {
  const double length = 4.0, beam = 2.0, draft = 1.0;
  const auto uniform = mesh_shape("box:4,2,1", 0.5, 0.0), graded = mesh_shape("box:4,2,1", 0.5, 1.0);
  check_mesh(graded);
  EXPECT_EQ(graded.size(), uniform.size());  // the same panel count
  EXPECT_TRUE(near_relative(wetted_area(graded), length * beam + 2 * (length + beam) * draft, 1e-12));
  const auto h = graded.hydrostatics();
  EXPECT_TRUE(near_relative(h.volume, length * beam * draft, 1e-12));
  EXPECT_TRUE(near_relative(h.waterplane_area, length * beam, 1e-12));
  EXPECT_TRUE(near_relative(h.buoyancy_centre.z(), -0.5 * draft, 1e-12));
  // The corner panels are the smallest: (1 - cos(pi / n))^2 / 4 of the face's sides (n = 8 along 4 m, 4 along 2 m).
  double smallest = INFINITY, largest = 0.0;
  for (const auto& g : graded.geometry()) {
    smallest = std::min(smallest, g.area);
    largest = std::max(largest, g.area);
  }
  const double corner_x = 0.5 * (1 - std::cos(pi / 8)) * length, corner_y = 0.5 * (1 - std::cos(pi / 4)) * beam,
               corner_z = 0.5 * (1 - std::cos(pi / 2)) * draft;
  EXPECT_TRUE(near_relative(smallest, std::min({corner_x * corner_y, corner_x * corner_z, corner_y * corner_z}), 1e-10));
  EXPECT_GT(largest, 0.25);  // the middle panels grow beyond the uniform 0.5 x 0.5
  const auto s = find_symmetry(graded.panels);
  EXPECT_TRUE(s.x_plane && s.y_plane);
  EXPECT_EQ(s.orbits.size() * 4, graded.size());
}

TEST(EdgeGrading, GradedCylinderKeepsItsPolygonPrism) {
  const double radius = 1.0, draft = 0.5;
  const int n_phi = 16;
  const auto mesh = mesh_vertical_cylinder(radius, draft, 4, 3, n_phi, 1.0);
  check_mesh(mesh);
  const double polygon = 0.5 * n_phi * radius * radius * std::sin(2 * pi / n_phi);
  const double perimeter = 2 * n_phi * radius * std::sin(pi / n_phi);
  EXPECT_TRUE(near_relative(mesh.hydrostatics().volume, polygon * draft, 1e-12));
  EXPECT_TRUE(near_relative(wetted_area(mesh), polygon + perimeter * draft, 1e-12));
  // Rings narrowing toward the rim, side panels shortest at the bottom edge and the waterline.
  double bottom_band = 0.0, middle_band = INFINITY;
  std::vector<double> ring_radii;
  for (const auto& p : mesh.panels) {
    double z_low = INFINITY, z_high = -INFINITY;
    for (int k = 0; k < p.vertex_count; ++k) {
      z_low = std::min(z_low, p.vertices[k].z());
      z_high = std::max(z_high, p.vertices[k].z());
      if (std::abs(p.vertices[k].z() + draft) < 1e-12) ring_radii.push_back(std::hypot(p.vertices[k].x(), p.vertices[k].y()));
    }
    if (z_high - z_low < 1e-12) continue;  // a bottom panel
    if (std::abs(z_low + draft) < 1e-12) bottom_band = z_high - z_low;
    else if (z_high < -1e-12) middle_band = std::min(middle_band, z_high - z_low);
  }
  EXPECT_NEAR(bottom_band, 0.5 * (1 - std::cos(pi / 3)) * draft, 1e-12);
  EXPECT_LT(bottom_band, middle_band);
  std::sort(ring_radii.begin(), ring_radii.end());
  ring_radii.erase(std::unique(ring_radii.begin(), ring_radii.end(), [](double p, double q) { return std::abs(p - q) < 1e-12; }),
                   ring_radii.end());
  ASSERT_EQ(ring_radii.size(), 5u);  // the centre and four rings
  for (std::size_t i = 1; i + 1 < ring_radii.size(); ++i) EXPECT_LT(ring_radii[i + 1] - ring_radii[i], ring_radii[i] - ring_radii[i - 1]);
  const auto s = find_symmetry(mesh.panels);
  EXPECT_TRUE(s.x_plane && s.y_plane);
}

TEST(EdgeGrading, GradedSemisubKeepsItsVolumeAndBothPlanes) {
  // Nagasaki's (1982) semi-submersible (examples/semisub.toml) at its draft 44.7 m.
  hydro::Body body;
  body.boxes.push_back({"pontoon", 0, 0, 0, 260, 130, 15});
  body.boxes.push_back({"deck", 0, 0, 55, 260, 130, 3});
  for (double x : {97.5, 32.5, -32.5, -97.5})
    for (double y : {32.5, -32.5}) body.cylinders.push_back({"column", x, y, 15, 55, 40});
  MeshOptions options;
  options.panel_size = 13.0;  // an even number of panels across both planes (10 m would straddle y = 0)
  options.edge_grading = 0.0;
  const auto uniform = mesh_body(body, 44.7, options);
  options.edge_grading = 1.0;
  const auto graded = mesh_body(body, 44.7, options);
  check_mesh(graded);
  EXPECT_EQ(graded.size(), uniform.size());
  // The same polygons: the pontoon and the columns' prisms are tiled exactly either way.
  EXPECT_TRUE(near_relative(graded.hydrostatics().volume, uniform.hydrostatics().volume, 1e-10));
  EXPECT_TRUE(near_relative(wetted_area(graded), wetted_area(uniform), 1e-10));
  const auto s = find_symmetry(graded.panels);
  EXPECT_TRUE(s.x_plane && s.y_plane);
  EXPECT_EQ(s.orbits.size() * 4, graded.size());
  const auto lid = lid_panels(graded, 13.0, -3.0);
  ASSERT_FALSE(lid.empty());
  const auto both = find_symmetry(graded.panels, lid);
  EXPECT_TRUE(both.x_plane && both.y_plane);
}

}  // namespace test_edge_grading
}  // namespace nami::bem
