#include "nami/core/selection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "nami/core/check.hpp"

namespace nami {

// A histogram between the minimum and the maximum finds the bin holding rank k (the bin index is monotone in
// the value, so every lower bin holds only smaller values and every higher bin only larger ones), then only
// that bin's few values are selected among. For 2,304 samples this is several times faster than
// std::nth_element on the whole array, whose partitions mispredict every other branch. The passes are kept
// free of branches on the data: one for the range and finiteness, one for the bins (stored, and counted in
// four interleaved histograms, since neighbouring samples of a smooth record fall in the same bin and one
// counter would make each increment wait for the previous one), one gathering the chosen bin's values.
double kth_smallest(std::span<const double> values, std::size_t k) {
  if (values.empty()) throw InvalidArgument("kth_smallest: values must not be empty");
  const std::size_t n = values.size();
  if (k >= n) check::fail("k", "-", "< the number of values " + std::to_string(n), static_cast<double>(k));
  double lo = values[0], hi = values[0];
  bool finite = true;
  for (double x : values) {
    lo = x < lo ? x : lo;
    hi = x > hi ? x : hi;
    finite &= std::abs(x) <= std::numeric_limits<double>::max();
  }
  if (!finite) check::all_finite(values, "values", "-");  // names the first non-finite value
  if (!(hi > lo)) return lo;
  constexpr std::size_t bins = 1024;
  const double scale = static_cast<double>(bins) / (hi - lo);
  std::vector<std::uint16_t> bin_of(n);
  std::array<std::array<std::uint32_t, bins>, 4> counts{};
  std::size_t i = 0;
  auto bin = [&](double x) { return static_cast<std::uint16_t>(std::min<double>(bins - 1, (x - lo) * scale)); };
  for (; i + 4 <= n; i += 4)
    for (std::size_t lane = 0; lane < 4; ++lane) ++counts[lane][bin_of[i + lane] = bin(values[i + lane])];
  for (; i < n; ++i) ++counts[0][bin_of[i] = bin(values[i])];
  std::size_t chosen = 0, below = 0;
  auto count = [&](std::size_t b) { return std::size_t{counts[0][b]} + counts[1][b] + counts[2][b] + counts[3][b]; };
  while (below + count(chosen) <= k) below += count(chosen++);
  std::vector<double> members;
  members.reserve(count(chosen));
  for (std::size_t j = 0; j < n; ++j)
    if (bin_of[j] == chosen) members.push_back(values[j]);
  const auto kth = members.begin() + static_cast<std::ptrdiff_t>(k - below);
  std::nth_element(members.begin(), kth, members.end());
  return *kth;
}

double upper_median(std::span<const double> values) {
  return values.empty() ? 0.0 : kth_smallest(values, values.size() / 2);
}

}  // namespace nami
