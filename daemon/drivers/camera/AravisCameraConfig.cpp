#include "daemon/drivers/camera/AravisCameraConfig.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace thermolio::drivers::camera {
namespace {

void check_duration(double value_s, const char* field) {
  if (!std::isfinite(value_s) || value_s <= 0.0 || value_s > 3600.0) {
    throw std::invalid_argument(std::string("AravisCameraConfig.") + field + " must be in (0, 3600] s, got " +
                                std::to_string(value_s));
  }
}

}  // namespace

void validate(const AravisCameraConfig& config) {
  if (config.name.empty()) throw std::invalid_argument("AravisCameraConfig.name is empty");
  const CameraSelector& selector = config.selector;
  if (selector.serial_number.empty() && selector.ip_address.empty() && selector.device_id.empty()) {
    throw std::invalid_argument(
        "AravisCameraConfig.selector: set serial_number, ip_address or device_id to say which camera to open");
  }
  if (config.pixel_format != "Mono16" && config.pixel_format != "Mono14") {
    throw std::invalid_argument("AravisCameraConfig.pixel_format must be Mono16 or Mono14, got '" +
                                config.pixel_format + "'");
  }
  if (!std::isfinite(config.frame_rate_hz) || config.frame_rate_hz <= 0.0 || config.frame_rate_hz > 10000.0) {
    throw std::invalid_argument("AravisCameraConfig.frame_rate_hz must be in (0, 10000], got " +
                                std::to_string(config.frame_rate_hz));
  }
  if ((config.width_px == 0) != (config.height_px == 0)) {
    throw std::invalid_argument("AravisCameraConfig.width_px and height_px must both be 0 or both be set, got " +
                                std::to_string(config.width_px) + " x " + std::to_string(config.height_px));
  }
  if (config.buffer_count < 2 || config.buffer_count > 1024) {
    throw std::invalid_argument("AravisCameraConfig.buffer_count must be in [2, 1024], got " +
                                std::to_string(config.buffer_count));
  }
  if (config.packet_size_bytes != 0 && (config.packet_size_bytes < 576 || config.packet_size_bytes > 65000)) {
    throw std::invalid_argument("AravisCameraConfig.packet_size_bytes must be 0 or in [576, 65000], got " +
                                std::to_string(config.packet_size_bytes));
  }
  if (config.packet_delay_ns < 0) {
    throw std::invalid_argument("AravisCameraConfig.packet_delay_ns must be >= 0, got " +
                                std::to_string(config.packet_delay_ns));
  }
  check_duration(config.stall_timeout_s, "stall_timeout_s");
  check_duration(config.lost_timeout_s, "lost_timeout_s");
  check_duration(config.reconnect_period_s, "reconnect_period_s");
  if (config.lost_timeout_s < config.stall_timeout_s) {
    throw std::invalid_argument("AravisCameraConfig.lost_timeout_s (" + std::to_string(config.lost_timeout_s) +
                                ") must be >= stall_timeout_s (" + std::to_string(config.stall_timeout_s) + ")");
  }
  timesync::validate(config.clock_sync);
}

}  // namespace thermolio::drivers::camera
