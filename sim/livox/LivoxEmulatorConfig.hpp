#pragma once
// The tunables of the Livox SDK1 device emulator, units in the names. Defaults: an Avia on a LAN, as a real
// one behaves (broadcast to 255.255.255.255:55000 once a second, commands on 65000, drops a silent host
// after 3 s, extended cartesian points).
#include <array>
#include <cstdint>
#include <string>

#include "common/config/Key.hpp"
#include "common/livox/Commands.hpp"
#include "common/livox/DataPacket.hpp"

namespace thermolio::sim {

struct LivoxEmulatorConfig {
  // The device's identity in its broadcasts: the serial number, at most 15 characters (the broadcast's
  // 16-byte field, NUL-terminated).
  std::string broadcast_code =
      config::key(&broadcast_code, "broadcast_code", "1PQDH7600100321",
                  {"1 .. 15 characters",
                   [](const std::string& code) {
                     return !code.empty() && code.size() <= livox::kBroadcastCodeBytes - 1;
                   }},
                  "The device's broadcast code (its serial number), 1 .. 15 characters");
  livox::DeviceType device_type =
      config::key(&device_type, "device_type", livox::DeviceType::kAvia,
                  {{livox::DeviceType::kMid70, "mid70"},
                   {livox::DeviceType::kAvia, "avia"},
                   {livox::DeviceType::kHorizon, "horizon"}},
                  "The LiDAR model emulated (its device type, FoV and shot rate)");

  // Where the command socket listens (acks and broadcasts leave from it too, as on a real device).
  std::string bind_address =
      config::key(&bind_address, "bind_address", "127.0.0.1",
                  "Address the command socket listens on (acks and broadcasts leave from it)");
  // 0 = an ephemeral port (tests); see LivoxEmulator::command_port().
  std::uint16_t command_port =
      config::key(&command_port, "command_port", std::uint16_t{65000},
                  "UDP port the device takes commands on (65000 on SDK1 devices); 0 = ephemeral");

  // Where broadcasts go while no host is connected. A real device sends to 255.255.255.255:55000; on
  // loopback (no broadcast flag on lo) send to 127.0.0.1 and the driver's listen port instead.
  std::string broadcast_address =
      config::key(&broadcast_address, "broadcast_address", "255.255.255.255",
                  "Where discovery broadcasts go while no host is connected (127.0.0.1 "
                  "on loopback, which has no broadcast)");
  std::uint16_t broadcast_port =
      config::key(&broadcast_port, "broadcast_port", std::uint16_t{55000},
                  "UDP port discovery broadcasts go to (Livox hosts listen on 55000)");
  double broadcast_period_s = config::key(&broadcast_period_s, "broadcast_period_s", 1.0, config::positive,
                                          "Seconds between discovery broadcasts while no host is connected");

  // A connected host that sends nothing (no heartbeat, no command) for this long is dropped: sampling
  // stops and the device broadcasts again.
  double heartbeat_timeout_s =
      config::key(&heartbeat_timeout_s, "heartbeat_timeout_s", 3.0, config::positive,
                  "A connected host silent for this long (s) is dropped: sampling stops, broadcasts resume");

  // Start-up: for this long after power-on the device is initialising (motor spin-up): heartbeat acks say
  // work state 0 with the progress 0..100 %, and start sampling is refused (return code 1), so a host must
  // wait for work state 1 (normal), as the Livox SDK's samples do.
  double startup_s = config::key(&startup_s, "startup_s", 1.0, {0.0, 600.0},
                                 "Seconds after power-on the device reports work state 0 (initialising) and "
                                 "refuses to sample");

