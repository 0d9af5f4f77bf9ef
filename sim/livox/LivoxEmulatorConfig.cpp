#include "sim/livox/LivoxEmulatorConfig.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/livox/LivoxDeviceModel.hpp"

namespace thermolio::sim {
namespace {

[[noreturn]] void refuse(const std::string& field, const std::string& value, const std::string& why) {
  throw std::invalid_argument("LivoxEmulatorConfig." + field + " = " + value + ": " + why);
}

void require_positive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) refuse(field, std::to_string(value), "must be positive and finite");
}

}  // namespace

void validate(const LivoxEmulatorConfig& c) {
  if (c.broadcast_code.empty() || c.broadcast_code.size() > livox::kBroadcastCodeBytes - 1) {
    refuse("broadcast_code", "\"" + c.broadcast_code + "\"", "must have 1 to 15 characters");
  }
  if (!livox_device_model(c.device_type)) {
    refuse("device_type", std::to_string(static_cast<int>(c.device_type)),
           "the emulator models only the Mid-70 (6), Avia (7) and Horizon (3)");
  }
  require_positive(c.broadcast_period_s, "broadcast_period_s");
  require_positive(c.heartbeat_timeout_s, "heartbeat_timeout_s");
  if (c.data_type > static_cast<std::uint8_t>(livox::DataType::kDualExtendedSpherical)) {
    refuse("data_type", std::to_string(c.data_type), "point data types are 0..5");
  }
  if (!std::isfinite(c.shot_rate_hz) || c.shot_rate_hz < 0.0 || c.shot_rate_hz > 1e8) {
    refuse("shot_rate_hz", std::to_string(c.shot_rate_hz), "must be 0 (the model's) or in (0, 1e8]");
  }
  require_positive(c.imu_rate_hz, "imu_rate_hz");
  if (!std::isfinite(c.clock_offset_s) || c.clock_offset_s < 0.0 || c.clock_offset_s > 1e9) {
    refuse("clock_offset_s", std::to_string(c.clock_offset_s), "must be in [0, 1e9]: a device clock starts at 0");
  }
  if (!std::isfinite(c.clock_drift_ppm) || std::abs(c.clock_drift_ppm) > 1e4) {
    refuse("clock_drift_ppm", std::to_string(c.clock_drift_ppm), "must be within +-10000 ppm");
  }
  if (!std::isfinite(c.packet_loss_fraction) || c.packet_loss_fraction < 0.0 || c.packet_loss_fraction > 1.0) {
    refuse("packet_loss_fraction", std::to_string(c.packet_loss_fraction), "must be in [0, 1]");
  }
  if (c.packets_per_wake < 1 || c.packets_per_wake > 1000) {
    refuse("packets_per_wake", std::to_string(c.packets_per_wake), "must be in [1, 1000]");
  }
  require_positive(c.max_send_lag_s, "max_send_lag_s");
}

}  // namespace thermolio::sim
