// The Jacobians of Eq. 10-12 against central finite differences of PinholeCamera::project_unbounded (itself
// tested against cv::projectPoints), and the left perturbation of Eq. 11-12.
#include <gtest/gtest.h>

#include <random>

#include "SyntheticEdgeScene.hpp"
#include "common/calib/extrinsic/PointToLineResidual.hpp"

namespace thermolio::calib {
namespace {

TEST(PointToLineResidual, ProjectionJacobianMatchesFiniteDifferences) {
  const camera::PinholeCamera camera(test::test_camera());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> xy(-0.8, 0.8), z(1.0, 20.0);
  for (int i = 0; i < 50; ++i) {
    const double depth = z(rng);
    const Eigen::Vector3d p(xy(rng) * depth, xy(rng) * depth * 0.8, depth);
    const auto jacobian = projection_jacobian(camera.intrinsics(), p);
    ASSERT_TRUE(jacobian);
    Eigen::Matrix<double, 2, 3> numeric;
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6 * depth;
      const Eigen::Vector3d step = Eigen::Vector3d::Unit(k) * h;
      numeric.col(k) = (*camera.project_unbounded(p + step) - *camera.project_unbounded(p - step)) / (2 * h);
    }
    EXPECT_LT((*jacobian - numeric).norm(), 1e-5 * numeric.norm()) << "point " << p.transpose();
  }
  EXPECT_FALSE(projection_jacobian(camera.intrinsics(), Eigen::Vector3d(1, 1, -1)));
}

TEST(PointToLineResidual, PoseAndPointJacobiansMatchFiniteDifferences) {
  const camera::PinholeCamera camera(test::test_camera());
  const Eigen::Isometry3d T = test::test_T_cam_lidar();
  const Eigen::Vector3d p_lidar(6, 1.5, -0.5);
  const Eigen::Vector2d q(300, 260);
  const Eigen::Vector2d n = Eigen::Vector2d(0.6, 0.8);
  const auto term = point_to_line_term(camera, T, p_lidar, q, n);
  ASSERT_TRUE(term);
  const auto pixel = camera.project_unbounded(T * p_lidar);
  EXPECT_NEAR(term->residual_px, n.dot(*pixel - q), 1e-12);
  auto residual = [&](const Eigen::Isometry3d& pose, const Eigen::Vector3d& point) {
    return n.dot(*camera.project_unbounded(pose * point) - q);
  };
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix<double, 6, 1> delta = Eigen::Matrix<double, 6, 1>::Zero();
    delta(k) = 1e-6;
    const double numeric = (residual(apply_left_perturbation(delta, T), p_lidar) -
                            residual(apply_left_perturbation(-delta, T), p_lidar)) / 2e-6;
    EXPECT_NEAR(term->jacobian_pose(k), numeric, 1e-4 * std::max(1.0, std::abs(numeric))) << "axis " << k;
  }
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d step = Eigen::Vector3d::Unit(k) * 1e-6;
    const double numeric = (residual(T, p_lidar + step) - residual(T, p_lidar - step)) / 2e-6;
    EXPECT_NEAR(term->jacobian_point(k), numeric, 1e-4 * std::max(1.0, std::abs(numeric))) << "axis " << k;
  }
}

TEST(PointToLineResidual, LeftPerturbationIsRotationThenTranslationInTheCameraFrame) {
  const Eigen::Isometry3d T = test::test_T_cam_lidar();
  Eigen::Matrix<double, 6, 1> delta;
  delta << 0.01, -0.02, 0.03, 0.1, 0.2, -0.3;
  const Eigen::Isometry3d result = apply_left_perturbation(delta, T);
  const Eigen::Vector3d theta = delta.head<3>();
  Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
  expected.linear() = Eigen::AngleAxisd(theta.norm(), theta.normalized()).toRotationMatrix();
  expected.translation() = delta.tail<3>();
  expected = expected * T;
  EXPECT_LT((result.matrix() - expected.matrix()).norm(), 1e-12);
  EXPECT_LT((apply_left_perturbation(Eigen::Matrix<double, 6, 1>::Zero(), T).matrix() - T.matrix()).norm(), 1e-12);
}

}  // namespace
}  // namespace thermolio::calib