  // Point data type 0..5 (default 2, extended cartesian, what current firmware sends).
  std::uint8_t data_type =
      config::key(&data_type, "data_type", static_cast<std::uint8_t>(livox::DataType::kExtendedCartesian),
                  {0, static_cast<std::uint8_t>(livox::DataType::kDualExtendedSpherical)},
                  "Livox point data type 0 .. 5 (2: extended cartesian, what current firmware sends)");
  // Laser firings per second; 0 = the model's (Mid-70 100 000, Avia/Horizon 240 000). Benchmarks raise it.
  double shot_rate_hz =
      config::key(&shot_rate_hz, "shot_rate_hz", 0.0, {0.0, 1e8},
                  "Laser shots per second, Hz; 0: the model's (Mid-70 100 000, Avia 240 000)");
  // IMU samples per second when the host enables the push (the Avia's is 200 Hz).
  double imu_rate_hz = config::key(&imu_rate_hz, "imu_rate_hz", 200.0, config::positive,
                                   "IMU samples per second once the host enables the push, Hz (Avia: 200)");

  // Device clock (timestamp type 0, ns since power-on): device = true_time * (1 + drift) + offset, true time
  // counted from the emulator's construction ("power-on"). offset >= 0: the device clock never reads before
  // zero.
  double clock_offset_s =
      config::key(&clock_offset_s, "clock_offset_s", 0.0, {0.0, 1e9},
                  "Device clock reading at power-on, seconds (a device clock starts at 0)");
  double clock_drift_ppm =
      config::key(&clock_drift_ppm, "clock_drift_ppm", 0.0, {-1e4, 1e4}, "Device clock rate error, ppm");

  // The LiDAR status code in data packets and heartbeat acks (see common/livox/StatusCode.hpp); changed at
  // run time with LivoxEmulator::set_status_code.
  std::uint32_t status_code =
      config::key(&status_code, "status_code", std::uint32_t{0},
                  "LiDAR status code in data packets and heartbeat acks (0: all well)");
  std::array<std::uint8_t, 4> firmware_version =
      config::key(&firmware_version, "firmware_version", std::array<std::uint8_t, 4>{3, 8, 0, 0},
                  "Firmware version in the device-info ack, [major, minor, patch, build]");
  // Data packet header fields.
  std::uint8_t slot = config::key(&slot, "slot", std::uint8_t{1}, "Slot number in data packet headers");
  std::uint8_t lidar_id =
      config::key(&lidar_id, "lidar_id", std::uint8_t{1}, "LiDAR id in data packet headers");

  // Pacing: the send thread wakes once per this many point packets and sends what is due (2500 packets/s
  // at Avia rate: a wake every 1.6 ms instead of every 0.4 ms). Larger batches cost less CPU and add up to
  // (packets_per_wake - 1) packet periods of send delay to the earliest packets of a batch.
  int packets_per_wake = config::key(&packets_per_wake, "packets_per_wake", 4, {1, 1000},
                                     "The send thread wakes once per this many point packets (fewer wakes, "
                                     "more send delay)");
  // A send thread more than this behind real time (machine overloaded) skips packets instead of bursting,
  // so timestamps stay honest; skipped packets are counted (a receiver sees them as lost).
  double max_send_lag_s = config::key(&max_send_lag_s, "max_send_lag_s", 0.5, config::positive,
                                      "A send thread this far (s) behind real time skips packets instead of "
                                      "bursting them");

  // Simulated link loss: this fraction of point packets is not sent (which ones: PacketLoss with
  // packet_loss_seed, the same packets as a recording with the same seed loses); counted, not an error.
  double packet_loss_fraction = config::key(&packet_loss_fraction, "packet_loss_fraction", 0.0, {0.0, 1.0},
                                            "Fraction of point packets not sent (simulated link loss)");
  std::uint64_t packet_loss_seed = config::key(&packet_loss_seed, "packet_loss_seed", std::uint64_t{0},
                                               "Seed of which point packets are lost");

  // Test mode: keep a copy of every datagram sent (points and IMU) for comparison with what arrived.
  bool record_sent = config::key(&record_sent, "record_sent", false,
                                 "Keep a copy of every datagram sent (tests compare it with what arrived)");
};

// Throws config::KeyRefused (an std::invalid_argument) naming the field and value that is out of range.
void validate(const LivoxEmulatorConfig& config, const std::string& where = "LivoxEmulatorConfig");

}  // namespace thermolio::sim
