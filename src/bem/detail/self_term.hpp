// The self term of the normal-velocity equation, consistent with the flux identity of the discrete operator
// (docs/theory/panel_method.md, "The self term: flat panels on a curved hull").
//
// The field of a source sheet on a flat part of a closed surface sends exactly half its flux out through the
// rest of the surface: integral over S of dphi_j/dn dS = sigma_j A_j / 2 (principal value), for any closed
// surface, polyhedra with sharp edges included. With the free-surface image the closed surface is the double
// body (hull and its mirror image in z = 0; a submerged hull is closed by itself and its image's flux through it
// is zero), so the Rankine part 1/r + 1/r1 of the discrete operator should satisfy, column by column,
//     sum_i A_i K'_ij = A_j / 2,   K'_ij = -(1/4 pi) n_i . grad integral over panel j of (1/r + 1/r1) at x_i.
// The one-point (centroid) evaluation of the flux through the panels next to j misses part of it on a curved
// hull (the kinks between flat panels): a defect of order kappa s, the curvature times the panel size
// (ln 2 / 2 pi kappa s on a regular polygon), which is the constant-panel method's first-order error. The self
// term 1/2 + c_j with c_j = 1/2 - (1/A_j) sum_i A_i K'_ij restores the identity. On a flat face c_j comes from
// the receivers across the face's edges only (coplanar panels exchange no flux). At convex edges it was measured
// to help (a box's values at 500 panels as close as the flat term's at 8000), at sharp concave edges to hurt (a
// column on a pontoon: the heave added mass 30 % off), so SelfTerm::automatic takes the flat term on hulls with
// those (has_sharp_concave_edge). The wave part of G is smooth and not involved; c does not depend on the
// frequency.
#pragma once

#include <numbers>
#include <span>
#include <vector>

#include "nami/bem/mesh.hpp"
#include "rankine.hpp"

namespace nami::bem::detail {

/// c_j [-] for every hull panel (the mesh's panels in order), with the Rankine integrals of `zones`, on `threads`
/// threads; computed on the representatives of the hull's planes of symmetry and copied to their images.
std::vector<double> flux_consistent_self_terms(std::span<const Panel> hull, const RankineZones& zones, int threads);

/// True when two panels sharing an edge meet at a sharp concave (re-entrant) edge: their normals more than
/// `angle` [rad] apart and each panel's centroid on the fluid side of the other's plane (a column standing on a
/// pontoon). SelfTerm::automatic takes the flat self term on such hulls.
bool has_sharp_concave_edge(std::span<const Panel> hull, double angle = 0.25 * std::numbers::pi);

}  // namespace nami::bem::detail
