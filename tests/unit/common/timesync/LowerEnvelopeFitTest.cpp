// fit_lower_envelope: the LP line below all points (Moon et al. 1999).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "common/timesync/LowerEnvelopeFit.hpp"

namespace thermolio::timesync {
namespace {

TEST(LowerEnvelopeFit, OnePointGivesAFlatLineThroughIt) {
  const std::vector<EnvelopePoint> points{{3.0, 7.0}};
  const EnvelopeLine line = fit_lower_envelope(points, 1e-3);
  EXPECT_EQ(line.slope, 0.0);
  EXPECT_EQ(line.at(3.0), 7.0);
  EXPECT_EQ(line.residual_rms, 0.0);
}

TEST(LowerEnvelopeFit, PositiveNoiseDoesNotMoveTheLineOffTheLowestPoints) {
  std::mt19937_64 rng(7);
  std::exponential_distribution<double> delay(1.0);
  std::vector<EnvelopePoint> points;
  for (int i = 0; i < 100; ++i) {
    const double x = i;
    // Every tenth point sits exactly on the true line y = 2 + 0.01 x; the others are above it.
    const double y = 2.0 + 0.01 * x + (i % 10 == 0 ? 0.0 : 0.1 + delay(rng));
    points.push_back({x, y});
  }
  const EnvelopeLine line = fit_lower_envelope(points, 1.0);
  EXPECT_NEAR(line.slope, 0.01, 1e-12);
  EXPECT_NEAR(line.intercept, 2.0, 1e-10);
  EXPECT_FALSE(line.slope_limited);
  EXPECT_NEAR(line.x_mean, 49.5, 1e-12);
  for (const EnvelopePoint& p : points) EXPECT_GE(p.y - line.at(p.x), -1e-12);
}

TEST(LowerEnvelopeFit, SlopeBeyondTheBoundIsConstrainedAndReported) {
  const std::vector<EnvelopePoint> points{{0, 0}, {1, 1}, {2, 2}};
  const EnvelopeLine line = fit_lower_envelope(points, 0.5);
  EXPECT_TRUE(line.slope_limited);
  EXPECT_EQ(line.slope, 0.5);
  // The highest line of slope 0.5 still below all three points touches the first one.
  EXPECT_DOUBLE_EQ(line.intercept, 0.0);
}

}  // namespace
}  // namespace thermolio::timesync
