// The least-squares tangential gradient on the hull (src/bem/detail/surface_gradient.hpp) that gives the near-field
// drift its velocity: exact for a linear function (given its normal derivative) on flat faces and on a sphere,
// converging on a sphere for a smooth function, and no stencil next to sharp edges.
#include <gtest/gtest.h>

#include <cmath>

#include "bem/detail/surface_gradient.hpp"
#include "nami/bem/body_mesh.hpp"

namespace nami::bem {
namespace {

// The largest and the root-mean-square error of the stencils' gradient of f = a . x against the tangential part
// of a, over the panels with a stencil; counts the panels without one.
struct GradientError {
  double largest = 0.0, rms = 0.0;
  std::size_t without = 0;
};

// f(x) with its gradient: the stencil's tangential gradient (given the exact normal derivative) against the exact one.
template <class F, class Gradient>
GradientError gradient_error(const Mesh& mesh, const F& f, const Gradient& gradient) {
  const auto stencils = detail::surface_gradients(mesh.panels);
  const auto geometry = mesh.geometry();
  GradientError e;
  std::size_t with = 0;
  double scale = 0.0;
  for (const auto& g : geometry) scale = std::max(scale, gradient(g.centroid).norm());
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const auto& s = stencils.panels[i];
    if (!s.valid()) {
      ++e.without;
      continue;
    }
    const Eigen::Vector3d& x = geometry[i].centroid;
    const Eigen::Vector3d& n = geometry[i].normal;
    const Eigen::Vector3d exact = gradient(x);
    Eigen::Vector3d g = -s.normal_part * n.dot(exact);
    for (const auto& [j, w] : s.terms) g += w * (f(geometry[j].centroid) - f(x));
    const double error = (g - (exact - n * n.dot(exact))).norm() / scale;
    e.largest = std::max(e.largest, error);
    e.rms += error * error;
    ++with;
  }
  e.rms = std::sqrt(e.rms / static_cast<double>(with));
  return e;
}

GradientError linear_function_error(const Mesh& mesh, const Eigen::Vector3d& a) {
  return gradient_error(mesh, [&](const Eigen::Vector3d& x) { return a.dot(x); }, [&](const Eigen::Vector3d&) { return a; });
}

TEST(SurfaceGradient, LinearFunctionOnABoxsFacesIsExactAndEdgesHaveNoStencil) {
  const auto mesh = mesh_shape("box:4,2,1", 0.25, 0.0);
  const auto stencils = detail::surface_gradients(mesh.panels);
  EXPECT_TRUE(stencils.sharp_edges);
  const auto e = linear_function_error(mesh, {0.3, -1.2, 0.7});
  EXPECT_LT(e.largest, 1e-12);
  // The panels along the box's edges (a ring of each face) keep the sources' velocity.
  EXPECT_GT(e.without, 0u);
  EXPECT_LT(e.without, mesh.size() / 2);
}

TEST(SurfaceGradient, SphereHasNoSharpEdgeLinearIsExactAndSmoothConverges) {
  std::vector<GradientError> linear, smooth;
  for (int level : {1, 2, 4}) {
    const auto mesh = mesh_sphere(1.0, Eigen::Vector3d(0, 0, -3), 8 * level, 16 * level);
    EXPECT_FALSE(detail::surface_gradients(mesh.panels).sharp_edges);
    linear.push_back(linear_function_error(mesh, {0.2, -0.4, 1.0}));
    EXPECT_EQ(linear.back().without, 0u);
    smooth.push_back(gradient_error(
        mesh, [](const Eigen::Vector3d& x) { return std::exp(x.z()) * std::cos(2.0 * x.x()) + x.x() * x.y(); },
        [](const Eigen::Vector3d& x) {
          return Eigen::Vector3d(-2.0 * std::exp(x.z()) * std::sin(2.0 * x.x()) + x.y(), x.x(), std::exp(x.z()) * std::cos(2.0 * x.x()));
        }));
  }
  // Measured: linear 1.2e-15, 4.1e-15, 1.8e-14 (exact: the normal derivative takes out the neighbours' offsets along
  // the normal); f = e^z cos 2x + x y, relative to its largest gradient: rms 7.22e-2, 2.55e-2, 8.69e-3 (2.8 and 2.9 per
  // halving, order 1.5), largest 0.128, 0.072, 0.040 (1.8 per halving: the triangle fans at the poles, whose stencils
  // are lopsided). Bounds: exact to round-off; the measured ratios less a tenth.
  for (std::size_t m = 0; m < smooth.size(); ++m) {
    EXPECT_LT(linear[m].largest, 1e-13);
    if (m == 0) continue;
    EXPECT_GT(smooth[m - 1].rms / smooth[m].rms, 2.5) << m;
    EXPECT_GT(smooth[m - 1].largest / smooth[m].largest, 1.6) << m;
  }
  EXPECT_LT(smooth.back().rms, 0.0096);
}

}  // namespace
}  // namespace nami::bem
