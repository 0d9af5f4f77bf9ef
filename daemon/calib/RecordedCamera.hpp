#pragma once
// Whether a recording carries a camera: raw/thermal channels for the device (empty device_id: any). The
// daemon's rig check asks it before a replay: thermal frames need a rig file (the camera's intrinsics,
// radiometry and T_cam_lidar), a LiDAR alone does not.
#include <filesystem>
#include <string>

namespace thermolio::daemon {

// False when the file cannot be read (the replay source reports that with its own message).
bool recording_has_thermal(const std::filesystem::path& mcap_file, const std::string& device_id);

}  // namespace thermolio::daemon
