// Planes of symmetry of a mesh and the panel method's system solved on them (include/nami/bem/symmetry.hpp).
#include "nami/bem/symmetry.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <unordered_map>

#include "detail/dense_lu.hpp"
#include "detail/symmetric_solve.hpp"
#include "detail/threads.hpp"
#include "nami/core/check.hpp"

namespace nami::bem {

namespace symmetry {

// Centroids hashed on a grid of cells `cell` [m] wide, to find a panel near a point in O(1).
class CentroidIndex {
 public:
  CentroidIndex(const std::vector<PanelGeometry>& geometry, double cell) : geometry_(geometry), cell_(cell) {
    for (std::size_t i = 0; i < geometry.size(); ++i) cells_[key(cell_of(geometry[i].centroid))].push_back(i);
  }
  // The panel whose centroid lies within `tolerance` [m] of x and whose normal is within 1e-6 of n, or npos.
  [[nodiscard]] std::size_t find(const Eigen::Vector3d& x, const Eigen::Vector3d& n, double area, double tolerance) const {
    const auto c = cell_of(x);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (std::size_t j : it->second) {
            const auto& g = geometry_[j];
            if ((g.centroid - x).norm() <= tolerance && (g.normal - n).norm() <= 1e-6 && std::abs(g.area - area) <= 1e-6 * area) return j;
          }
        }
    return npos;
  }
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

 private:
  [[nodiscard]] std::array<long, 3> cell_of(const Eigen::Vector3d& x) const {
    return {std::lround(x.x() / cell_), std::lround(x.y() / cell_), std::lround(x.z() / cell_)};
  }
  static std::size_t key(const std::array<long, 3>& c) {
    std::size_t h = 1469598103934665603ull;
    for (long v : c) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
    return h;
  }
  const std::vector<PanelGeometry>& geometry_;
  double cell_;
  std::unordered_map<std::size_t, std::vector<std::size_t>> cells_;
};

// The image of every panel in a plane (mirror: the diagonal of the reflection), or empty when some panel has
// none or is its own image.
std::vector<std::size_t> images(const std::vector<PanelGeometry>& geometry, const CentroidIndex& index, const Eigen::Vector3d& mirror,
                                double tolerance) {
  std::vector<std::size_t> out(geometry.size());
  for (std::size_t i = 0; i < geometry.size(); ++i) {
    const auto& g = geometry[i];
    const Eigen::Vector3d c = mirror.cwiseProduct(g.centroid), n = mirror.cwiseProduct(g.normal);
    out[i] = index.find(c, n, g.area, tolerance);
    if (out[i] == CentroidIndex::npos || out[i] == i) return {};
  }
  return out;
}

}  // namespace symmetry

std::string_view to_string(SymmetryMode mode) { return mode == SymmetryMode::off ? "off" : "auto"; }

SymmetryMode symmetry_mode_from_string(std::string_view text) {
  if (text == "auto") return SymmetryMode::automatic;
  if (text == "off") return SymmetryMode::off;
  check::fail("symmetry", "-", "auto or off", text);
}

double PanelSymmetry::character(int part, int element) const { return std::popcount(static_cast<unsigned>(part & element)) % 2 ? -1.0 : 1.0; }

PanelSymmetry find_symmetry(std::span<const Panel> panels, bool allow_x, bool allow_y, double tolerance) {
  using namespace symmetry;
  std::vector<PanelGeometry> geometry;
  geometry.reserve(panels.size());
  double scale = 0.0;
  for (const auto& p : panels) {
    geometry.push_back(panel_geometry(p));
    scale = std::max(scale, geometry.back().centroid.norm());
  }
  const double tol = tolerance * std::max(scale, 1e-300);
  PanelSymmetry out;
  std::vector<std::size_t> sy, sx;
  if (!panels.empty()) {
    const CentroidIndex index(geometry, 100.0 * tol);
    if (allow_y) sy = images(geometry, index, {1, -1, 1}, tol);
    if (allow_x) sx = images(geometry, index, {-1, 1, 1}, tol);
  }
  out.y_plane = !sy.empty();
  out.x_plane = !sx.empty();
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const auto& c = geometry[i].centroid;
    if ((out.y_plane && !(c.y() > 0)) || (out.x_plane && !(c.x() > 0))) continue;
    std::array<std::size_t, 4> orbit{i, i, i, i};
    if (out.y_plane && out.x_plane) orbit = {i, sy[i], sx[i], sx[sy[i]]};
    else if (out.y_plane) orbit[1] = sy[i];
    else if (out.x_plane) orbit[1] = sx[i];
    out.orbits.push_back(orbit);
  }
  return out;
}

PanelSymmetry find_symmetry(std::span<const Panel> hull, std::span<const Panel> lid, bool allow_x, bool allow_y) {
  PanelSymmetry h = find_symmetry(hull, allow_x, allow_y);
  if (lid.empty()) return h;
  const PanelSymmetry l = find_symmetry(lid, h.x_plane, h.y_plane);
  if (l.x_plane != h.x_plane || l.y_plane != h.y_plane) h = find_symmetry(hull, l.x_plane, l.y_plane);
  for (auto orbit : l.orbits) {
    for (auto& i : orbit) i += hull.size();
    h.orbits.push_back(orbit);
  }
  return h;
}

