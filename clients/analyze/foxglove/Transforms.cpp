#include "clients/analyze/foxglove/Transforms.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

namespace thermolio::analyze::foxglove {

namespace {

constexpr double kMaxQuaternionNormError = 1e-3;

Eigen::Quaterniond checked_rotation(const thermolio_msg_Quaternion& q, const std::string& what,
                                    const char* member) {
  const Eigen::Quaterniond r(q.w, q.x, q.y, q.z);
  const double norm = r.norm();
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > kMaxQuaternionNormError) {
    char text[160];
    std::snprintf(text, sizeof(text), ": %s (w %.6g, x %.6g, y %.6g, z %.6g) is not a unit quaternion",
                  member, q.w, q.x, q.y, q.z);
    throw BadInput(what + text);
  }
  return r.normalized();
}

Eigen::Vector3d checked_vector(const thermolio_msg_Vector3& v, const std::string& what, const char* member) {
  const Eigen::Vector3d out(v.x, v.y, v.z);
  if (!out.allFinite()) throw BadInput(what + ": " + member + " is not finite");
  return out;
}

Eigen::Isometry3d isometry_of(const thermolio_msg_Transform& t, const std::string& what, const char* member) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = checked_rotation(t.rotation, what, member).toRotationMatrix();
  out.translation() = checked_vector(t.translation_m, what, member);
  return out;
}

Pose pose_from(const Eigen::Quaterniond& q, const Eigen::Vector3d& p) {
  return {{p.x(), p.y(), p.z()}, {q.x(), q.y(), q.z(), q.w()}};
}

Pose pose_from(const Eigen::Isometry3d& T) {
  return pose_from(Eigen::Quaterniond(T.linear()), T.translation());
}

}  // namespace

Pose body_pose_of(const thermolio_msg_Pose& pose, const std::string& what) {
  return pose_from(checked_rotation(pose.orientation, what, "orientation"),
                   checked_vector(pose.position_m, what, "position_m"));
}

FrameTransform world_to_body(const thermolio_msg_Pose& pose, const std::string& world_frame,
                             const std::string& body_frame, const std::string& what) {
  return {pose.stamp_ns, world_frame, body_frame, body_pose_of(pose, what)};
}

std::array<FrameTransform, 2> body_to_sensors(const thermolio_msg_Calibration& calibration,
                                              const SensorFrames& frames, int64_t stamp_ns,
                                              const std::string& what) {
  const Eigen::Isometry3d T_imu_lidar = isometry_of(calibration.lidar_to_imu, what, "lidar_to_imu");
  const Eigen::Isometry3d T_cam_lidar = isometry_of(calibration.lidar_to_camera, what, "lidar_to_camera");
  const Eigen::Isometry3d T_imu_cam = T_imu_lidar * T_cam_lidar.inverse();
  return {FrameTransform{stamp_ns, frames.body, frames.lidar, pose_from(T_imu_lidar)},
          FrameTransform{stamp_ns, frames.body, frames.camera, pose_from(T_imu_cam)}};
}

}  // namespace thermolio::analyze::foxglove
