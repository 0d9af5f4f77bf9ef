#pragma once
// The tunables of the Livox SDK1 host driver, units in the names. Defaults suit a real LiDAR on the Livox
// default LAN (device 192.168.1.1xx, host 192.168.1.50, broadcasts to port 55000, commands to 65000).
#include <cstdint>
#include <string>
#include <vector>

#include "common/config/Key.hpp"
#include "common/config/TextRules.hpp"
#include "common/timesync/ClockSyncConfig.hpp"

namespace thermolio::drivers {

using config::Check;

// Which device to take: a broadcast code (the serial on the label), an IPv4 address, or both (both must
// match). An empty field matches anything.
struct LivoxDeviceSelector {
  std::string broadcast_code;
  std::string ip;
};

// A Livox broadcast code: the serial on the device's label, 1..15 of [A-Za-z0-9].
bool is_livox_broadcast_code(const std::string& text);

struct LivoxDriverConfig {
  // The first broadcasting device matching any selector is taken: the selectors in `devices` (code and
  // address together), every code in broadcast_codes, every address in device_addresses; none at all = the
  // first device found. One driver serves one LiDAR (its "lidar" and "imu" health entries); run one driver
  // per device.
  std::vector<LivoxDeviceSelector> devices;
  std::vector<std::string> broadcast_codes = config::key(
      &broadcast_codes, "broadcast_codes", {},
      Check<std::string>{"1..15 of A-Z a-z 0-9", is_livox_broadcast_code},
      "Livox broadcast codes (serials) to accept; with device_addresses: the first broadcasting device "
      "matching any entry is taken; both empty: the first device found");
  std::vector<std::string> device_addresses =
      config::key(&device_addresses, "device_addresses", {},
                  Check<std::string>{config::kIpv4Rule, config::is_ipv4_address},
                  "IPv4 addresses of Livox devices to accept (see broadcast_codes)");

  // Must be this host's address on the LiDAR's network; 127.0.0.1 with the simulator on loopback.
  std::string host_address =
      config::key(&host_address, "host_address", "192.168.1.50", {config::kIpv4Rule, config::is_ipv4_address},
                  "This host's address on the LiDAR's network, announced in the handshake; the data, command "
                  "and IMU sockets are bound on it (127.0.0.1 with the simulator)");
  // 0.0.0.0 (any interface) on a real network; 127.0.0.1 in tests.
  std::string listen_address =
      config::key(&listen_address, "listen_address", "0.0.0.0", {config::kIpv4Rule, config::is_ipv4_address},
                  "Address the broadcast socket is bound on: 0.0.0.0 = every interface");
  // 0 = ephemeral (tests; see LivoxDriver::ports()).
  std::uint16_t broadcast_port = config::key(
      &broadcast_port, "broadcast_port", 55000, {0, 65535},
      "UDP port where device broadcasts are received (Livox devices send to 55000); 0 = ephemeral");
  // Host ports told to the device in the handshake. The data and command sockets are bound on host_address.
  // IMU packets come to the data port, as the Livox SDK asks for them (its handshake names one port for
  // both); with separate_imu_port they go to imu_port, a socket of their own.
  std::uint16_t data_port =
      config::key(&data_port, "data_port", 0, {0, 65535},
                  "UDP port for point data, told to the device in the handshake; 0 = ephemeral");
  std::uint16_t cmd_port =
      config::key(&cmd_port, "cmd_port", 0, {0, 65535},
                  "UDP port for command acks, told to the device in the handshake; 0 = ephemeral");
  bool separate_imu_port =
      config::key(&separate_imu_port, "separate_imu_port", false,
                  "IMU packets to a socket of their own (imu_port) instead of the data port, which is what "
                  "the Livox SDK asks a device for");
  std::uint16_t imu_port =
      config::key(&imu_port, "imu_port", 0, {0, 65535},
                  "UDP port for IMU packets with separate_imu_port, told to the device in the handshake; 0 = "
                  "ephemeral");
  // SDK1 devices listen on 65000; 0 is the emulator on an ephemeral port in tests.
  std::uint16_t device_command_port = config::key(
      &device_command_port, "device_command_port", 65000, {0, 65535},
      "UDP port the device takes commands on (65000 on SDK1 devices); 0 = the source port of its broadcasts");

