#include "daemon/drivers/camera/AravisCameraConfig.hpp"

#include <string>

namespace thermolio::drivers::camera {

void validate(const AravisCameraConfig& config, const std::string& where) {
  validate_settings(config, where);
  const CameraSelector& selector = config.selector;
  if (selector.serial_number.empty() && selector.ip_address.empty() && selector.device_id.empty()) {
    throw config::KeyRefused(where + ".serial_number",
                             "say which camera to open: set serial_number, ip_address or device_id");
  }
}

void validate_settings(const AravisCameraConfig& config, const std::string& where) {
  config::validate_keys(config, where);
  if (config.name.empty()) throw config::KeyRefused(where + ".name", "is empty");
  if ((config.width_px == 0) != (config.height_px == 0)) {
    throw config::KeyRefused(
        where + (config.width_px == 0 ? ".width_px" : ".height_px"),
        "width_px and height_px must both be 0 (keep the camera's) or both be set, got " +
            std::to_string(config.width_px) + " x " + std::to_string(config.height_px));
  }
  if (config.stall_timeout_s * config.frame_rate_hz <= 1.0) {
    config::refuse(where, "stall_timeout_s", config.stall_timeout_s,
                   "must be longer than a frame period at frame_rate_hz");
  }
  if (config.lost_timeout_s < config.stall_timeout_s) {
    config::refuse(where, "lost_timeout_s", config.lost_timeout_s, "must be at least stall_timeout_s");
  }
  timesync::validate(config.clock_sync, where + ".clock_sync");
}

}  // namespace thermolio::drivers::camera
