// Meshes: volumes and waterplanes by the divergence theorem against the hydrostatics' closed forms, the
// .gdf round trip, the Nemoh reader and every mesh-check error.
#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "nami/bem/body_mesh.hpp"
#include "nami/bem/mesh.hpp"
#include "nami/bem/mesh_io.hpp"
#include "nami/bem/symmetry.hpp"
#include "nami/core/error.hpp"
#include "nami_testing.hpp"

namespace nami::bem {
namespace test_mesh {

using nami::testing::near_relative;
constexpr double pi = std::numbers::pi;

// The semi-submersible of Nagasaki (1982) as examples/semisub.toml describes it, at its draft 44.7 m.
hydro::Body semisub() {
  hydro::Body b;
  b.boxes.push_back({"pontoon", 0, 0, 0, 260, 130, 15});
  b.boxes.push_back({"deck", 0, 0, 55, 260, 130, 3});
  for (double x : {97.5, 32.5, -32.5, -97.5})
    for (double y : {32.5, -32.5}) b.cylinders.push_back({"column", x, y, 15, 55, 40});
  return b;
}

TEST(BodyMesh, BoxVolumeAndWaterplaneAreExact) {
  hydro::Body body;
  body.boxes.push_back({"box", 1.0, -2.0, 0.0, 12.0, 6.0, 5.0});
  const double draft = 3.0;
  const auto mesh = mesh_body(body, draft, {1.0});
  check_mesh(mesh);
  const auto h = mesh.hydrostatics();
  const auto ref = hydro::hydrostatics(body, draft, Environment{});
  EXPECT_TRUE(near_relative(h.volume, ref.volume, 1e-12));
  EXPECT_TRUE(near_relative(h.waterplane_area, ref.waterplane_area, 1e-12));
  EXPECT_TRUE(near_relative(h.buoyancy_centre.z(), ref.kb - draft, 1e-12));
  EXPECT_TRUE(near_relative(h.buoyancy_centre.x(), 1.0, 1e-12));
  // I_T about the centre of flotation: integral of y^2 minus A y_F^2.
  const double it = h.waterplane_yy - h.waterplane_y * h.waterplane_y / h.waterplane_area;
  EXPECT_TRUE(near_relative(it, ref.inertia_transverse, 1e-12));
  EXPECT_EQ(mesh.size(), 12u * 6u + 2u * 3u * (12u + 6u));  // bottom and four sides, no top
}

TEST(BodyMesh, CylinderIsItsInscribedPolygonPrism) {
  hydro::Body body;
  body.cylinders.push_back({"spar", 0, 0, 0, 10.0, 30.0});
  const double draft = 20.0;
  const MeshOptions options{2.0, 16};
  const auto mesh = mesh_body(body, draft, options);
  check_mesh(mesh);
  const int n = 4 * ((static_cast<int>(std::ceil(2 * pi * 5.0 / 2.0)) + 3) / 4);  // 16
  const double polygon = 0.5 * n * 25.0 * std::sin(2 * pi / n);                   // inscribed n-gon area
  const auto h = mesh.hydrostatics();
  EXPECT_TRUE(near_relative(h.volume, polygon * draft, 1e-12));
  EXPECT_TRUE(near_relative(h.waterplane_area, polygon, 1e-12));
  EXPECT_TRUE(near_relative(h.buoyancy_centre.z(), -0.5 * draft, 1e-12));
}

TEST(BodyMesh, SemisubColumnsCutOutOfThePontoonTop) {
  const auto body = semisub();
  const double draft = 44.7;
  const auto mesh = mesh_body(body, draft, {10.0});
  check_mesh(mesh);
  // No panel lies on the covered part of the pontoon top (inside a column's circle) nor above z = 0.
  for (const auto& g : mesh.geometry()) {
    EXPECT_LE(g.centroid.z(), 0.0);
    if (std::abs(g.centroid.z() - (15.0 - draft)) < 1e-9) {
      for (const auto& c : body.cylinders) EXPECT_GT(std::hypot(g.centroid.x() - c.x, g.centroid.y() - c.y), 27.5);
    }
  }
  const auto h = mesh.hydrostatics();
  const auto ref = hydro::hydrostatics(body, draft, Environment{});
  // The columns are polygons through the ring's nodes (28 per column with 10 m panels on the 65 m frame):
  // their area is low by about d^2/6 for chords of angle d ~ 2 pi/28, 0.84 %; bounded by 1 %.
  EXPECT_TRUE(near_relative(h.waterplane_area, ref.waterplane_area, 1e-2));
  EXPECT_LT(h.waterplane_area, ref.waterplane_area);
  EXPECT_LT(h.volume, ref.volume);
  // The pontoon alone is exact: volume below its top.
  double pontoon_part = 0.0;
  for (const auto& p : ref.parts)
    if (p.name == "pontoon") pontoon_part = p.volume;
  const double columns = h.volume - pontoon_part;
  double polygon_area = 0.0;  // the columns' polygon area from the mesh's waterplane
  polygon_area = h.waterplane_area;
  EXPECT_TRUE(near_relative(columns, polygon_area * (draft - 15.0), 1e-10));
}

// A body described symmetrically about x = 0 and y = 0 is meshed symmetrically, panel by panel, at every panel
// size (issue 10): find_symmetry (symmetry.hpp) must find both planes, every panel in an orbit of four. The old
// mesher divided a face or side crossing a plane into equal cells whatever their count, so an odd count put a
// panel astride the plane (its own image) and lost that plane: the semi-submersible lost x = 0 at 7.5, 8 and
// 9 m (260 m in 35, 33, 29 cells) and y = 0 at 5.3, 8, 9 and 26 m (130 m in 25, 17, 15, 5), a lone 13 x 7 m box
// at 1 m both. A description without a plane (one column removed) gives a mesh without it.
TEST(BodyMesh, SymmetricBodiesGiveSymmetricMeshesAtEveryPanelSize) {
  auto expect_planes = [](const Mesh& mesh, bool x, bool y, const std::string& what) {
    check_mesh(mesh);
    const auto s = find_symmetry(mesh.panels);
    EXPECT_EQ(s.x_plane, x) << what;
    EXPECT_EQ(s.y_plane, y) << what;
    EXPECT_EQ(s.orbits.size() * s.group_size(), mesh.size()) << what;
    const auto lid = lid_panels(mesh, 0.7 * mesh.max_panel_radius(), -0.01);
    const auto both = find_symmetry(mesh.panels, lid);
    EXPECT_EQ(both.x_plane, x) << what << " with its lid";
    EXPECT_EQ(both.y_plane, y) << what << " with its lid";
  };
  const auto body = semisub();
  for (double size : {26.0, 11.0, 9.0, 8.0, 7.5, 5.3}) expect_planes(mesh_body(body, 44.7, {size}), true, true, "semisub " + std::to_string(size));
  expect_planes(mesh_shape("box:13,7,2", 1.0), true, true, "box 13 x 7 at 1 m");
  hydro::Body column_on_box;  // a column standing on the middle of a pontoon whose sides take odd counts
  column_on_box.boxes.push_back({"pontoon", 0, 0, 0, 9, 5, 1});
  column_on_box.cylinders.push_back({"column", 0, 0, 1, 3, 4});
  expect_planes(mesh_body(column_on_box, 2.5, {1.0}), true, true, "column on a 9 x 5 m box at 1 m");
  auto seven = body;
  seven.cylinders.erase(seven.cylinders.begin());  // column 1 at (97.5, 32.5) gone: no plane left
  expect_planes(mesh_body(seven, 44.7, {7.5}), false, false, "semisub without column 1");
  auto shifted = column_on_box;
  shifted.cylinders[0].x = 0.5;  // off x = 0: y = 0 stays
  expect_planes(mesh_body(shifted, 2.5, {1.0}), false, true, "column off centre");
}

TEST(BodyMesh, HemisphereAndSphereConvergeToTheirVolumes) {
  const double a = 2.0;
  const auto coarse = mesh_hemisphere(a, 6, 24), fine = mesh_hemisphere(a, 12, 48);
  check_mesh(coarse);
  const double v = 2.0 / 3.0 * pi * a * a * a;
  const double e1 = std::abs(coarse.hydrostatics().volume - v), e2 = std::abs(fine.hydrostatics().volume - v);
  EXPECT_LT(e1, 0.03 * v);
  EXPECT_LT(e2, 0.3 * e1);  // second order: a quarter of the error when the panels halve
  EXPECT_TRUE(near_relative(fine.hydrostatics().waterplane_area, 0.5 * 48 * a * a * std::sin(2 * pi / 48), 1e-12));
  const auto sphere = mesh_sphere(a, {0, 0, -10}, 12, 24);
  check_mesh(sphere);
  EXPECT_FALSE(sphere.pierces_free_surface());
  EXPECT_TRUE(near_relative(sphere.hydrostatics().waterplane_area, 0.0, 0.0, 1e-12));
  EXPECT_TRUE(near_relative(sphere.hydrostatics().buoyancy_centre.z(), -10.0, 1e-12));
}

TEST(BodyMesh, LidCoversTheWaterplaneInside) {
  const auto cyl = mesh_vertical_cylinder(5.0, 8.0, 3, 4, 32);
  check_mesh(cyl);
  const auto lid = lid_panels(cyl, 1.0, -0.1);
  ASSERT_FALSE(lid.empty());
  double area = 0.0;
  for (const auto& p : lid) {
    const auto g = panel_geometry(p);
    area += g.area;
    EXPECT_NEAR(g.normal.z(), 1.0, 1e-12);
    for (const auto& v : p.vertices) EXPECT_LT(std::hypot(v.x(), v.y()), 5.0);
  }
  EXPECT_GT(area, 0.6 * pi * 25.0);
  EXPECT_LT(area, pi * 25.0);
  EXPECT_TRUE(lid_panels(mesh_sphere(1, {0, 0, -3}, 4, 8), 0.5, 0.0).empty());
  EXPECT_THROW(lid_panels(cyl, 1.0, 0.5), InvalidArgument);
}

TEST(BodyMesh, InvalidInputNamesTheParameter) {
  hydro::Body body;
  body.boxes.push_back({"box", 0, 0, 0, 10, 5, 4});
  EXPECT_THROW(mesh_body(body, 2.0, {0.0}), InvalidArgument);
  EXPECT_THROW(mesh_body(body, 2.0, {std::nan("")}), InvalidArgument);
  EXPECT_THROW(mesh_body(body, -1.0, {1.0}), InvalidArgument);
  EXPECT_THROW(mesh_body(body, std::nan(""), {1.0}), InvalidArgument);
  EXPECT_THROW(mesh_body(hydro::Body{}, 2.0, {1.0}), InvalidArgument);
  // A column overhanging the pontoon's edge.
  body.cylinders.push_back({"column", 4.0, 0, 4, 4, 4});
  try {
    mesh_body(body, 6.0, {1.0});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("cylinder 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(mesh_sphere(-1, {0, 0, -2}, 4, 8), InvalidArgument);
  EXPECT_THROW(mesh_hemisphere(1, 0, 8), InvalidArgument);
}

std::string check_message(const Mesh& mesh) {
  try {
    check_mesh(mesh);
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}

TEST(MeshCheck, EachFailureNamesThePanel) {
  const auto good = mesh_vertical_cylinder(2.0, 3.0, 2, 2, 8);
  EXPECT_EQ(check_message(good), "");
  auto above = good;
  above.panels[3].vertices[2].z() = 0.5;
  EXPECT_NE(check_message(above).find("panel 4: vertex 3 lies above the free surface"), std::string::npos) << check_message(above);
  auto duplicated = good;
  duplicated.panels.push_back(good.panels[5]);
  EXPECT_NE(check_message(duplicated).find("duplicates panel 6"), std::string::npos) << check_message(duplicated);
  auto degenerate = good;
  degenerate.panels[7] = Panel::from_vertices(good.panels[7].vertices[0], good.panels[7].vertices[0], good.panels[7].vertices[0],
                                              good.panels[7].vertices[1]);
  EXPECT_NE(check_message(degenerate).find("panel 8: degenerate"), std::string::npos) << check_message(degenerate);
  auto nan = good;
  nan.panels[1].vertices[0].x() = std::nan("");
  EXPECT_NE(check_message(nan).find("panel 2: vertex 1 [m] must be finite"), std::string::npos) << check_message(nan);
  EXPECT_NE(check_message(flipped_normals(good)).find("normals point into the body"), std::string::npos);
  auto one_flipped = good;
  one_flipped.panels[9] = flipped_normals(Mesh{"", {good.panels[9]}, {}}).panels[0];
  EXPECT_NE(check_message(one_flipped).find("panel 10: its normal points into the body"), std::string::npos)
      << check_message(one_flipped);
  auto open = good;
  open.panels.erase(open.panels.begin() + 1);  // a side panel at the waterline (n_z = 2: panels 0, 1 on one column)
  EXPECT_NE(check_message(open).find("waterline is not closed"), std::string::npos) << check_message(open);
  EXPECT_NE(check_message(Mesh{}).find("no panels"), std::string::npos);
}

TEST(MeshIo, GdfRoundTripKeepsTrianglesAndMirrorsSymmetricHalves) {
  const auto dir = nami::testing::fresh_dir("nami_bem", "bem_gdf");
  const auto mesh = mesh_hemisphere(1.5, 4, 12);
  const auto path = dir / "hemisphere.gdf";
  write_gdf(mesh, path, {"hemisphere", 1.5, 9.81, 0, 0});
  const auto back = read_gdf(path);
  EXPECT_EQ(back.header.title, "hemisphere");
  EXPECT_EQ(back.header.ulen, 1.5);
  EXPECT_EQ(back.header.gravity, 9.81);
  ASSERT_EQ(back.mesh.size(), mesh.size());
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    EXPECT_EQ(back.mesh.panels[i].vertex_count, mesh.panels[i].vertex_count);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(back.mesh.panels[i].vertices[k], mesh.panels[i].vertices[k]);
  }
  EXPECT_EQ(mesh.panels[0].vertex_count, 3);  // the pole's panels are triangles
  // The quarter x > 0, y > 0 with ISX = ISY = 1 is the whole body.
  Mesh quarter;
  for (const auto& p : mesh.panels)
    if (panel_geometry(p).centroid.x() > 0 && panel_geometry(p).centroid.y() > 0) quarter.panels.push_back(p);
  write_gdf(quarter, dir / "quarter.gdf");
  {
    std::ifstream in(dir / "quarter.gdf");
    std::string all((std::istreambuf_iterator<char>(in)), {});
    all.replace(all.find("\n0 0\n"), 5, "\n1 1\n");
    std::ofstream(dir / "quarter.gdf") << all;
  }
  const auto whole = read_gdf(dir / "quarter.gdf");
  EXPECT_EQ(whole.mesh.size(), mesh.size());
  check_mesh(whole.mesh);
  EXPECT_TRUE(near_relative(whole.mesh.hydrostatics().volume, mesh.hydrostatics().volume, 1e-12));
}

TEST(MeshIo, MalformedFilesAreErrorsNamingTheLine) {
  const auto dir = nami::testing::fresh_dir("nami_bem", "bem_gdf_bad");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  EXPECT_THROW(read_gdf(dir / "absent.gdf"), IoError);
  EXPECT_THROW(read_gdf(write("short.gdf", "t\n1 9.81\n")), InvalidArgument);
  EXPECT_THROW(read_gdf(write("count.gdf", "t\n1 9.81\n0 0\n2\n0 0 0 1 0 0 1 1 0 0 1 0\n")), InvalidArgument);
  EXPECT_THROW(read_gdf(write("nan.gdf", "t\n1 9.81\n0 0\n1\n0 0 nan 1 0 0 1 1 0 0 1 0\n")), InvalidArgument);
  EXPECT_THROW(read_gdf(write("isx.gdf", "t\n1 9.81\n2 0\n1\n0 0 0 1 0 0 1 1 0 0 1 0\n")), InvalidArgument);
  try {
    read_gdf(write("word.gdf", "t\n1 9.81\n0 0\n1\n0 0 0 1 0 0\n1 x 0 0 1 0\n"));
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("word.gdf:6"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_mesh(write("mesh.stl", "solid")), InvalidArgument);
}

TEST(MeshIo, NemohMeshReadsNodesAndPanels) {
  const auto dir = nami::testing::fresh_dir("nami_bem", "bem_nemoh");
  // A 2 x 2 x 1 box bottom and sides, half y > 0 with ISYM = 1.
  const auto path = dir / "box.dat";
  std::ofstream(path) << "2 1\n"
                         "1 -1 0 -1\n2 1 0 -1\n3 1 1 -1\n4 -1 1 -1\n5 -1 0 0\n6 1 0 0\n7 1 1 0\n8 -1 1 0\n"
                         "0 0 0 0\n"
                         "1 4 3 2\n2 3 7 6\n3 4 8 7\n4 1 5 8\n"
                         "0 0 0 0\n";
  const auto mesh = read_mesh(path);
  EXPECT_EQ(mesh.size(), 8u);
  check_mesh(mesh);
  EXPECT_TRUE(near_relative(mesh.hydrostatics().volume, 4.0, 1e-12));
  EXPECT_TRUE(near_relative(mesh.hydrostatics().waterplane_area, 4.0, 1e-12));
}

}  // namespace test_mesh
}  // namespace nami::bem
