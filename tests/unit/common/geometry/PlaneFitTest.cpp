// geometry::fit_plane: both eigen solvers against Eigen's iterative solver run here on a two-pass
// covariance, and each validity option refusing exactly what it names (too few, collinear, sliver, thick,
// a point off the plane, non-finite).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "common/geometry/PlaneFit.hpp"
#include "tests/unit/support/PointSets.hpp"

namespace thermolio::geometry {
namespace {

using test::plane_patch;
using test::two_pass_moments;

TEST(GeometryPlaneFit, BothSolversAgreeWithEigensIterativeSolver) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0, 1);
  int compared = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector3d normal = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d centre = Eigen::Vector3d(g(rng), g(rng), g(rng)) * 50.0;
    const auto pts =
        plane_patch(normal, centre, 0.5, 0.005 + 0.001 * (trial % 20), 4 + trial % 30, 100 + trial);
    const auto [mean, cov] = two_pass_moments(pts);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> truth(cov);
    if (truth.eigenvalues()(0) > 0.5 * truth.eigenvalues()(1)) continue;  // normal not well defined
    for (const PlaneEigenSolver solver : {PlaneEigenSolver::kSmallestNewton, PlaneEigenSolver::kIterative}) {
      PlaneFitOptions o;
      o.solver = solver;
      const auto plane = fit_plane(std::span<const Eigen::Vector3d>(pts), o);
      ASSERT_TRUE(plane.has_value()) << trial;
      EXPECT_NEAR(plane->normal.norm(), 1.0, 1e-12);
      EXPECT_GT(std::abs(plane->normal.dot(truth.eigenvectors().col(0))), 1 - 1e-9) << trial;
      EXPECT_LT((plane->centroid_m - mean).norm(), 1e-9) << trial;
      EXPECT_LT((plane->eigenvalues_m2 - truth.eigenvalues()).cwiseAbs().maxCoeff(),
                1e-9 * truth.eigenvalues()(2));
      EXPECT_NEAR(plane->signed_distance_m(mean), 0.0, 1e-9);
      EXPECT_NEAR(plane->offset_m(), -plane->normal.dot(mean), 1e-9);
    }
    ++compared;
  }
  EXPECT_GT(compared, 400);
}

TEST(GeometryPlaneFit, FromMomentsEqualsFromPoints) {
  const auto pts = plane_patch(Eigen::Vector3d(0.3, -0.2, 0.9).normalized(), {4, 5, 6}, 0.4, 0.01, 40, 9);
  PointMoments m;
  for (const auto& p : pts) m.add(p);
  const PlaneFitOptions o;
  const auto a = fit_plane(m, o);
  const auto b = fit_plane(std::span<const Eigen::Vector3d>(pts), o);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->normal, b->normal);
  EXPECT_EQ(a->centroid_m, b->centroid_m);
  std::vector<Eigen::Vector3f> as_float;
  for (const auto& p : pts) as_float.push_back(p.cast<float>());
  const auto c = fit_plane(std::span<const Eigen::Vector3f>(as_float), o);
  ASSERT_TRUE(c.has_value());
  EXPECT_GT(std::abs(c->normal.dot(a->normal)), 1 - 1e-9);
}

TEST(GeometryPlaneFit, EachOptionRefusesWhatItNames) {
  // A 1 m x 0.1 m strip, 1 cm thick: spread ratio 0.01, sqrt(lambda_mid) ~ 0.029 m, thickness ratio ~0.012.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<Eigen::Vector3d> strip;
  for (int i = 0; i < 400; ++i) strip.emplace_back(u(rng), 0.1 * u(rng), 0.01 * u(rng));
  const std::span<const Eigen::Vector3d> s(strip);
  PlaneFitOptions o;
  o.min_spread_ratio = 0;
  ASSERT_TRUE(fit_plane(s, o).has_value());
  const auto plane = *fit_plane(s, o);
  const Eigen::Vector3d l = plane.eigenvalues_m2;
  EXPECT_GT(std::abs(plane.normal.z()), 0.999);

  PlaneFitOptions spread = o;
  spread.min_spread_ratio = 1.05 * l(1) / l(2);
  EXPECT_FALSE(fit_plane(s, spread).has_value());
  spread.min_spread_ratio = 0.95 * l(1) / l(2);
  EXPECT_TRUE(fit_plane(s, spread).has_value());

  PlaneFitOptions support = o;
  support.min_spread_m = 1.05 * std::sqrt(l(1));
  EXPECT_FALSE(fit_plane(s, support).has_value());
  support.min_spread_m = 0.95 * std::sqrt(l(1));
  EXPECT_TRUE(fit_plane(s, support).has_value());

  PlaneFitOptions thin = o;
  thin.max_thickness_ratio = 0.95 * l(0) / l(1);
  EXPECT_FALSE(fit_plane(s, thin).has_value());
  thin.max_thickness_ratio = 1.05 * l(0) / l(1);
  EXPECT_TRUE(fit_plane(s, thin).has_value());

  PlaneFitOptions distance = o;
  double farthest = 0;
  for (const auto& p : strip) farthest = std::max(farthest, std::abs(plane.signed_distance_m(p)));
  distance.max_point_distance_m = 0.95 * farthest;
  EXPECT_FALSE(fit_plane(s, distance).has_value());
  distance.max_point_distance_m = 1.05 * farthest;
  EXPECT_TRUE(fit_plane(s, distance).has_value());
  distance.max_point_distance_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(fit_plane(s, distance).has_value());
  distance.max_point_distance_m = -1;
  EXPECT_FALSE(fit_plane(s, distance).has_value());

  PlaneFitOptions many = o;
  many.min_points = strip.size() + 1;
  EXPECT_FALSE(fit_plane(s, many).has_value());
  many.min_points = strip.size();
  EXPECT_TRUE(fit_plane(s, many).has_value());
}

TEST(GeometryPlaneFit, DegenerateAndNonFiniteSetsGiveNoPlane) {
  const std::vector<Eigen::Vector3d> two{{0, 0, 0}, {1, 0, 0}};
  const std::vector<Eigen::Vector3d> line{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  const std::vector<Eigen::Vector3d> same{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}};
  const std::vector<Eigen::Vector3d> nan{{0, 0, 0}, {1, 0, 0}, {0, std::nan(""), 0}};
  for (const PlaneEigenSolver solver : {PlaneEigenSolver::kSmallestNewton, PlaneEigenSolver::kIterative}) {
    PlaneFitOptions o;
    o.solver = solver;
    EXPECT_FALSE(fit_plane(std::span<const Eigen::Vector3d>(two), o).has_value());
    EXPECT_FALSE(fit_plane(std::span<const Eigen::Vector3d>(line), o).has_value());
    EXPECT_FALSE(fit_plane(std::span<const Eigen::Vector3d>(same), o).has_value());
    EXPECT_FALSE(fit_plane(std::span<const Eigen::Vector3d>(nan), o).has_value());
    o.min_spread_ratio = 0;  // spread at all is still required
    EXPECT_FALSE(fit_plane(std::span<const Eigen::Vector3d>(same), o).has_value());
  }
}

}  // namespace
}  // namespace thermolio::geometry
