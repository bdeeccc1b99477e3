// kth_smallest / upper_median against a full sort (the definition): random, many ties, one huge outlier,
// constant, two values, one value, and a record with a regular comb of outliers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "nami/core/error.hpp"
#include "nami/core/selection.hpp"

namespace test_selection {

double sorted_kth(std::vector<double> v, std::size_t k) {
  std::sort(v.begin(), v.end());
  return v[k];
}

std::vector<std::vector<double>> cases() {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<std::vector<double>> out;
  std::vector<double> random(2304), ties(2304), outlier(2305);
  for (double& v : random) v = normal(rng);
  for (double& v : ties) v = std::round(4.0 * normal(rng)) / 4.0;
  for (double& v : outlier) v = 1e-3 * normal(rng);
  outlier[17] = 1e12;
  out.push_back(random);
  out.push_back(ties);
  out.push_back(outlier);
  std::vector<double> misleading(3000);
  for (double& v : misleading) v = normal(rng);
  // Huge values at the positions of kth_smallest's systematic sample (64 values; 128 before): the bracket the
  // sample gives misses every rank, and the whole-range histogram must decide.
  for (std::size_t j = 0; j < 64; ++j) misleading[(2 * j + 1) * misleading.size() / 128] = 1e6 + static_cast<double>(j);
  for (std::size_t j = 0; j < 128; ++j) misleading[(2 * j + 1) * misleading.size() / 256] = 2e6 + static_cast<double>(j);
  out.push_back(misleading);
  out.push_back(std::vector<double>(100, 3.5));
  out.push_back({2.0, -1.0});
  out.push_back({5.0});
  return out;
}

}  // namespace test_selection

TEST(Selection, KthSmallestEqualsTheSortedValue) {
  using namespace test_selection;
  for (const auto& v : cases())
    for (std::size_t k : {std::size_t{0}, v.size() / 4, v.size() / 2, v.size() - 1})
      EXPECT_EQ(nami::kth_smallest(v, k), sorted_kth(v, k)) << "n = " << v.size() << ", k = " << k;
}

TEST(Selection, EveryRankOfALongRecord) {
  using namespace test_selection;
  for (std::size_t c : {0, 1, 3}) {
    const auto v = cases()[c];
    for (std::size_t k = 0; k < v.size(); k += 7) ASSERT_EQ(nami::kth_smallest(v, k), sorted_kth(v, k)) << "case " << c << ", k = " << k;
  }
}

TEST(Selection, UpperMedian) {
  using namespace test_selection;
  for (const auto& v : cases()) EXPECT_EQ(nami::upper_median(v), sorted_kth(v, v.size() / 2));
  EXPECT_EQ(nami::upper_median(std::vector<double>{1.0, 2.0, 3.0, 4.0}), 3.0);
  EXPECT_EQ(nami::upper_median(std::vector<double>{}), 0.0);
}

TEST(Selection, RejectsBadInput) {
  EXPECT_THROW(nami::kth_smallest(std::vector<double>{}, 0), nami::InvalidArgument);
  EXPECT_THROW(nami::kth_smallest(std::vector<double>{1.0, 2.0}, 2), nami::InvalidArgument);
  EXPECT_THROW(nami::kth_smallest(std::vector<double>{1.0, std::nan("")}, 0), nami::InvalidArgument);
  std::vector<double> long_record(2304, 1.0);
  for (std::size_t at : {std::size_t{9}, std::size_t{10}, std::size_t{2303}}) {  // a sampled position (9) and others
    auto v = long_record;
    v[at] = at == 10 ? HUGE_VAL : std::nan("");
    EXPECT_THROW(nami::kth_smallest(v, 1152), nami::InvalidArgument) << at;
  }
}
