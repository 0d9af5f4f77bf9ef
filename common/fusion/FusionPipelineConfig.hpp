#pragma once
// What fusion::FusionPipeline runs with (common/fusion/FusionPipeline.hpp): the fusion's keys and the
// pipeline's own (camera_timeout_s), declared here (common/config/Key.hpp) and read by the daemon as
// fusion.*, and the wiring the daemon sets in code: the rig's camera and its pose, the session, the bounds.
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/camera/CameraIntrinsics.hpp"
#include "common/config/Key.hpp"
#include "common/fusion/FusionConfig.hpp"
#include "common/radiometry/RadiometricParameters.hpp"

namespace thermolio::fusion {

struct FusionPipelineConfig {
  double camera_timeout_s =
      config::key(&camera_timeout_s, "camera_timeout_s", 0.5, {0.01, 60.0},
                  "A scan waits at most this long (s, wall time) for the thermal frames around it; with no "
                  "frame for this long the camera counts as absent and scans go out unpainted at once");
  FusionConfig fusion = config::group(&fusion, "");
  // Not keys. The rig's camera (frames of another size are refused): the rig file's keys, not these.
  camera::CameraIntrinsics intrinsics = config::unbound<camera::CameraIntrinsics>();
  radiometry::RadiometricParameters radiometry = config::unbound<radiometry::RadiometricParameters>();
  Eigen::Isometry3d T_cam_body = Eigen::Isometry3d::Identity();  // body (IMU) -> camera optical
  std::size_t max_held_frames = 100;  // frames waiting for their points (2 s of 50 Hz frames)
  std::string session_id;             // the map's first session
  // Live: the now_ns given count too (see poll). Off (a replay): the output depends on the data only.
  bool wall_clock_timeouts = true;
  // Scans whose points a frame may still need are retained up to this many (memory bound).
  std::size_t max_retained_scans = 4;
  int64_t calibration_revision = 0;  // the rig's calibration.revision the camera part above comes from

  // The keys' checks and the fusion's rules across keys (config::KeyRefused naming `where`.<key>), and the
  // wiring's (std::invalid_argument naming the field).
  void validate(const std::string& where = "fusion") const;
};

}  // namespace thermolio::fusion
