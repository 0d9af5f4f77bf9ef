#include "sim/app/LivoxSetup.hpp"

#include <stdexcept>
#include <string>

namespace thermolio::sim {

LivoxSetup livox_setup(const SimOptions& o) {
  livox::DeviceType type;
  if (o.lidar_model == "avia") {
    type = livox::DeviceType::kAvia;
  } else if (o.lidar_model == "mid70") {
    type = livox::DeviceType::kMid70;
  } else if (o.lidar_model == "horizon") {
    type = livox::DeviceType::kHorizon;
  } else {
    throw std::invalid_argument("--lidar " + o.lidar_model + ": not one of avia, mid70, horizon");
  }
  LivoxSetup s;
  s.model = *livox_device_model(type);
  s.emulator.broadcast_code = o.broadcast_code;
  s.emulator.device_type = type;
  s.emulator.bind_address = o.interface;
  s.emulator.command_port = o.command_port;
  s.emulator.broadcast_address = o.broadcast_address;
  s.emulator.broadcast_port = o.broadcast_port;
  s.emulator.data_type = static_cast<std::uint8_t>(o.lidar_data_type);
  s.emulator.clock_offset_s = o.lidar_clock_offset_s;
  s.emulator.clock_drift_ppm = o.lidar_clock_drift_ppm;
  if (!(o.lidar_packet_loss >= 0.0 && o.lidar_packet_loss <= 1.0)) {
    throw std::invalid_argument("--lidar-packet-loss " + std::to_string(o.lidar_packet_loss) + ": must be in 0 .. 1");
  }
  s.emulator.packet_loss_fraction = o.lidar_packet_loss;
  s.emulator.packet_loss_seed = o.seed * 104729 + 7;  // its own stream, from --seed
  validate(s.emulator);
  s.imu = resolve_imu_mode(o, s.model.has_imu);
  // The Horizon's real pattern is a different flower again; the Avia's extent and rate stand in for it.
  s.pattern = type == livox::DeviceType::kMid70 ? LivoxScanPatternConfig{} : avia_scan_pattern_config();
  s.pattern.point_rate_hz = s.model.shot_rate_hz;
  return s;
}

}  // namespace thermolio::sim
