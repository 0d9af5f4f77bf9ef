#pragma once
// What the emulator needs to know about each Livox model it can pretend to be.
#include <optional>
#include <string_view>

#include "common/livox/Commands.hpp"

namespace thermolio::sim {

struct LivoxDeviceModel {
  livox::DeviceType type = livox::DeviceType::kMid70;
  std::string_view name;        // "mid70", "avia", "horizon"
  double shot_rate_hz = 0;      // laser firings per second (single return: points per second)
  bool has_imu = false;         // Avia and Horizon carry a 200 Hz IMU; the Mid-70 has none
};

// Mid-70: 100 000 shots/s, no IMU. Avia, Horizon: 240 000 shots/s, IMU. nullopt for other types.
std::optional<LivoxDeviceModel> livox_device_model(livox::DeviceType type) noexcept;

}  // namespace thermolio::sim
