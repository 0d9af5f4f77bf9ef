// PointMoments against the two-pass mean and covariance, also far from the origin (the reason it
// accumulates about the first point).
#include <gtest/gtest.h>

#include <random>

#include "common/geometry/PointMoments.hpp"
#include "tests/unit/support/PointSets.hpp"

namespace thermolio::geometry {
namespace {

TEST(PointMoments, MatchesTwoPassMeanAndCovarianceFarFromTheOrigin) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 0.01);
  for (const double far : {0.0, 1e5}) {
    std::vector<Eigen::Vector3d> points;
    PointMoments m;
    for (int i = 0; i < 50; ++i) {
      points.emplace_back(far + 3 * g(rng), -far + g(rng), 2.0 + 0.1 * g(rng));
      m.add(points.back());
    }
    const auto [mean, cov] = test::two_pass_moments(points);
    EXPECT_EQ(m.count(), 50u);
    EXPECT_LT((m.mean() - mean).norm(), 1e-9 * (1 + far));
    // 1e-6 of the smallest variance (1e-6 m^2): far coordinates must not wash out the spread.
    EXPECT_LT((m.covariance() - cov).cwiseAbs().maxCoeff(), 1e-12) << "at " << far;
  }
}

}  // namespace
}  // namespace thermolio::geometry
