#pragma once
// Whether a new rig file fits the sensors the daemon is running: a calibration may change the camera model,
// the radiometry and the extrinsics, not what the hardware is. A rig for another image size would make the
// fusion refuse every frame; one for another LiDAR model would need other LIO presets (a restart).
#include <cstdint>
#include <optional>
#include <string>

#include "common/rig/RigCalibration.hpp"

namespace thermolio::daemon {

struct RunningSensors {
  // The camera's image size as configured (sensors.camera.width_px / height_px); 0: the camera's own, i.e.
  // the one of the rig in force.
  int64_t image_width_px = 0;
  int64_t image_height_px = 0;
};

// Empty when `candidate` may replace `in_force`; else why not, naming the rig file key
// ("camera.intrinsics.width_px: 320 x 256 px, the running camera delivers 640 x 512 px").
std::optional<std::string> incompatibility(const rig::RigCalibration& in_force,
                                           const rig::RigCalibration& candidate,
                                           const RunningSensors& running);

}  // namespace thermolio::daemon
