// Private helper of bem/solver.cpp: the tangential gradient on the hull of a quantity known at the panels'
// centroids (the potential), by least squares over the panels that share a vertex with each panel.
//
// Why: the velocity of the source distribution evaluated at a centroid (the principal-value integral of
// grad G) carries a first-order error in the panel size on curved hulls, as the flat self term did
// (detail/self_term.hpp), and that error made the near-field drift converge at first order. With the flux self
// term the potential at the centroids converges at second order; its least-squares gradient, given the normal
// derivative, is exact for a linear potential on any hull (docs/theory/panel_method.md "The velocity on the hull").
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <utility>
#include <vector>

#include "nami/bem/mesh.hpp"

namespace nami::bem::detail {

/// grad_t f at a panel's centroid = sum over terms (j, w) of w (f_j - f_i) - normal_part df/dn: w [1/m] and
/// normal_part [-] in the panel's tangent plane. The known normal derivative (the boundary condition, for the
/// potential) takes out of the differences f_j - f_i what the neighbours' offsets along the normal contribute, which
/// on a curved hull would otherwise leave a first-order error: a linear f is then differentiated exactly on any
/// hull. Empty when the panel has no stencil.
struct SurfaceGradient {
  std::vector<std::pair<std::size_t, Eigen::Vector3d>> terms;
  Eigen::Vector3d normal_part = Eigen::Vector3d::Zero();
  [[nodiscard]] bool valid() const { return !terms.empty(); }
};

struct SurfaceGradients {
  std::vector<SurfaceGradient> panels;  ///< one stencil per hull panel
  bool sharp_edges = false;             ///< some panels sharing a vertex have normals more than 45 deg apart
};

/// The stencils of `hull`: neighbours are the panels sharing a vertex (check_mesh's vertex tolerance), least
/// squares weighted by 1/d^2 in the panel's tangent plane. Empty stencils: a panel with a neighbour whose normal is
/// more than 45 deg from its own (next to a sharp edge, where the flow is singular and a one-sided fit of the
/// potential was measured worse than the sources' velocity: docs/verification.md "The velocity on the hull"), and
/// a panel whose neighbours' offsets do not span the plane (fewer than two, or a ratio of the normal matrix's
/// eigenvalues below 1e-3). The solver evaluates those panels' velocity from the source distribution.
SurfaceGradients surface_gradients(const std::vector<Panel>& hull);

}  // namespace nami::bem::detail
