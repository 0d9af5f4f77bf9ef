#pragma once
// The Livox SDK1 host (Mid-40/Mid-70/Avia/Horizon over UDP), written by hand: the Livox SDK is not packaged
// for Debian, and SDK1 is a small protocol (common/livox holds the wire formats).
//
//   LivoxDriver lidar(config, {.on_points = ..., .on_imu = ...});
//   lidar.start();           // searching -> connecting -> streaming, reconnecting by itself
//   lidar.status();          // {"lidar", "imu"} for Health
//
// What it does, in order: listen for device broadcasts on broadcast_port; take the first device matching
// config.devices; handshake (host IP, data/cmd/IMU ports; sent as the Livox SDK sends it, packet type 1, to
// the device's command port 65000; IMU to the data port unless separate_imu_port); heartbeat until an ack
// reports the normal work state (a device spinning up says "initialising"); start sampling; enable the IMU push (models with
// an IMU, if enable_imu); heartbeat every heartbeat_period_s and read the acks (work state, status code);
// receive point packets (types 0..5) and IMU packets (type 6) and deliver them, parsed, with host stamps.
// Commands without an ack are retried (ack_timeout_s, command_retries). No heartbeat ack, or no data while
// sampling, for reconnect_after_s: LOST, back to searching, handshake again; the next STREAMING counts a
// reconnect. Any datagram the parser refuses (or from an address that is not the device's) is counted as
// malformed and dropped.
//
// Stamps: point packet stamps are the device's (timestamp type 0: ns since power-on, or PTP/GPS/PPS
// time); a ClockSync per connection maps them to CLOCK_REALTIME, fed with (device time of the packet's last
// firing, kernel receive time), since a device sends a packet when its last point is measured. Loss is
// counted from stamp gaps (TimestampGapCounter), also across a reconnect when the device clock kept running.
//
// Health entries: "lidar": SEARCHING / CONNECTING / CONNECTED (sampling, no data yet) / STREAMING /
// STALLED / LOST (after a link loss, until connected again) / ERROR (device reports motor or system error,
// work state error, or refuses the handshake). "imu": as the lidar for models with an IMU;
// NOT_CONFIGURED for a model without one (Mid-70, Mid-40: nothing will ever stream, so it is not
// "searching") and when enable_imu is false; ERROR if the device refuses the IMU push.
//
// Threads: one receive thread runs the whole state machine with poll(); callbacks run on it and must return
// quickly. status(), ports() and the accessors are thread-safe.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "daemon/drivers/SensorDriver.hpp"
#include "daemon/drivers/lidar/LivoxDriverConfig.hpp"

namespace thermolio::drivers {

struct LivoxDriverPorts {
  std::uint16_t broadcast = 0;
  std::uint16_t data = 0;
  std::uint16_t cmd = 0;
  std::uint16_t imu = 0;
};

// The device in use, once found.
struct LivoxDeviceIdentity {
  std::string broadcast_code;
  std::string ip;
  std::uint8_t device_type = 0;
  std::string model;  // "avia", "mid70", ...
};

class LivoxDriver : public SensorDriver {
 public:
  // Throws std::invalid_argument for a config validate() refuses.
  LivoxDriver(const LivoxDriverConfig& config, LidarCallbacks callbacks);
  ~LivoxDriver() override;
  LivoxDriver(const LivoxDriver&) = delete;
  LivoxDriver& operator=(const LivoxDriver&) = delete;

  // Binds the sockets and starts the receive thread. A socket that cannot be bound (the host address not
  // on this machine yet, a port taken) does not throw: "lidar" (and "imu") report ERROR with the reason
  // and the thread retries every 2 s, so a daemon started before its network interface recovers alone.
  void start() override;
  void stop() override;
  std::vector<SensorLinkStatus> status() const override;

  LivoxDriverPorts ports() const;  // the bound ports (ephemeral ones resolved) once bound, else zeros
  std::optional<LivoxDeviceIdentity> device() const;
  // CPU time of the receive thread since start(), for the benchmark.
  double receive_thread_cpu_s() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;  // the state machine, sockets, ClockSync and parser buffers
};

}  // namespace thermolio::drivers
