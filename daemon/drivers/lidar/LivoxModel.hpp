#pragma once
// What the host needs to know per Livox model: its name for Health and raw topics, its firing interval
// (not carried by the data packets) and whether it has an IMU.
#include <cstdint>
#include <optional>
#include <string_view>

namespace thermolio::drivers {

struct LivoxModel {
  std::string_view name;          // "mid40", "tele", "horizon", "mid70", "avia"
  double point_interval_ns = 0;   // between firings
  bool has_imu = false;
};

// From the broadcast's device type; nullopt for a Hub or an unknown type (the driver does not serve them).
std::optional<LivoxModel> livox_model(std::uint8_t device_type) noexcept;

}  // namespace thermolio::drivers
