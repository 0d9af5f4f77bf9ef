// lio::fit_plane, the LIO's choice of common/geometry's plane fit (Newton solver, float points, the FAST-LIO
// point-distance test, degeneracy at a spread ratio of 1e-4; geometry's own options and solvers:
// tests/unit/common/geometry): against known planes with noise, also 2 km from the origin, and its
// refusals: a bent (two-plane) set, collinear and too few points, and degeneracy exactly at its threshold.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "common/lio/PlaneFit.hpp"
#include "tests/unit/support/PointSets.hpp"

namespace thermolio::lio {
namespace {

// test::plane_patch in the float points the LIO fits (centre: the plane's foot point).
std::vector<Eigen::Vector3f> patch(const Eigen::Vector3d& normal, const Eigen::Vector3d& centre,
                                   double half_m, double sigma_m, int n, unsigned seed) {
  std::vector<Eigen::Vector3f> pts;
  for (const Eigen::Vector3d& p : test::plane_patch(normal, centre, half_m, sigma_m, n, seed))
    pts.push_back(p.cast<float>());
  return pts;
}

TEST(PlaneFit, RecoversKnownPlanesUnderNoise) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d normal = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    // Far from the origin too (a map 2 km away): the fit must not lose the patch to float cancellation.
    const Eigen::Vector3d centre = Eigen::Vector3d(g(rng), g(rng), g(rng)) * (trial < 100 ? 10.0 : 2000.0);
    const auto pts = patch(normal, centre, 0.5, 0.002, 5, trial);
    const auto plane = fit_plane(pts, 0.1f);
    ASSERT_TRUE(plane.has_value()) << trial;
    EXPECT_NEAR(plane->normal.norm(), 1.0f, 1e-5f);
    // 5 points of a 1 m patch with 2 mm noise: the normal is within ~1 deg.
    const double cos_angle = std::abs(plane->normal.cast<double>().dot(normal));
    EXPECT_GT(cos_angle, std::cos(2.0 * M_PI / 180)) << trial;
    // The plane passes through the true foot point (within noise), whichever sign the normal has.
    EXPECT_NEAR(plane->signed_distance(centre.cast<float>()), 0.0f, 0.01f + 2000 * 1e-7f) << trial;
  }
}

TEST(PlaneFit, ExactPlaneHasZeroResiduals) {
  const Eigen::Vector3d normal(0, 0, 1);
  const auto pts = patch(normal, Eigen::Vector3d(0, 0, -2.0), 1.0, 0, 10, 1);
  const auto plane = fit_plane(pts, 1e-4f);
  ASSERT_TRUE(plane.has_value());
  EXPECT_NEAR(std::abs(plane->normal.z()), 1.0f, 1e-6f);
  EXPECT_NEAR(plane->normal.z() * -2.0f + plane->offset, 0.0f, 1e-5f);  // z = -2 lies on it
  for (const auto& p : pts) EXPECT_NEAR(plane->signed_distance(p), 0.0f, 1e-5f);
}

TEST(PlaneFit, RefusesABentSet) {
  // An L: three points on a floor, two on a wall 90 deg up. No plane is within 5 cm of all five.
  const std::vector<Eigen::Vector3f> bent{{0, 0, 0}, {0.3f, 0, 0}, {0, 0.3f, 0}, {0.3f, 0.3f, 0.3f}, {0.3f, 0, 0.3f}};
  EXPECT_FALSE(fit_plane(bent, 0.05f).has_value());
  // Slightly bent (a 1 cm bump): refused by a 2 mm test, accepted by a 5 cm one.
  auto bump = patch(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 0.5, 0, 5, 2);
  bump[2].z() += 0.01f;
  EXPECT_FALSE(fit_plane(bump, 0.002f).has_value());
  EXPECT_TRUE(fit_plane(bump, 0.05f).has_value());
}

TEST(PlaneFit, RefusesDegenerateSets) {
  const std::vector<Eigen::Vector3f> two{{0, 0, 0}, {1, 0, 0}};
  EXPECT_FALSE(fit_plane(two, 1.0f).has_value());
  const std::vector<Eigen::Vector3f> line{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  EXPECT_FALSE(fit_plane(line, 1.0f).has_value());
  const std::vector<Eigen::Vector3f> same(5, Eigen::Vector3f(1, 2, 3));
  EXPECT_FALSE(fit_plane(same, 1.0f).has_value());
  const std::vector<Eigen::Vector3f> nan{{0, 0, 0}, {1, 0, 0}, {0, NAN, 0}};
  EXPECT_FALSE(fit_plane(nan, 1.0f).has_value());
  const std::vector<Eigen::Vector3f> triangle{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_TRUE(fit_plane(triangle, 1e-4f).has_value());
  EXPECT_FALSE(fit_plane(triangle, NAN).has_value());
}


TEST(PlaneFit, NormalIsTheLeastVarianceDirectionOfEigensIterativeSolver) {
  // Independent truth: Eigen's iterative (QR) eigen solver on the same covariance, for patches from flat to
  // nearly isotropic (normal spread sigma up to a third of the patch size), 3 to 20 points.
  std::mt19937 rng(21);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  int compared = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d normal = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d centre = Eigen::Vector3d(g(rng), g(rng), g(rng)) * 30.0;
    const double sigma = std::pow(10.0, -4 + 3.5 * u(rng));  // 0.1 mm .. 0.3 m
    const int n = 3 + trial % 18;
    const auto pts = patch(normal, centre, 0.5, sigma, n, 1000 + trial);
    const auto [mean, cov] = test::two_pass_moments(pts);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Eigen::Vector3d l = eig.eigenvalues();
    const auto plane = fit_plane(pts, 10.0f);  // no distance refusal: only degeneracy
    if (l(1) < 1e-4 * l(2)) {
      EXPECT_FALSE(plane.has_value()) << trial;
      continue;
    }
    if (l(1) < 1.02e-4 * l(2)) continue;  // at the degeneracy threshold either answer is right
    ASSERT_TRUE(plane.has_value()) << trial;
    // The normal is defined when the smallest eigenvalue is separated from the next.
    if (l(0) > 0.5 * l(1)) continue;
    const double cos_angle = std::abs(plane->normal.cast<double>().dot(eig.eigenvectors().col(0)));
    EXPECT_GT(cos_angle, 1 - 1e-5) << trial << " eigenvalues " << l.transpose();
    EXPECT_NEAR(plane->signed_distance(mean.cast<float>()), 0.0f, 1e-3f) << trial;
    ++compared;
  }
  EXPECT_GT(compared, 1500);
}

}  // namespace
}  // namespace thermolio::lio
