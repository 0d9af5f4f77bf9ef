#pragma once
// The tunables of the MAVLink IMU driver (an external IMU: a flight controller's over UDP), units in the
// names. Defaults: a PX4 autopilot streaming its onboard link to this companion computer's UDP 14540.
#include <cstdint>
#include <string>

#include "common/config/Key.hpp"
#include "common/config/TextRules.hpp"
#include "common/timesync/ClockSyncConfig.hpp"

namespace thermolio::drivers {

struct MavlinkImuConfig {
  std::string listen_address =
      config::key(&listen_address, "listen_address", "0.0.0.0", {config::kIpv4Rule, config::is_ipv4_address},
                  "Address the MAVLink socket is bound on (0.0.0.0: every interface)");
  std::uint16_t listen_port = config::key(&listen_port, "listen_port", std::uint16_t{14540}, {0, 65535},
                                          "UDP port the flight controller streams to (PX4's onboard link: 14540); 0 = ephemeral");
  // 0 = the first autopilot heard.
  std::uint8_t system_id = config::key(&system_id, "system_id", std::uint8_t{0},
                                       "MAVLink system id of the vehicle to read (0: the first one heard)");
  // Which message is the IMU: auto takes HIGHRES_IMU when it comes, SCALED_IMU otherwise (RAW_IMU is raw
  // sensor counts and never used).
  std::string imu_message = config::key(&imu_message, "imu_message", "auto", {"auto", "highres_imu", "scaled_imu"},
                                        "IMU message to read: auto (HIGHRES_IMU if it comes, else SCALED_IMU), highres_imu, scaled_imu");
  double imu_rate_hz = config::key(&imu_rate_hz, "imu_rate_hz", 200.0, config::positive,
                                   "The stream's IMU rate, Hz: the expected gap between stamps (losses are counted from it)");
  // TIMESYNC: asked this often, its answers give the FC-to-host offset measured by round trip (Health).
  double timesync_period_s = config::key(&timesync_period_s, "timesync_period_s", 1.0, {0.0, 60.0},
                                         "Seconds between TIMESYNC requests to the flight controller; 0: never");
  std::uint8_t own_system_id = config::key(&own_system_id, "own_system_id", std::uint8_t{1},
                                           "This computer's MAVLink system id (the vehicle's, as a companion)");
  std::uint8_t own_component_id =
      config::key(&own_component_id, "own_component_id", std::uint8_t{191},
                  "This computer's MAVLink component id (191: MAV_COMP_ID_ONBOARD_COMPUTER)");
  double stall_timeout_s = config::key(&stall_timeout_s, "stall_timeout_s", 0.5, config::positive,
                                       "Seconds without an IMU message before the IMU is reported stalled");
  double lost_after_s = config::key(&lost_after_s, "lost_after_s", 3.0, config::positive,
                                    "Seconds without any message before the flight controller is reported lost");
  double max_gap_s = config::key(&max_gap_s, "max_gap_s", 60.0, config::positive,
                                 "A jump of the FC's stamps larger than this (or backwards) is a reboot, not lost samples");
  // FC clock -> host clock from the IMU stream itself (common/timesync/ClockSync.hpp), as for the LiDAR.
  timesync::ClockSyncConfig clock_sync = config::group(&clock_sync, "clock_sync");
};

// Throws config::KeyRefused naming where.key.
void validate(const MavlinkImuConfig& config, const std::string& where = "MavlinkImuConfig");

}  // namespace thermolio::drivers
