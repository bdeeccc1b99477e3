// The flux-consistent self term of the panel method (src/bem/detail/self_term.hpp): the identity it restores, and the
// first-order error of the flat self term it removes, on a uniform source over a sphere (a closed form: the exterior
// normal velocity of a uniform source density sigma on a sphere is sigma, the interior one 0, so the principal value
// of the normal velocity is sigma / 2 at every point).
#include <cmath>
#include <numbers>

#include "bem/detail/rankine.hpp"
#include "bem/detail/self_term.hpp"
#include "nami/bem/body_mesh.hpp"
#include "nami_testing.hpp"

namespace nami::bem::detail {
namespace test_self_term {

constexpr double quarter_pi_inverse = 1.0 / (4.0 * std::numbers::pi);

// K'_ij without the jump: -(1/4 pi) n_i . grad integral over panel j of 1/r + 1/r1 at centroid i (exact integrals).
double normal_velocity(const std::vector<PanelData>& panels, const std::vector<PanelData>& images, std::size_t i, std::size_t j) {
  const auto& g = panels[i].geometry;
  const auto direct = rankine_exact(panels[j], g.centroid, i == j);
  const auto mirror = rankine_exact(images[j], g.centroid);
  return -quarter_pi_inverse * g.normal.dot(direct.gradient + mirror.gradient);
}

struct Prepared {
  Mesh mesh;
  std::vector<PanelData> panels, images;
  std::vector<double> c;
};
Prepared prepare(Mesh mesh) {
  Prepared p{std::move(mesh), {}, {}, {}};
  for (const auto& panel : p.mesh.panels) {
    p.panels.push_back(panel_data(panel));
    p.images.push_back(panel_data(mirrored_in_free_surface(panel)));
  }
  p.c = flux_consistent_self_terms(p.mesh.panels, RankineZones{1e9, 1e9}, 2);  // exact integrals, as here
  return p;
}

// Column by column, sum_i A_i (K'_ij + c_j delta_ij) = A_j / 2: on a submerged sphere (its image's flux through it
// is zero) and a floating hemisphere (closed by its image), both with two planes of symmetry (c copied to images).
TEST(SelfTerm, RestoresTheFluxIdentityColumnByColumn) {
  for (auto mesh : {mesh_sphere(1.0, {0, 0, -3}, 8, 16), mesh_hemisphere(1.0, 4, 16)}) {
    const auto p = prepare(std::move(mesh));
    for (std::size_t j = 0; j < p.panels.size(); ++j) {
      double flux = p.panels[j].geometry.area * p.c[j];
      for (std::size_t i = 0; i < p.panels.size(); ++i) flux += p.panels[i].geometry.area * normal_velocity(p.panels, p.images, i, j);
      EXPECT_NEAR(flux / p.panels[j].geometry.area, 0.5, 1e-12) << "panel " << j;
    }
  }
}

// The principal value of a uniform source on a deeply submerged sphere, row by row. The flat self term leaves the
// first-order defect ln 2 / (2 pi) kappa s of flat panels (area-weighted rms measured 4.5e-2 at n_theta = 12, 2.4e-2
// at 24); the flux self term a second-order one (rms 3.9e-3 and 1.2e-3; largest within 0.7 a of the equator 1.9e-3 and
// 4.6e-4). Near the poles, whose fans of thin triangles make the mesh far from uniform, the column identity and the
// row defect part: the largest defect there falls at first order (at n_theta = 16 and 32: 1.6e-2, 8.7e-3), on a small
// share of the area. Bounds: the measured values at n_theta = 24 plus a tenth, and the orders.
TEST(SelfTerm, RemovesTheFirstOrderDefectOfAUniformSourceOnASphere) {
  double previous[3] = {0, 0, 0};
  for (int n : {12, 24}) {
    const double z_centre = -50.0;
    const auto p = prepare(mesh_sphere(1.0, {0, 0, z_centre}, n, 2 * n));
    double flat = 0.0, flux = 0.0, area = 0.0, band = 0.0;
    for (std::size_t i = 0; i < p.panels.size(); ++i) {
      double pv = 0.0;
      for (std::size_t j = 0; j < p.panels.size(); ++j) pv += normal_velocity(p.panels, p.images, i, j);
      const double a = p.panels[i].geometry.area;
      flat += a * std::pow(pv - 0.5, 2);
      flux += a * std::pow(pv + p.c[i] - 0.5, 2);
      area += a;
      if (std::abs(p.panels[i].geometry.centroid.z() - z_centre) < 0.7) band = std::max(band, std::abs(pv + p.c[i] - 0.5));
    }
    const double now[3] = {std::sqrt(flat / area), std::sqrt(flux / area), band};
    if (n == 24) {
      EXPECT_GT(previous[0] / now[0], 1.6);  // first order: 2
      EXPECT_LT(previous[0] / now[0], 2.4);
      EXPECT_GT(previous[1] / now[1], 3.0);  // second order: 4
      EXPECT_GT(previous[2] / now[2], 3.0);
      EXPECT_LT(now[1], 1.32e-3);
      EXPECT_LT(now[2], 5.1e-4);
    }
    EXPECT_LT(now[1], 0.1 * now[0]);
    std::copy(now, now + 3, previous);
  }
}

}  // namespace test_self_term
}  // namespace nami::bem::detail

namespace nami::bem::detail {
namespace test_self_term {

// SelfTerm::automatic takes the flux term on convex-edged hulls and the flat one where a column stands on a pontoon
// (the re-entrant edge where the flux term was measured wrong: docs/verification.md "The self term").
TEST(SelfTerm, ConcaveEdgesAreFound) {
  EXPECT_FALSE(has_sharp_concave_edge(mesh_sphere(1.0, {0, 0, -3}, 8, 16).panels));
  EXPECT_FALSE(has_sharp_concave_edge(mesh_hemisphere(1.0, 4, 16).panels));
  EXPECT_FALSE(has_sharp_concave_edge(mesh_shape("cylinder:1,0.5", 0.2).panels));
  EXPECT_FALSE(has_sharp_concave_edge(mesh_shape("box:4,2,1", 0.5).panels));
  hydro::Body body;
  body.boxes.push_back({"pontoon", 1.0, 0.5, 0.0, 8.0, 4.0, 2.0});
  body.cylinders.push_back({"column", 3.0, 1.0, 2.0, 2.0, 4.0});
  EXPECT_TRUE(has_sharp_concave_edge(mesh_body(body, 4.0, {1.0}).panels));
}

}  // namespace test_self_term
}  // namespace nami::bem::detail
