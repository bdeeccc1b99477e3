#include "nami/core/selection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "nami/core/check.hpp"

namespace nami {

namespace selection {

// A histogram of `bins` bins between lo and hi (every value in [lo, hi]) finds the bin holding rank k (the bin
// index is monotone in the value, so every lower bin holds only smaller values and every higher bin only larger
// ones), then only that bin's few values are selected among. The bins are counted in four interleaved histograms,
// since neighbouring samples of a smooth record fall in the same bin and one counter would make each increment
// wait for the previous one.
template <std::size_t bins>
double by_histogram(std::span<const double> values, std::size_t k, double lo, double hi) {
  const std::size_t n = values.size();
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

}  // namespace selection

// Floyd & Rivest (1975): order statistics of a sample of 64 values bracket rank k; one pass, free of branches
// on the data, counts the values below the bracket and gathers those inside it (a quarter of them), and a
// 64-bin histogram of the bracket finds the few among which the k-th is selected. When the bracket misses rank k
// (a sample that misrepresents the data, 4 % of a record's medians) the histogram selection of the whole range
// decides. Either way the result is the exact k-th smallest. For the medians of 2,304-sample records this takes
// 0.65 of a 128-value sample with std::nth_element on the bracket, 0.3 of std::nth_element on a copy (whose
// partitions of a record's values mispredict), measured 2026-12-17.
double kth_smallest(std::span<const double> values, std::size_t k) {
  using namespace selection;
  if (values.empty()) throw InvalidArgument("kth_smallest: values must not be empty");
  const std::size_t n = values.size();
  if (k >= n) check::fail("k", "-", "< the number of values " + std::to_string(n), static_cast<double>(k));
  auto is_finite = [](double x) { return std::abs(x) <= std::numeric_limits<double>::max(); };
  constexpr std::size_t sample_size = 64, margin = 8;
  if (n >= 16 * sample_size) {
    std::array<double, sample_size> sample;
    bool finite = true;
    for (std::size_t j = 0; j < sample_size; ++j) {
      sample[j] = values[(2 * j + 1) * n / (2 * sample_size)];
      finite &= is_finite(sample[j]);
    }
    if (!finite) check::all_finite(values, "values", "-");  // before any comparison sorts a NaN
    const std::size_t rank = k * sample_size / n;
    const double inf = std::numeric_limits<double>::infinity();
    double lower = -inf, upper = inf;
    auto* rest = sample.begin();  // after selecting the lower bound, the upper one lies among the larger values
    if (rank >= margin) {
      rest = sample.begin() + static_cast<std::ptrdiff_t>(rank - margin);
      std::nth_element(sample.begin(), rest, sample.end());
      lower = *rest;
    }
    if (rank + margin < sample_size) {
      std::nth_element(rest, sample.begin() + static_cast<std::ptrdiff_t>(rank + margin), sample.end());
      upper = sample[rank + margin];
    }
    const std::unique_ptr<double[]> inside(new double[n]);  // uninitialised: only the gathered values are read
    std::size_t below = 0, count = 0;
    for (double x : values) {  // the finiteness check rides along: no pass of its own
      inside[count] = x;
      count += static_cast<std::size_t>(x >= lower) & static_cast<std::size_t>(x <= upper);
      below += static_cast<std::size_t>(x < lower);
      finite &= is_finite(x);
    }
    if (!finite) check::all_finite(values, "values", "-");  // names the first non-finite value
    if (k >= below && k < below + count) {
      const std::span<const double> bracket(inside.get(), count);
      if (lower > -inf && upper < inf && upper > lower) return by_histogram<64>(bracket, k - below, lower, upper);
      double* const kth = inside.get() + (k - below);
      std::nth_element(inside.get(), kth, inside.get() + count);
      return *kth;
    }
  }
  // The range in four lanes (a single running minimum waits on the previous comparison at every value).
  std::array<double, 4> low, high;
  low.fill(values[0]);
  high.fill(values[0]);
  bool finite = true;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4)
    for (std::size_t lane = 0; lane < 4; ++lane) {
      const double x = values[i + lane];
      low[lane] = x < low[lane] ? x : low[lane];
      high[lane] = x > high[lane] ? x : high[lane];
      finite &= is_finite(x);
    }
  for (; i < n; ++i) {
    low[0] = values[i] < low[0] ? values[i] : low[0];
    high[0] = values[i] > high[0] ? values[i] : high[0];
    finite &= is_finite(values[i]);
  }
  if (!finite) check::all_finite(values, "values", "-");
  const double lo = std::min(std::min(low[0], low[1]), std::min(low[2], low[3]));
  const double hi = std::max(std::max(high[0], high[1]), std::max(high[2], high[3]));
  if (!(hi > lo)) return lo;
  return by_histogram<1024>(values, k, lo, hi);
}

double upper_median(std::span<const double> values) {
  return values.empty() ? 0.0 : kth_smallest(values, values.size() / 2);
}

}  // namespace nami