namespace detail {

SymmetricSolution solve_by_symmetry(const PanelSymmetry& symmetry, std::size_t hull_panels, const Eigen::MatrixXcd& V, int threads,
                                    const InfluenceFunction& influence, const ReciprocalInfluenceFunction& reciprocal) {
  const int parts = symmetry.group_size();
  const auto& orbits = symmetry.orbits;
  const auto m = static_cast<Eigen::Index>(orbits.size());
  const auto mh = static_cast<Eigen::Index>(std::count_if(orbits.begin(), orbits.end(), [&](const auto& o) { return o[0] < hull_panels; }));
  const Eigen::Index columns = V.cols();
  std::array<std::array<double, 4>, 4> chi{};  // chi[p][g] = character(p, g)
  std::array<Eigen::Vector3d, 4> reflection;    // the diagonal of element g: e, S_y, S_x, S_x S_y (those present)
  for (int p = 0; p < parts; ++p)
    for (int g = 0; g < parts; ++g) chi[p][g] = symmetry.character(p, g);
  {
    int g = 0;
    reflection[g++] = {1, 1, 1};
    if (symmetry.y_plane) reflection[g++] = {1, -1, 1};
    if (symmetry.x_plane) reflection[g++] = {-1, 1, 1};
    if (symmetry.y_plane && symmetry.x_plane) reflection[g++] = {-1, -1, 1};
  }
  std::vector<Eigen::MatrixXcd> K(parts, Eigen::MatrixXcd(m, m)), S(parts, Eigen::MatrixXcd(mh, m));
  // K_chi(r, r') = sum_g chi(g) K(r, g r'), and S_chi likewise.
  auto store = [&](Eigen::Index row, Eigen::Index c, const std::array<Influence, 4>& terms) {
    for (int p = 0; p < parts; ++p) {
      std::complex<double> k = 0.0, s = 0.0;
      for (int g = 0; g < parts; ++g) {
        k += chi[p][g] * terms[g].normal_velocity;
        s += chi[p][g] * terms[g].potential;
      }
      K[p](row, c) = k;
      if (row < mh) S[p](row, c) = s;
    }
  };
  // Blocks of `block` consecutive rows interleaved over the threads (the rows' lengths shrink with reciprocity:
  // interleaving balances them). Within a block, column by column: the block's entries of column c are contiguous
  // (column-major), and the mirrored entries (c, r) of consecutive c share cache lines; row by row, each write
  // would touch a new line (a third of the assembly's time at 4,000 panels). With reciprocity row r fills (r, c)
  // and (c, r) for c >= r only, so two threads never write the same entry.
  constexpr Eigen::Index block = 16;
  const auto blocks = static_cast<std::size_t>((m + block - 1) / block);
  run_in_threads(blocks, threads, [&](std::size_t b) {
    const Eigen::Index first = static_cast<Eigen::Index>(b) * block, last = std::min(m, first + block);
    std::array<Influence, 4> terms, swapped;
    for (Eigen::Index c = reciprocal ? first : 0; c < m; ++c)
      for (Eigen::Index row = first; row < std::min(last, reciprocal ? c + 1 : last); ++row) {
        const std::size_t i = orbits[static_cast<std::size_t>(row)][0];
        if (!reciprocal || c == row) {
          for (int g = 0; g < parts; ++g) terms[g] = influence(i, orbits[c][g]);
          store(row, c, terms);
          continue;
        }
        for (int g = 0; g < parts; ++g) {
          const auto both = reciprocal(i, orbits[c][g], orbits[c][0], orbits[static_cast<std::size_t>(row)][g], reflection[g]);
          terms[g] = both[0];
          swapped[g] = both[1];
        }
        store(row, c, terms);
        store(c, row, swapped);
      }
  });
  SymmetricSolution out{Eigen::MatrixXcd::Zero(V.rows(), columns), Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(hull_panels), columns)};
  std::vector<Eigen::MatrixXcd> sigma(parts), phi(parts);
  // The parts on parallel threads, each LU on one LAPACK thread: OpenBLAS's threaded LU rounds differently with
  // each thread count, and the results must not depend on `threads` (tests/cpp/bem/test_solver.cpp).
  const LapackThreads lapack_threads(1);
  run_in_threads(static_cast<std::size_t>(parts), threads, [&](std::size_t p) {
    // V_chi(r) = (1/|G|) sum_g chi(g) V(g r).
    Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(m, columns);
    for (Eigen::Index r = 0; r < m; ++r)
      for (int g = 0; g < parts; ++g)
        rhs.row(r) += (chi[p][g] / parts) * V.row(static_cast<Eigen::Index>(orbits[r][g]));
    lu_solve_in_place(K[p], rhs);  // K[p] now holds the factors, rhs the solution
    sigma[p] = std::move(rhs);
    phi[p] = S[p] * sigma[p];
  });
  // sigma(g r) = sum_chi chi(g) sigma_chi(r), and phi likewise.
  for (int p = 0; p < parts; ++p)
    for (Eigen::Index r = 0; r < m; ++r)
      for (int g = 0; g < parts; ++g) {
        const auto i = static_cast<Eigen::Index>(orbits[r][g]);
        out.sigma.row(i) += chi[p][g] * sigma[p].row(r);
        if (r < mh) out.phi.row(i) += chi[p][g] * phi[p].row(r);
      }
  return out;
}

}  // namespace detail

}  // namespace nami::bem
