#pragma once
// The tunables of the Livox SDK1 device emulator, units in the names. Defaults: an Avia on a LAN, as a real
// one behaves (broadcast to 255.255.255.255:55000 once a second, commands on 65000, drops a silent host
// after 3 s, extended cartesian points).
#include <array>
#include <cstdint>
#include <string>

#include "common/livox/Commands.hpp"
#include "common/livox/DataPacket.hpp"

namespace thermolio::sim {

struct LivoxEmulatorConfig {
  // The device's identity in its broadcasts: the serial number, at most 15 characters.
  std::string broadcast_code = "1PQDH7600100321";
  livox::DeviceType device_type = livox::DeviceType::kAvia;  // kMid70, kAvia or kHorizon

  // Where the command socket listens (acks and broadcasts leave from it too, as on a real device).
  std::string bind_address = "127.0.0.1";
  std::uint16_t command_port = 65000;  // 0 = an ephemeral port (tests); see LivoxEmulator::command_port()

  // Where broadcasts go while no host is connected. A real device sends to 255.255.255.255:55000; on
  // loopback (no broadcast flag on lo) send to 127.0.0.1 and the driver's listen port instead.
  std::string broadcast_address = "255.255.255.255";
  std::uint16_t broadcast_port = 55000;
  double broadcast_period_s = 1.0;

  // A connected host that sends nothing (no heartbeat, no command) for this long is dropped: sampling
  // stops and the device broadcasts again.
  double heartbeat_timeout_s = 3.0;

  // Point data type 0..5 (default 2, extended cartesian, what current firmware sends).
  std::uint8_t data_type = static_cast<std::uint8_t>(livox::DataType::kExtendedCartesian);
  // Laser firings per second; 0 = the model's (Mid-70 100 000, Avia/Horizon 240 000). Benchmarks raise it.
  double shot_rate_hz = 0.0;
  // IMU samples per second when the host enables the push (the Avia's is 200 Hz).
  double imu_rate_hz = 200.0;

  // Device clock (timestamp type 0, ns since power-on): device = true_time * (1 + drift) + offset, true time
  // counted from the emulator's construction ("power-on"). offset >= 0: the device clock never reads before
  // zero.
  double clock_offset_s = 0.0;
  double clock_drift_ppm = 0.0;

  // The LiDAR status code in data packets and heartbeat acks (see common/livox/StatusCode.hpp); changed at
  // run time with LivoxEmulator::set_status_code.
  std::uint32_t status_code = 0;
  std::array<std::uint8_t, 4> firmware_version{3, 8, 0, 0};  // the device-info ack
  std::uint8_t slot = 1;      // data packet header fields
  std::uint8_t lidar_id = 1;

  // Pacing: the send thread wakes once per this many point packets and sends what is due (2500 packets/s
  // at Avia rate: a wake every 1.6 ms instead of every 0.4 ms). Larger batches cost less CPU and add up to
  // (packets_per_wake - 1) packet periods of send delay to the earliest packets of a batch.
  int packets_per_wake = 4;
  // A send thread more than this behind real time (machine overloaded) skips packets instead of bursting,
  // so timestamps stay honest; skipped packets are counted (a receiver sees them as lost).
  double max_send_lag_s = 0.5;

  // Simulated link loss: this fraction of point packets is not sent (which ones: PacketLoss with
  // packet_loss_seed, the same packets as a recording with the same seed loses); counted, not an error.
  double packet_loss_fraction = 0.0;
  std::uint64_t packet_loss_seed = 0;

  // Test mode: keep a copy of every datagram sent (points and IMU) for comparison with what arrived.
  bool record_sent = false;
};

// Throws std::invalid_argument naming the field and value that is out of range.
void validate(const LivoxEmulatorConfig& config);

}  // namespace thermolio::sim
