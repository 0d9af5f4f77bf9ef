// The ziggurat normal generator against the normal distribution itself: moments, the Kolmogorov-Smirnov
// distance to Phi, the tails (including beyond the ziggurat's base layer, where a separate code path
// draws), and seeded replay.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/thermal/FastGaussian.hpp"

namespace thermolio::sim {
namespace {

TEST(FastGaussian, IsStandardNormal) {
  FastGaussian g(42);
  const int n = 1'000'000;
  std::vector<double> x(n);
  for (double& v : x) v = g.next();
  double mean = 0, m2 = 0, m4 = 0;
  for (double v : x) mean += v;
  mean /= n;
  for (double v : x) m2 += (v - mean) * (v - mean), m4 += std::pow(v - mean, 4);
  m2 /= n;
  m4 /= n;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(m2, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m4 / (m2 * m2), 3.0, 5.0 * std::sqrt(24.0 / n));

  auto fraction_beyond = [&](double a) {
    return std::count_if(x.begin(), x.end(), [a](double v) { return std::abs(v) > a; }) / double(n);
  };
  for (double a : {1.0, 2.0, 3.0, 3.442619855899, 4.0}) {
    const double p = std::erfc(a / std::sqrt(2.0));
    EXPECT_NEAR(fraction_beyond(a), p, 5.0 * std::sqrt(p / n) + 1e-6) << a;
  }

  // Kolmogorov-Smirnov distance; the 0.1 % critical value is 1.95 / sqrt(n).
  std::sort(x.begin(), x.end());
  double d = 0.0;
  for (int i = 0; i < n; i += 7) {
    const double cdf = 0.5 * std::erfc(-x[i] / std::sqrt(2.0));
    d = std::max({d, std::abs(cdf - double(i) / n), std::abs(cdf - double(i + 1) / n)});
  }
  EXPECT_LT(d, 1.95 / std::sqrt(n));
}

TEST(FastGaussian, SameSeedSameSequence) {
  FastGaussian a(7), b(7), c(8);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const double va = a.next();
    EXPECT_EQ(va, b.next());
    differ += va != c.next();
  }
  EXPECT_GT(differ, 990);
}

}  // namespace
}  // namespace thermolio::sim
