// Eq. 6-9 against Monte Carlo of the exact (non-linearised) measurement model, and the closed-form variances
// along and across the ray.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "common/calib/extrinsic/LidarPointNoise.hpp"

namespace thermolio::calib {
namespace {

TEST(LidarPointNoise, TangentBasisIsOrthonormalAndTangent) {
  for (const Eigen::Vector3d& w : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.3, -0.8, 0.2)}) {
    const Eigen::Vector3d unit = w.normalized();
    const auto n = tangent_basis(unit);
    EXPECT_NEAR(n.col(0).norm(), 1.0, 1e-12);
    EXPECT_NEAR(n.col(1).norm(), 1.0, 1e-12);
    EXPECT_NEAR(n.col(0).dot(n.col(1)), 0.0, 1e-12);
    EXPECT_NEAR(n.col(0).dot(unit), 0.0, 1e-12);
    EXPECT_NEAR(n.col(1).dot(unit), 0.0, 1e-12);
  }
}

TEST(LidarPointNoise, ClosedFormAlongAndAcrossTheRay) {
  const LidarNoiseConfig config{0.002, 0.03};
  const Eigen::Vector3d p(8, 3, -1);
  const Eigen::Matrix3d sigma = lidar_point_covariance(p, config);
  const Eigen::Vector3d w = p.normalized();
  const Eigen::Vector3d across = w.unitOrthogonal();
  EXPECT_NEAR(w.dot(sigma * w), 0.03 * 0.03, 1e-12);
  EXPECT_NEAR(across.dot(sigma * across), p.squaredNorm() * 0.002 * 0.002, 1e-12);
  EXPECT_NEAR(w.dot(sigma * across), 0.0, 1e-12);
}

TEST(LidarPointNoise, MatchesMonteCarloOfTheExactModel) {
  const LidarNoiseConfig config{0.005, 0.05};
  const Eigen::Vector3d p(6, -2, 1.5);
  const double d = p.norm();
  const Eigen::Vector3d w = p / d;
  // Independent tangent basis and the exact rotation of Eq. 6.
  const Eigen::Vector3d n1 = w.cross(Eigen::Vector3d(0.2, 0.9, 0.1)).normalized(), n2 = w.cross(n1);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int samples = 40000;
  Eigen::Matrix3d empirical = Eigen::Matrix3d::Zero();
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector3d axis = config.bearing_sigma_rad * (normal(rng) * n1 + normal(rng) * n2);
    const Eigen::Vector3d w_gt = Eigen::AngleAxisd(axis.norm(), axis.normalized()) * w;
    const Eigen::Vector3d e = (d + config.range_sigma_m * normal(rng)) * w_gt - p;
    empirical += e * e.transpose();
  }
  empirical /= samples;
  const Eigen::Matrix3d model = lidar_point_covariance(p, config);
  EXPECT_LT((empirical - model).norm() / model.norm(), 0.03) << "model\n" << model << "\nempirical\n" << empirical;
}

TEST(LidarPointNoise, RejectsBadConfig) {
  EXPECT_THROW((LidarNoiseConfig{-1, 0.02}.validate()), std::invalid_argument);
  try {
    LidarNoiseConfig{0.001, std::nan("")}.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("range_sigma_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace thermolio::calib
