// sim::default_rig (the paper's rig the simulator starts from) against the paper's Table 1, recomputed
// independently, and projected through OpenCV.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>

#include "sim/rig/DefaultRig.hpp"

namespace thermolio::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(DefaultRig, MatchesPaperTable1) {
  const rig::RigCalibration rig = default_rig();
  const auto& k = rig.camera.intrinsics;
  EXPECT_EQ(k.width_px, 640);
  EXPECT_EQ(k.height_px, 512);
  // The undistorted FoV from the focal lengths, recomputed independently.
  EXPECT_NEAR(2 * std::atan(320.0 / k.fx_px) / kDeg, 88.5, 1e-9);
  EXPECT_NEAR(2 * std::atan(256.0 / k.fy_px) / kDeg, 73.2, 1e-9);
  EXPECT_DOUBLE_EQ(k.cx_px, 319.5);
  EXPECT_DOUBLE_EQ(k.cy_px, 255.5);

  // Camera looks where the LiDAR looks: LiDAR +x maps to optical +z (within the 1 deg misalignment),
  // LiDAR +y (left) to optical -x, LiDAR +z (up) to optical -y.
  const Eigen::Matrix3d R = rig.T_cam_lidar.linear();
  EXPECT_GT((R * Eigen::Vector3d::UnitX()).dot(Eigen::Vector3d::UnitZ()), std::cos(1.5 * kDeg));
  EXPECT_GT((R * Eigen::Vector3d::UnitY()).dot(-Eigen::Vector3d::UnitX()), std::cos(1.5 * kDeg));
  EXPECT_GT((R * Eigen::Vector3d::UnitZ()).dot(-Eigen::Vector3d::UnitY()), std::cos(1.5 * kDeg));
  // ...but not exactly (a calibration must find the misalignment).
  EXPECT_GT((R - rig::optical_from_lidar_rotation()).cwiseAbs().maxCoeff(), 1e-3);
  // Camera centre in LiDAR coordinates: about 10 cm to the right.
  const Eigen::Vector3d c = rig.T_cam_lidar.inverse().translation();
  EXPECT_NEAR(c.y(), -0.10, 1e-12);
  EXPECT_LT(c.norm(), 0.15);

  // A point 10 m ahead of the LiDAR projects near the image centre (through OpenCV, with its distortion):
  // off by the camera's 10 cm offset and < 1 deg misalignment only.
  const Eigen::Vector3d p_cam = rig.T_cam_lidar * Eigen::Vector3d(10, 0, 0);
  std::vector<cv::Point3d> object{{p_cam.x(), p_cam.y(), p_cam.z()}};
  std::vector<cv::Point2d> image;
  const cv::Matx33d K(k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  const std::vector<double> dist{k.k1, k.k2, k.p1, k.p2, k.k3};
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, dist, image);
  EXPECT_NEAR(image[0].x, k.cx_px, 8.0);
  EXPECT_NEAR(image[0].y, k.cy_px, 8.0);
  // Mild distortion: the corner moves by less than 10 % of its radius.
  std::vector<cv::Point3d> corner{{320.0 / k.fx_px, 256.0 / k.fy_px, 1.0}};
  cv::projectPoints(corner, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, dist, image);
  const double moved = std::hypot(image[0].x - (k.cx_px + 320), image[0].y - (k.cy_px + 256));
  EXPECT_GT(moved, 5.0);
  EXPECT_LT(moved, 0.1 * std::hypot(320, 256));

  // Avia IMU: axes parallel, LiDAR origin at FAST-LIO's extrinsic_T in IMU coordinates.
  EXPECT_TRUE(rig.T_imu_lidar.linear().isIdentity(0));
  EXPECT_TRUE(rig.T_imu_lidar.translation().isApprox(Eigen::Vector3d(0.04165, 0.02326, -0.0284)));
  EXPECT_TRUE(rig.T_imu_lidar.inverse().translation().isApprox(Eigen::Vector3d(-0.04165, -0.02326, 0.0284)));
  EXPECT_NO_THROW(rig.validate());
}

}  // namespace
}  // namespace thermolio::sim
