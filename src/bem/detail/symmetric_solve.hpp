// The panel method's linear system solved on the planes of symmetry of hull and lid
// (include/nami/bem/symmetry.hpp has the decomposition; the trivial symmetry is the plain dense solve).
#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>
#include <cstddef>
#include <functional>

#include "nami/bem/symmetry.hpp"

namespace nami::bem::detail {

/// Row i, column j of the whole mesh's matrices: K_ij (normal velocity at centroid i of a unit source density
/// on panel j, the jump included when i == j) and S_ij (potential; used only for hull rows i < hull panels).
struct Influence {
  std::complex<double> normal_velocity;
  std::complex<double> potential;
};
using InfluenceFunction = std::function<Influence(std::size_t i, std::size_t j)>;
/// A reciprocal pair of influences, (i, j) and (i2, j2), where panel i2's centroid is reflection * panel j's and
/// j2's is reflection * i's (reflection: the diagonal of the element of the symmetry group that relates them).
/// The wave part of the Green function is the same for both (G(x, xi) = G(xi, x) and G(S x, S xi) = G(x, xi)
/// when the wave part is taken at the centroids): one evaluation serves the two entries.
using ReciprocalInfluenceFunction =
    std::function<std::array<Influence, 2>(std::size_t i, std::size_t j, std::size_t i2, std::size_t j2, const Eigen::Vector3d& reflection)>;

struct SymmetricSolution {
  Eigen::MatrixXcd sigma;  ///< source strengths, (hull + lid panels, right-hand sides)
  Eigen::MatrixXcd phi;    ///< potentials S sigma at the hull's centroids, (hull panels, right-hand sides)
};

/// Solves K sigma = V (V: one column per right-hand side on all panels) and phi = S sigma with the |G| reduced
/// systems of `symmetry` (orbits over hull + lid, hull representatives first), assembled from `influence`
/// on `threads` threads (blocks of rows) and factorised in place (detail/dense_lu.hpp), the parts on parallel threads.
/// With `reciprocal`, each unordered pair of reduced rows (r, r') is evaluated once per group element
/// through it (filling K(r, g r') and K(r', g r)), the diagonal through `influence`.
SymmetricSolution solve_by_symmetry(const PanelSymmetry& symmetry, std::size_t hull_panels, const Eigen::MatrixXcd& V, int threads,
                                    const InfluenceFunction& influence, const ReciprocalInfluenceFunction& reciprocal = {});

}  // namespace nami::bem::detail
