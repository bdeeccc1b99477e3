// A position key for matching the vertices of different panels: coordinates rounded to a tolerance [m].
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <tuple>

namespace nami::bem::detail {

using VertexKey = std::tuple<long long, long long, long long>;

/// The tolerance check_mesh matches vertices with, for panels of `mean_area` [m^2]: 1e-6 of the mean panel size [m].
inline double vertex_tolerance(double mean_area) { return 1e-6 * std::sqrt(mean_area); }

inline VertexKey vertex_key(const Eigen::Vector3d& x, double tolerance) {
  return {std::llround(x.x() / tolerance), std::llround(x.y() / tolerance), std::llround(x.z() / tolerance)};
}

}  // namespace nami::bem::detail
