#pragma once
// The tunables of the Livox SDK1 host driver, units in the names. Defaults suit a real LiDAR on the Livox
// default LAN (device 192.168.1.1xx, host 192.168.1.50, broadcasts to port 55000, commands to 65000).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/timesync/ClockSyncConfig.hpp"

namespace thermolio::drivers {

// Which device to take: a broadcast code (the serial on the label), an IPv4 address, or both (both must
// match). An empty field matches anything.
struct LivoxDeviceSelector {
  std::string broadcast_code;
  std::string ip;
};

struct LivoxDriverConfig {
  // The first broadcasting device matching any selector is taken; empty = the first device found. One
  // driver serves one LiDAR (its "lidar" and "imu" health entries); run one driver per device.
  std::vector<LivoxDeviceSelector> devices;

  // The host address the device is told to send to (handshake). Must be this host's address on the LiDAR's
  // network; 127.0.0.1 with the simulator on loopback.
  std::string host_address = "192.168.1.50";
  // Where broadcasts are received: 0.0.0.0 (any interface) on a real network; 127.0.0.1 in tests.
  std::string listen_address = "0.0.0.0";
  std::uint16_t broadcast_port = 55000;  // 0 = ephemeral (tests; see LivoxDriver::ports())
  // Host ports told to the device in the handshake; 0 = ephemeral. The data and command sockets are bound
  // on host_address. IMU packets go to imu_port (its own socket); IMU packets arriving on the data port
  // are accepted too.
  std::uint16_t data_port = 0;
  std::uint16_t cmd_port = 0;
  std::uint16_t imu_port = 0;
  // The device's command port. SDK1 devices listen on 65000; 0 = the source port of the device's
  // broadcast (the emulator on an ephemeral port in tests).
  std::uint16_t device_command_port = 65000;

  // Heartbeats keep the device's host slot (it drops a host after ~3 s of silence). 0 = never send one
  // (tests of the device's timeout).
  double heartbeat_period_s = 1.0;
  // A command without its ack in this time is sent again, up to command_retries more times.
  double ack_timeout_s = 0.5;
  int command_retries = 3;
  // The link is lost when no heartbeat ack (heartbeats on) or no data (sampling) arrived for this long:
  // the driver goes LOST, searches for the device again and re-handshakes.
  double reconnect_after_s = 3.0;
  // Connected but no point (or IMU) packet for this long: STALLED.
  double stall_timeout_s = 0.5;

  // nullopt = accept point data types 0..5 as they come; otherwise packets of another point type are
  // counted as malformed (a device configured differently than the pipeline expects).
  std::optional<std::uint8_t> expected_data_type;
  // Ask the device to push its IMU (Avia, Horizon). The Mid-70 has none; its "imu" entry is then
  // NOT_CONFIGURED.
  bool enable_imu = true;
  // Time between firings; 0 = the model's (Mid-70 10 us, Avia/Horizon 4.167 us). Used for per-point stamps
  // and loss detection.
  double point_interval_ns = 0.0;
  // The IMU push rate (SDK1 knows only 200 Hz); the expected gap between IMU stamps.
  double imu_rate_hz = 200.0;
  // A jump of the device stamps larger than this (or backwards) is a discontinuity (device reboot, clock
  // set), not lost packets.
  double max_gap_s = 60.0;

  // Device clock -> host clock (see common/timesync/ClockSync.hpp). The driver feeds it (device time at which
  // the packet was complete, kernel receive time) per point packet; it restarts with every handshake,
  // since a reconnect may follow a device reboot.
  timesync::ClockSyncConfig clock_sync;

  // Kernel receive buffer asked for the data socket: 4 MiB holds 1.2 s of Avia data if the receive thread
  // is held up (the kernel caps it at net.core.rmem_max).
  int receive_buffer_bytes = 4 << 20;
};

// Throws std::invalid_argument naming the field and value that is out of range.
void validate(const LivoxDriverConfig& config);

}  // namespace thermolio::drivers
