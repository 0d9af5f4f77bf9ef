#pragma once
// The tunables of the simulated flight controller (sim/mavlink/FlightControllerEmulator.hpp), units in the
// names. Defaults: a PX4 autopilot streaming to a companion computer on UDP 14540, HIGHRES_IMU at 200 Hz.
#include <cstdint>
#include <string>

#include "common/config/Key.hpp"

namespace thermolio::sim {

struct FlightControllerConfig {
  std::string bind_address = config::key(&bind_address, "bind_address", "127.0.0.1",
                                         "Address the flight controller's UDP socket is bound on");
  std::uint16_t bind_port = config::key(&bind_port, "bind_port", std::uint16_t{14580}, {0, 65535},
                                        "UDP port the flight controller sends from and takes messages on (0: ephemeral)");
  // Where the stream goes: the companion computer (PX4: `mavlink start -u 14580 -o 14540 -t HOST`).
  std::string target_address = config::key(&target_address, "target_address", "127.0.0.1",
                                           "Companion computer's address the stream is sent to");
  std::uint16_t target_port = config::key(&target_port, "target_port", std::uint16_t{14540}, {1, 65535},
                                          "Companion computer's UDP port (PX4's onboard link: 14540)");
  std::uint8_t system_id = config::key(&system_id, "system_id", std::uint8_t{1}, "MAVLink system id of the vehicle");
  std::uint8_t component_id =
      config::key(&component_id, "component_id", std::uint8_t{1}, "MAVLink component id (1: the autopilot)");
  std::string imu_message = config::key(&imu_message, "imu_message", "highres_imu", {"highres_imu", "scaled_imu"},
                                        "IMU message streamed: highres_imu (PX4) or scaled_imu (ArduPilot)");
  double imu_rate_hz = config::key(&imu_rate_hz, "imu_rate_hz", 200.0, {1.0, 1000.0}, "IMU messages per second");
  double heartbeat_period_s =
      config::key(&heartbeat_period_s, "heartbeat_period_s", 1.0, config::positive, "Seconds between HEARTBEATs");
  double system_time_period_s = config::key(&system_time_period_s, "system_time_period_s", 1.0, config::positive,
                                            "Seconds between SYSTEM_TIME messages");
  // The FC's clock (time since boot, the IMU's stamps): fc = true_time * (1 + drift) + boot_offset.
  double boot_offset_s = config::key(&boot_offset_s, "boot_offset_s", 42.0, {0.0, 1e7},
                                     "The flight controller's time since boot at the simulation's start, s");
  double clock_drift_ppm =
      config::key(&clock_drift_ppm, "clock_drift_ppm", 15.0, {-1e3, 1e3}, "The flight controller clock's rate error, ppm");
};

void validate(const FlightControllerConfig& config, const std::string& where = "FlightControllerConfig");

}  // namespace thermolio::sim
