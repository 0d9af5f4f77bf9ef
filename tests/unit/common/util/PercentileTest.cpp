// common/util/Percentile against values worked out by hand (and, for the linear ones, numpy.percentile's):
// both conventions, the ends, one value, integers and floats, infinities, and the inputs it refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "common/util/Percentile.hpp"
#include "tests/unit/support/ExpectThrow.hpp"

namespace thermolio::util {
namespace {

constexpr auto kLinear = PercentileMethod::kLinear;
constexpr auto kNearest = PercentileMethod::kNearest;
constexpr auto kLower = PercentileMethod::kLower;

TEST(Percentile, LinearInterpolatesBetweenOrderStatistics) {
  // Sorted 1 2 3 4: rank = pct / 100 * 3. numpy.percentile([4, 1, 3, 2], [0, 25, 50, 90, 100]) gives
  // 1, 1.75, 2.5, 3.7, 4.
  std::vector<double> v{4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(percentile(v, 0, kLinear), 1.0);
  EXPECT_DOUBLE_EQ(percentile(v, 25, kLinear), 1.75);
  EXPECT_DOUBLE_EQ(percentile(v, 50, kLinear), 2.5);  // the mean of the two middle values
  EXPECT_DOUBLE_EQ(percentile(v, 90, kLinear), 3.7);
  EXPECT_DOUBLE_EQ(percentile(v, 100, kLinear), 4.0);
  // 15 20 35 40 50 at 40: rank 1.6, 20 + 0.6 * (35 - 20) = 29.
  std::vector<double> w{50, 15, 40, 20, 35};
  EXPECT_DOUBLE_EQ(percentile(w, 40, kLinear), 29.0);
}

TEST(Percentile, NearestTakesTheOrderStatisticAtTheRoundedRankHalvesUp) {
  std::vector<double> v{4, 1, 3, 2};
  EXPECT_EQ(percentile(v, 0, kNearest), 1.0);
  EXPECT_EQ(percentile(v, 25, kNearest), 2.0);  // rank 0.75 -> 1
  EXPECT_EQ(percentile(v, 50, kNearest), 3.0);  // rank 1.5 -> 2: the upper middle value (numpy: 2)
  EXPECT_EQ(percentile(v, 16, kNearest), 1.0);  // rank 0.48 -> 0
  EXPECT_EQ(percentile(v, 100, kNearest), 4.0);
  std::vector<double> w{50, 15, 40, 20, 35};
  EXPECT_EQ(percentile(w, 40, kNearest), 35.0);  // rank 1.6 -> 2
  EXPECT_EQ(percentile(w, 50, kNearest), 35.0);  // odd count: the middle value
  // Two values at 50: rank 0.5 rounds up.
  std::vector<double> two{7, 3};
  EXPECT_EQ(percentile(two, 50, kNearest), 7.0);
}

TEST(Percentile, LowerTakesTheOrderStatisticBelowTheRank) {
  std::vector<double> v{4, 1, 3, 2};
  EXPECT_EQ(percentile(v, 50, kLower), 2.0);  // rank 1.5 -> 1
  EXPECT_EQ(percentile(v, 99, kLower), 3.0);  // rank 2.97 -> 2
  EXPECT_EQ(percentile(v, 100, kLower), 4.0);
  std::vector<double> w{50, 15, 40, 20, 35};
  EXPECT_EQ(percentile(w, 40, kLower), 20.0);  // rank 1.6 -> 1
}

TEST(Percentile, NearestAtFiftyIsTheValueAtHalfTheCount) {
  // The "values[n / 2] after nth_element" medians the callers had.
  for (std::size_t n = 1; n <= 12; ++n) {
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(static_cast<double>(n - 1 - i));  // n-1 .. 0
    EXPECT_EQ(percentile(v, 50, kNearest), static_cast<double>(n / 2)) << n;
  }
}

TEST(Percentile, OneValueIsEveryPercentile) {
  for (const double pct : {0.0, 0.5, 50.0, 99.5, 100.0}) {
    std::vector<float> v{-3.25f};
    EXPECT_EQ(percentile(v, pct, kLinear), -3.25) << pct;
    EXPECT_EQ(percentile(v, pct, kNearest), -3.25) << pct;
    EXPECT_EQ(percentile(v, pct, kLower), -3.25) << pct;
    EXPECT_EQ(sorted_percentile(v, pct, kLinear), -3.25) << pct;
  }
}

TEST(Percentile, ReorderedValuesGiveTheSameAnswersAgain) {
  std::vector<double> v{9, 1, 8, 2, 7, 3, 6, 4, 5, 0};
  const double p10 = percentile(v, 10, kLinear), p90 = percentile(v, 90, kLinear);
  EXPECT_DOUBLE_EQ(p10, 0.9);  // rank 0.9 between 0 and 1
  EXPECT_DOUBLE_EQ(p90, 8.1);  // rank 8.1 between 8 and 9
  EXPECT_DOUBLE_EQ(percentile(v, 10, kLinear), p10);
  std::sort(v.begin(), v.end());
  EXPECT_EQ(v, (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));  // the same values, only moved
}

TEST(Percentile, IntegersAndFloatsAreReadAsDoubles) {
  std::vector<std::uint16_t> dn{1000, 3000, 2000};
  EXPECT_DOUBLE_EQ(percentile(dn, 25, kLinear), 1500.0);
  EXPECT_EQ(percentile(dn, 50, kNearest), 2000.0);
  std::vector<float> f{0.1f, 0.2f};
  // Interpolated in double between the floats' exact values, not in float.
  EXPECT_EQ(percentile(f, 50, kLinear), double(0.1f) + 0.5 * (double(0.2f) - double(0.1f)));
}

TEST(Percentile, SortedInputGivesWhatSelectionGives) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(20.0, 5.0);
  for (const std::size_t n : {2u, 3u, 10u, 101u, 1000u}) {
    std::vector<double> values(n);
    for (double& x : values) x = normal(rng);
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    for (const double pct : {0.0, 0.5, 1.0, 5.0, 37.3, 50.0, 95.0, 99.5, 100.0}) {
      for (const auto method : {kLinear, kNearest, kLower}) {
        std::vector<double> copy = values;
        EXPECT_EQ(percentile(copy, pct, method), sorted_percentile(sorted, pct, method)) << n << " " << pct;
      }
    }
  }
}

TEST(Percentile, InfinitiesAreOrdinaryValues) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> v{kInf, 1.0, -kInf, 2.0};
  EXPECT_EQ(percentile(v, 0, kNearest), -kInf);
  EXPECT_EQ(percentile(v, 100, kLinear), kInf);
  EXPECT_DOUBLE_EQ(percentile(v, 50, kLinear), 1.5);
}

TEST(Percentile, RefusesNoValuesNaNAndPercentsOutsideTheRange) {
  std::vector<double> empty;
  test::expect_throw_naming([&] { percentile(empty, 50, kLinear); }, "no values");
  test::expect_throw_naming([&] { sorted_percentile(empty, 50, kNearest); }, "no values");
  std::vector<float> with_nan{1.0f, std::numeric_limits<float>::quiet_NaN(), 2.0f};
  test::expect_throw_naming([&] { percentile(with_nan, 50, kLinear); }, "NaN");
  std::vector<double> v{1, 2, 3};
  for (const double pct : {-0.1, 100.5, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROW(percentile(v, pct, kLinear), std::invalid_argument) << pct;
    EXPECT_THROW(sorted_percentile(v, pct, kNearest), std::invalid_argument) << pct;
  }
}

}  // namespace
}  // namespace thermolio::util
