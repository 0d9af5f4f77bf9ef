#include "sim/livox/LivoxDeviceModel.hpp"

namespace thermolio::sim {

std::optional<LivoxDeviceModel> livox_device_model(livox::DeviceType type) noexcept {
  switch (type) {
    case livox::DeviceType::kMid70:
      return LivoxDeviceModel{type, "mid70", 100'000.0, false};
    case livox::DeviceType::kAvia:
      return LivoxDeviceModel{type, "avia", 240'000.0, true};
    case livox::DeviceType::kHorizon:
      return LivoxDeviceModel{type, "horizon", 240'000.0, true};
    default:
      return std::nullopt;
  }
}

}  // namespace thermolio::sim
