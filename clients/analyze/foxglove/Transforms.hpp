#pragma once
// Our poses and calibration as Foxglove frame transforms (the pose of the child frame in its parent).
//
//   world -> body    the Pose message: orientation is body -> world, position_m the body origin in world,
//                    which is exactly a FrameTransform's rotation and translation.
//   body -> lidar    Calibration.lidar_to_imu = T_imu_lidar (p_imu = R p_lidar + t): the lidar's pose in the
//                    body (IMU) frame, as it stands.
//   body -> camera   Calibration.lidar_to_camera = T_cam_lidar maps the other way (lidar points into the
//                    camera), so the camera's pose in the body is T_imu_lidar * T_cam_lidar^-1.
// A quaternion more than 1e-3 off unit norm is refused (BadInput); a smaller error is normalised.
#include <array>
#include <string>

#include "clients/analyze/foxglove/BadInput.hpp"
#include "clients/analyze/foxglove/FoxgloveMessages.hpp"
#include "idl/thermolio.h"

namespace thermolio::analyze::foxglove {

// The pose of the body in the pose's world frame.
Pose body_pose_of(const thermolio_msg_Pose& pose, const std::string& what);

FrameTransform world_to_body(const thermolio_msg_Pose& pose, const std::string& world_frame,
                             const std::string& body_frame, const std::string& what);

struct SensorFrames {
  std::string body, lidar, camera;
};
// [body -> lidar, body -> camera], stamped stamp_ns.
std::array<FrameTransform, 2> body_to_sensors(const thermolio_msg_Calibration& calibration,
                                              const SensorFrames& frames, int64_t stamp_ns,
                                              const std::string& what);

}  // namespace thermolio::analyze::foxglove
