#include "daemon/drivers/lidar/LivoxModel.hpp"

#include "common/livox/Commands.hpp"
#include "common/livox/DataPacket.hpp"

namespace thermolio::drivers {

std::optional<LivoxModel> livox_model(std::uint8_t device_type) noexcept {
  using livox::DeviceType;
  switch (static_cast<DeviceType>(device_type)) {
    case DeviceType::kMid40:
      return LivoxModel{"mid40", livox::kMid70PointIntervalNs, false};  // 100 000 pts/s like the Mid-70
    case DeviceType::kMid70:
      return LivoxModel{"mid70", livox::kMid70PointIntervalNs, false};
    case DeviceType::kTele:
      return LivoxModel{"tele", livox::kAviaPointIntervalNs, true};  // Tele-15: 240 000 pts/s, IMU
    case DeviceType::kHorizon:
      return LivoxModel{"horizon", livox::kAviaPointIntervalNs, true};
    case DeviceType::kAvia:
      return LivoxModel{"avia", livox::kAviaPointIntervalNs, true};
    default:
      return std::nullopt;
  }
}

}  // namespace thermolio::drivers
