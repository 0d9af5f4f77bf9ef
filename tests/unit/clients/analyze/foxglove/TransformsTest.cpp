#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "clients/analyze/foxglove/Transforms.hpp"

namespace thermolio::analyze::foxglove {
namespace {

// A FrameTransform applied to a point of the child frame: p_parent = R p_child + t.
Eigen::Vector3d apply(const FrameTransform& t, const Eigen::Vector3d& p_child) {
  const auto& q = t.transform.orientation_xyzw;
  const auto& x = t.transform.position;
  return Eigen::Quaterniond(q[3], q[0], q[1], q[2]) * p_child + Eigen::Vector3d(x[0], x[1], x[2]);
}

thermolio_msg_Transform message_of(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{q.w(), q.x(), q.y(), q.z()}, {T.translation().x(), T.translation().y(), T.translation().z()}};
}

Eigen::Isometry3d isometry(double angle_rad, const Eigen::Vector3d& axis, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
  T.translation() = t;
  return T;
}

TEST(FoxgloveTransforms, WorldToBodyMapsBodyPointsLikeThePose) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()));
  thermolio_msg_Pose pose{};
  pose.stamp_ns = 1'765'000'000'123'456'789;
  pose.orientation = {q.w(), q.x(), q.y(), q.z()};
  pose.position_m = {3.0, -1.5, 0.25};
  const FrameTransform t = world_to_body(pose, "world", "body", "pose");
  EXPECT_EQ(t.parent_frame_id, "world");
  EXPECT_EQ(t.child_frame_id, "body");
  EXPECT_EQ(t.stamp_ns, pose.stamp_ns);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-4, 0.5, 9)}) {
    const Eigen::Vector3d expected = q * p + Eigen::Vector3d(3.0, -1.5, 0.25);
    EXPECT_LT((apply(t, p) - expected).norm(), 1e-12) << p.transpose();
  }
}

TEST(FoxgloveTransforms, SensorsInTheBodyFollowTheCalibrationsDirections) {
  // T_imu_lidar maps lidar points into the IMU (body); T_cam_lidar maps lidar points into the camera.
  const Eigen::Isometry3d T_imu_lidar = isometry(0.3, {0, 0, 1}, {0.042, 0.023, -0.028});
  const Eigen::Isometry3d T_cam_lidar = isometry(2.1, {1, 1, -1}, {-0.08, 0.01, 0.05});
  thermolio_msg_Calibration calibration{};
  calibration.lidar_to_imu = message_of(T_imu_lidar);
  calibration.lidar_to_camera = message_of(T_cam_lidar);
  const auto [lidar, camera] = body_to_sensors(calibration, {"body", "lidar", "camera"}, 42, "calibration");
  EXPECT_EQ(lidar.parent_frame_id, "body");
  EXPECT_EQ(lidar.child_frame_id, "lidar");
  EXPECT_EQ(camera.child_frame_id, "camera");
  EXPECT_EQ(camera.stamp_ns, 42);
  // A point seen by the lidar lands in the body where T_imu_lidar puts it; a point seen by the camera is
  // first taken back into the lidar (T_cam_lidar^-1), then into the body.
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.3, -2, 5)}) {
    EXPECT_LT((apply(lidar, p) - T_imu_lidar * p).norm(), 1e-12);
    const Eigen::Vector3d p_lidar = T_cam_lidar.inverse() * p;
    EXPECT_LT((apply(camera, p) - T_imu_lidar * p_lidar).norm(), 1e-12);
    // And the camera's frame, carried into the lidar by the lidar -> camera map, is where it started.
    const Eigen::Vector3d back = T_cam_lidar * (T_imu_lidar.inverse() * apply(camera, p));
    EXPECT_LT((back - p).norm(), 1e-12);
  }
}

TEST(FoxgloveTransforms, RefusesAQuaternionFarFromUnitAndNamesTheMessage) {
  thermolio_msg_Pose pose{};
  pose.orientation = {0.5, 0.0, 0.0, 0.0};
  try {
    (void)world_to_body(pose, "world", "body", "run.mcap message 7");
    FAIL() << "accepted a quaternion of norm 0.5";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("run.mcap message 7: orientation"), std::string::npos) << e.what();
  }
  pose.orientation = {1.0, 0.0, 0.0, 0.0};
  pose.position_m = {0.0, std::nan(""), 0.0};
  EXPECT_THROW((void)world_to_body(pose, "world", "body", "m"), BadInput);
}

}  // namespace
}  // namespace thermolio::analyze::foxglove
