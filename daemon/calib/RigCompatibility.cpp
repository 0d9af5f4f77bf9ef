#include "daemon/calib/RigCompatibility.hpp"

namespace thermolio::daemon {

std::optional<std::string> incompatibility(const rig::RigCalibration& in_force,
                                           const rig::RigCalibration& candidate,
                                           const RunningSensors& running) {
  const camera::CameraIntrinsics& now = in_force.camera.intrinsics;
  const camera::CameraIntrinsics& next = candidate.camera.intrinsics;
  const int64_t width = running.image_width_px > 0 ? running.image_width_px : now.width_px;
  const int64_t height = running.image_height_px > 0 ? running.image_height_px : now.height_px;
  if (next.width_px != width || next.height_px != height) {
    return "camera.intrinsics.width_px/height_px: " + std::to_string(next.width_px) + " x " +
           std::to_string(next.height_px) + " px, the running camera delivers " + std::to_string(width) +
           " x " + std::to_string(height) + " px";
  }
  if (candidate.lidar.model != in_force.lidar.model) {
    return "lidar.model: '" + candidate.lidar.model + "', the running LiDAR is '" + in_force.lidar.model +
           "' (another model needs a restart with its LIO preset)";
  }
  return std::nullopt;
}

}  // namespace thermolio::daemon
