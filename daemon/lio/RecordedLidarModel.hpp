#pragma once
// The LiDAR model a recording was made with (the sensor_model of its first raw/lidar sample), so that
// `lio.preset: auto` picks the estimator defaults that fit a replayed file.
#include <filesystem>
#include <optional>
#include <string>

namespace thermolio::daemon {

// nullopt when the file has no raw/lidar sample (of `device_id`, when not empty) or cannot be read.
std::optional<std::string> recorded_lidar_model(const std::filesystem::path& mcap_file, const std::string& device_id);

}  // namespace thermolio::daemon