  // Heartbeats keep the device's host slot (it drops a host after ~3 s of silence).
  double heartbeat_period_s =
      config::key(&heartbeat_period_s, "heartbeat_period_s", 1.0, Check<double>{0.1, 2.0}.or_exactly(0.0),
                  "Seconds between heartbeats (a device drops a host after ~3 s without one); 0: never "
                  "(tests of the device's timeout)");
  double ack_timeout_s = config::key(&ack_timeout_s, "ack_timeout_s", 0.5, {config::positive, 5.0},
                                     "Seconds to wait for a command's ack before sending it again");
  int command_retries =
      config::key(&command_retries, "command_retries", 3, {0, 20},
                  "Times an unacknowledged command is sent again before the device is given up");
  // No heartbeat ack (heartbeats on) or no data (sampling) for this long: the driver goes LOST, searches
  // for the device again and re-handshakes.
  double reconnect_after_s =
      config::key(&reconnect_after_s, "reconnect_after_s", 3.0, {config::positive, 60.0},
                  "Seconds without heartbeat ack or data after which the link is lost and the device "
                  "searched for again; longer than heartbeat_period_s");
  double stall_timeout_s = config::key(&stall_timeout_s, "stall_timeout_s", 0.5, {config::positive, 10.0},
                                       "Seconds without point or IMU data while connected before the sensor "
                                       "is reported stalled; at most reconnect_after_s");

  // -1 = accept point data types 0..5 as they come; otherwise packets of another point type are counted as
  // malformed (a device configured differently than the pipeline expects).
  int expected_data_type = config::key(
      &expected_data_type, "expected_data_type", -1, {-1, 5},
      "Livox point data type the pipeline expects; packets of another type are counted malformed; -1 = any");
  // The Mid-70 has no IMU; its "imu" entry is then NOT_CONFIGURED.
  bool enable_imu = config::key(&enable_imu, "imu_enabled", true,
                                "Ask the device to push its IMU (Avia, Horizon; the Mid-70 has none)");
  // Not a key: false when another driver serves the rig's IMU (sensors.imu.driver: mavlink), so Health has
  // one "imu" entry, that driver's.
  bool report_imu_entry = true;
  // Used for per-point stamps and loss detection.
  double point_interval_ns =
      config::key(&point_interval_ns, "point_interval_ns", 0.0, {0.0, 1e9},
                  "Time between firings, ns; 0 = the model's (Mid-70 10 us, Avia/Horizon 4.167 us)");
  // SDK1 knows only 200 Hz.
  double imu_rate_hz = config::key(&imu_rate_hz, "imu_rate_hz", 200.0, config::positive,
                                   "The device's IMU push rate, Hz: the expected gap between IMU stamps");
  double max_gap_s = config::key(&max_gap_s, "max_gap_s", 60.0, config::positive,
                                 "A jump of the device stamps larger than this (s, or backwards) is a "
                                 "discontinuity (reboot, clock set), not lost packets");

  // Device clock -> host clock (see common/timesync/ClockSync.hpp). The driver feeds it (device time at which
  // the packet was complete, kernel receive time) per point packet; it restarts with every handshake,
  // since a reconnect may follow a device reboot.
  timesync::ClockSyncConfig clock_sync = config::group(&clock_sync, "clock_sync");

  // 4 MiB holds 1.2 s of Avia data if the receive thread is held up.
  int receive_buffer_bytes = config::key(
      &receive_buffer_bytes, "receive_buffer_bytes", 4 << 20, {0, 256 << 20},
      "Kernel receive buffer asked for the point-data socket, bytes (capped by net.core.rmem_max)");
};

// The keys' own checks and the rules across keys (selectors, distinct ports); throws
// config::KeyRefused (an std::invalid_argument) naming `where`.<key>.
void validate(const LivoxDriverConfig& config, const std::string& where = "LivoxDriverConfig");

}  // namespace thermolio::drivers
