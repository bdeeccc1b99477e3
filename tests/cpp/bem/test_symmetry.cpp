// Planes of symmetry (include/nami/bem/symmetry.hpp): found in the meshers' meshes and their lids, refused for
// meshes without them, and the solve on the parity sub-problems equal to the whole mesh's solve to round-off
// (an identity: the decomposition is exact, so any difference beyond ~1e-10 is a wrong sign, image or part).
// Box and truncated cylinder, with and without lid, deep and finite depth, at headings that are not symmetric
// and a rotation centre off both planes, so that every right-hand side has all its parity parts.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <limits>

#include "bem/detail/dense_lu.hpp"
#include "bem/detail/symmetric_solve.hpp"
#include "nami/bem/body_mesh.hpp"
#include "nami/bem/mesh_io.hpp"
#include "nami/bem/solver.hpp"
#include "nami/bem/symmetry.hpp"
#include "nami/core/error.hpp"
#include "nami_testing.hpp"

namespace nami::bem {
namespace test_symmetry {

constexpr double inf = std::numeric_limits<double>::infinity();

// Largest |a - b| over the largest |b|: the relative difference of two result matrices.
double difference(const auto& a, const auto& b) { return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300); }

void expect_same_results(const Mesh& mesh, const Environment& env, LidMode lid, bool expect_x, bool expect_y) {
  const std::vector<double> omega{1.1}, beta{0.0, 0.6, 2.0};
  SolverOptions options;
  options.lid = lid;
  options.rotation_centre = {0.3, -0.2, -0.4};
  options.threads = 2;
  const auto sym = solve(mesh, omega, beta, env, options).frequencies[0];
  options.symmetry = SymmetryMode::off;
  const auto full = solve(mesh, omega, beta, env, options).frequencies[0];
  EXPECT_EQ(sym.symmetry_x, expect_x);
  EXPECT_EQ(sym.symmetry_y, expect_y);
  EXPECT_FALSE(full.symmetry_x || full.symmetry_y);
  EXPECT_EQ(sym.lid_used, full.lid_used);
  EXPECT_EQ(sym.lid_panels, full.lid_panels);
  constexpr double round_off = 1e-10;
  EXPECT_LT(difference(sym.added_mass, full.added_mass), round_off);
  EXPECT_LT(difference(sym.radiation_damping, full.radiation_damping), round_off);
  EXPECT_LT(difference(sym.diffraction, full.diffraction), round_off);
  EXPECT_LT(difference(sym.excitation_haskind, full.excitation_haskind), round_off);
  EXPECT_LT(difference(sym.kochin_radiation, full.kochin_radiation), round_off);
  EXPECT_LT(difference(sym.kochin_diffraction, full.kochin_diffraction), round_off);
}

TEST(Symmetry, MeshersAndLidsHaveBothPlanes) {
  for (const auto* spec : {"box:4,2,1", "cylinder:1,1.5", "hemisphere:1"}) {
    const auto mesh = mesh_shape(spec, 0.5);
    const auto s = find_symmetry(mesh.panels);
    EXPECT_TRUE(s.x_plane && s.y_plane) << spec;
    EXPECT_EQ(s.orbits.size() * 4, mesh.size()) << spec;
    const auto lid = lid_panels(mesh, 0.37, -0.1);  // a size that does not divide the waterline
    ASSERT_FALSE(lid.empty());
    const auto l = find_symmetry(lid);
    EXPECT_TRUE(l.x_plane && l.y_plane) << spec;
  }
}

TEST(Symmetry, OrbitsAreImagesOfTheirRepresentative) {
  const auto mesh = mesh_shape("box:4,2,1", 0.5);
  const auto s = find_symmetry(mesh.panels);
  ASSERT_EQ(s.group_size(), 4);
  const Eigen::Vector3d flips[4] = {{1, 1, 1}, {1, -1, 1}, {-1, 1, 1}, {-1, -1, 1}};  // e, S_y, S_x, S_x S_y
  for (const auto& orbit : s.orbits) {
    const auto c = panel_geometry(mesh.panels[orbit[0]]).centroid;
    EXPECT_GT(c.x(), 0.0);
    EXPECT_GT(c.y(), 0.0);
    for (int g = 0; g < 4; ++g) EXPECT_LT((panel_geometry(mesh.panels[orbit[g]]).centroid - flips[g].cwiseProduct(c)).norm(), 1e-12);
  }
  // Characters: part 0 symmetric, every other part antisymmetric under some element, orthogonal rows.
  for (int p = 0; p < 4; ++p)
    for (int q = 0; q < 4; ++q) {
      double sum = 0.0;
      for (int g = 0; g < 4; ++g) sum += s.character(p, g) * s.character(q, g);
      EXPECT_EQ(sum, p == q ? 4.0 : 0.0);
    }
}

TEST(Symmetry, OffCentreAndStraddlingMeshesKeepOnlyTheirPlanes) {
  auto mesh = mesh_shape("cylinder:1,1.5", 0.5);
  for (auto& p : mesh.panels)
    for (auto& v : p.vertices) v.x() += 0.25;  // moved along x: y = 0 stays a plane, x = 0 does not
  auto s = find_symmetry(mesh.panels);
  EXPECT_TRUE(s.y_plane);
  EXPECT_FALSE(s.x_plane);
  EXPECT_EQ(s.orbits.size() * 2, mesh.size());
  EXPECT_FALSE(find_symmetry(mesh.panels, true, false).y_plane);  // not allowed
  // A hemisphere with an odd number of panels around has panels straddling x = 0 (its own image): refused.
  const auto odd = mesh_hemisphere(1.0, 3, 10);
  s = find_symmetry(odd.panels);
  EXPECT_TRUE(s.y_plane);
  EXPECT_FALSE(s.x_plane);
  EXPECT_EQ(find_symmetry(mesh_hemisphere(1.0, 3, 9).panels).group_size(), 1);
}

TEST(Symmetry, HalfMeshFromGdfIsFoundAgain) {
  const auto mesh = mesh_shape("box:4,2,1", 0.5);
  Mesh half;
  for (const auto& p : mesh.panels)
    if (panel_geometry(p).centroid.y() > 0) half.panels.push_back(p);
  const auto path = nami::testing::fresh_dir("nami_bem", "bem_symmetry") / "half_box.gdf";
  write_gdf(half, path);  // writes ISX = ISY = 0: say ISY = 1 (the half y > 0 listed)
  auto text = nami::testing::read_text(path);
  text.replace(text.find("\n0 0\n"), 5, "\n0 1\n");
  std::ofstream(path) << text;
  const auto read = read_gdf(path);
  EXPECT_EQ(read.mesh.size(), mesh.size());
  const auto s = find_symmetry(read.mesh.panels);
  EXPECT_TRUE(s.x_plane && s.y_plane);
}

TEST(Symmetry, BoxDeepWaterEqualsWholeMesh) {
  const Environment deep{9.81, 1025.0, inf};
  // Moved 0.3 m along x: the plane x = 0 is lost, y = 0 kept (the mesher itself now keeps both planes at any
  // panel size, test_mesh.cpp).
  auto moved = mesh_shape("box:3,2,1", 0.6);
  for (auto& p : moved.panels)
    for (auto& v : p.vertices) v.x() += 0.3;
  expect_same_results(moved, deep, LidMode::on, false, true);
  expect_same_results(mesh_shape("box:3,2,1", 0.5), deep, LidMode::off, true, true);
}

TEST(Symmetry, CylinderFiniteDepthEqualsWholeMesh) {
  const Environment shallow{9.81, 1025.0, 4.0};
  const auto mesh = mesh_vertical_cylinder(1.0, 1.0, 1, 2, 8);
  expect_same_results(mesh, shallow, LidMode::on, true, true);
  expect_same_results(mesh, shallow, LidMode::off, true, true);
}

TEST(Symmetry, OnePlaneEqualsWholeMesh) {
  auto mesh = mesh_vertical_cylinder(1.0, 1.0, 1, 2, 8);
  for (auto& p : mesh.panels)
    for (auto& v : p.vertices) v.y() += 0.3;  // only x = 0 left
  expect_same_results(mesh, Environment{9.81, 1025.0, inf}, LidMode::on, true, false);
  expect_same_results(mesh, Environment{9.81, 1025.0, 6.0}, LidMode::off, true, false);
}

// The reciprocal assembly (each unordered pair of reduced rows once, symmetric_solve.hpp) against the entry-by-entry
// one, with an influence that is invariant under the reflections but not symmetric in (i, j), so that a wrong
// partner (i2, j2) or a missed entry changes the solution: equal to round-off, and every partner as documented
// (centroid of i2 = reflection * centroid of j, of j2 = reflection * centroid of i). No planes, one, and both.
TEST(Symmetry, ReciprocalAssemblyEqualsEntryByEntry) {
  for (const auto* spec : {"box:3,2,1", "box:2.5,2,1"}) {  // 0.5 m panels: both planes; 5 along x: y = 0 only
    const auto mesh = mesh_shape(spec, 0.5);
    std::vector<Eigen::Vector3d> centroid;
    for (const auto& p : mesh.panels) centroid.push_back(panel_geometry(p).centroid);
    const auto n = static_cast<Eigen::Index>(mesh.size());
    const Eigen::MatrixXcd V = Eigen::MatrixXcd::Random(n, 3);
    auto influence = [&](std::size_t i, std::size_t j) {
      const Eigen::Vector3d &a = centroid[i], &b = centroid[j];
      const double d = (a - b).norm();
      const std::complex<double> k(std::exp(-d) * (1.0 + 0.3 * a.z() + 0.1 * b.z() * b.z()), 0.05 * (a.x() * b.x() + a.y() * b.y()));
      return detail::Influence{k + (i == j ? 4.0 : 0.0), 2.0 * k + 0.1 * a.z()};
    };
    std::atomic<int> partners = 0;
    std::atomic<bool> contract = true;
    auto reciprocal = [&](std::size_t i, std::size_t j, std::size_t i2, std::size_t j2, const Eigen::Vector3d& reflection) {
      if (!((centroid[i2] - reflection.cwiseProduct(centroid[j])).norm() < 1e-12 &&
            (centroid[j2] - reflection.cwiseProduct(centroid[i])).norm() < 1e-12))
        contract = false;
      ++partners;
      return std::array<detail::Influence, 2>{influence(i, j), influence(i2, j2)};
    };
    for (bool planes : {false, true}) {
      const auto symmetry = find_symmetry(mesh.panels, planes, planes);
      const auto entrywise = detail::solve_by_symmetry(symmetry, mesh.size(), V, 1, influence);
      const auto paired = detail::solve_by_symmetry(symmetry, mesh.size(), V, 2, influence, reciprocal);
      EXPECT_LT(difference(paired.sigma, entrywise.sigma), 1e-13) << spec << " planes " << planes;
      EXPECT_LT(difference(paired.phi, entrywise.phi), 1e-13) << spec << " planes " << planes;
      EXPECT_TRUE(contract) << spec;
      // The whole mesh once: n (n - 1) / 2 pairs; with the planes m (m - 1) / 2 per element.
      const auto m = static_cast<int>(symmetry.orbits.size());
      EXPECT_EQ(partners, m * (m - 1) / 2 * symmetry.group_size()) << spec << " planes " << planes;
      partners = 0;
    }
  }
}

// The dense solve (LAPACK's zgetrf/zgetrs when built with one, else Eigen): the residual of A X = B to round-off
// on a random, well-conditioned complex system with several right-hand sides; NaN, not a crash, when singular.
TEST(Symmetry, DenseSolveResidualAndSingularMatrix) {
  const Eigen::Index n = 150;
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Random(n, n);
  A.diagonal().array() += 20.0;
  const Eigen::MatrixXcd B = Eigen::MatrixXcd::Random(n, 7), A0 = A;
  Eigen::MatrixXcd X = B;
  detail::lu_solve_in_place(A, X);
  EXPECT_LT((A0 * X - B).norm() / B.norm(), 1e-13);
  Eigen::MatrixXcd singular = Eigen::MatrixXcd::Zero(4, 4), rhs = Eigen::MatrixXcd::Ones(4, 1);
  singular(0, 0) = 1.0;
  detail::lu_solve_in_place(singular, rhs);
  EXPECT_FALSE(rhs.allFinite());
}

TEST(Symmetry, ModeStrings) {
  EXPECT_EQ(symmetry_mode_from_string("auto"), SymmetryMode::automatic);
  EXPECT_EQ(symmetry_mode_from_string(to_string(SymmetryMode::off)), SymmetryMode::off);
  EXPECT_THROW(symmetry_mode_from_string("yes"), InvalidArgument);
}

}  // namespace test_symmetry
}  // namespace nami::bem
