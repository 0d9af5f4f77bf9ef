#pragma once
// A Livox SDK1 LiDAR on real UDP sockets, for the simulator's live mode and the driver's tests: the same
// driver code that talks to a Mid-70 or an Avia talks to this.
//
//   SphereSource points(avia_scan_pattern_config());
//   StationaryImuSource imu;
//   LivoxEmulator device(config, points, &imu);   // power-on: the device clock starts
//   device.start();                               // broadcasting until a host handshakes
//
// Behaviour (as the SDK1 protocol page describes a device):
//   - no host: a broadcast (code, type) every broadcast_period_s to broadcast_address:broadcast_port, sent
//     from the command socket, so its source port is the command port;
//   - handshake (host IP, data/cmd/IMU ports): ack to the host's command port, start the heartbeat watch;
//     the device then answers only that host's IP; a handshake from another IP is refused (return code 1);
//   - handshake as the Livox SDK sends it (packet type 1) or as a command (type 0);
//   - for startup_s after power-on: initialising (heartbeat ack work state 0, progress in %; start sampling
//     refused with code 1), then normal;
//   - coordinate system (0/5): the one the configured data type sends is acked, the other refused (not
//     switched at run time); return mode (1/6, 1/7): single first/strongest with data types 0..3, dual with
//     4 and 5, others refused;
//   - heartbeat: ack with work state 1 (normal) and the status code; start/stop sampling; IMU push
//     frequency set/get (refused, code 1, by a model without IMU); device info; disconnect; anything else
//     is acked with return code 1;
//   - a host silent for heartbeat_timeout_s is dropped: sampling and IMU push stop, broadcasting resumes;
//   - while sampling: point packets to host_ip:data_port, paced in real time (LivoxPacketMaker), IMU
//     packets to host_ip:imu_port (the data port if 0) while the push is on.
// stop() closes the sockets and forgets the host but keeps the device clock running (a cable pulled, not a
// power cycle); start() again binds the same command port.
//
// Threads: one for commands and broadcasts, one paced sender. The sources are called only from the sender
// and must outlive the emulator.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/livox/CommandFrame.hpp"
#include "common/net/UdpSocket.hpp"
#include "sim/livox/EmulatedSources.hpp"
#include "sim/livox/LivoxEmulatorConfig.hpp"
#include "sim/livox/LivoxPacketMaker.hpp"

namespace thermolio::sim {

struct LivoxHostLink {
  std::string host_ip;
  std::uint16_t data_port = 0;
  std::uint16_t cmd_port = 0;
  std::uint16_t imu_port = 0;
};

struct LivoxEmulatorCounters {
  std::uint64_t broadcasts_sent = 0;
  std::uint64_t point_packets_sent = 0;
  std::uint64_t imu_packets_sent = 0;
  std::uint64_t send_failures = 0;        // datagrams the kernel refused
  std::uint64_t packets_skipped_late = 0; // point packets skipped because the sender fell behind
  std::uint64_t packets_lost_simulated = 0;  // point packets not sent: packet_loss_fraction
  std::uint64_t commands_received = 0;
  std::uint64_t commands_ignored = 0;     // from a host that is not connected
  std::uint64_t malformed_commands = 0;
  std::uint64_t handshakes = 0;
  std::uint64_t refused_while_initialising = 0;  // start sampling within startup_s of power-on
  std::uint64_t hosts_dropped_by_timeout = 0;
  double send_thread_cpu_s = 0;           // CPU time of the paced sender since start()
  // How late point packets left against the instant their last shot fired (wake-up latency; the batch's
  // earlier packets wait for its last): the smallest is the floor any receiver's clock mapping sees.
  double min_send_lateness_s = 0;
  double max_send_lateness_s = 0;
};

class LivoxEmulator {
 public:
  // Throws std::invalid_argument for a config validate() refuses. imu may be null (no IMU packets; a
  // Mid-70 never sends any).
  LivoxEmulator(const LivoxEmulatorConfig& config, LidarPointSource& points, ImuSource* imu = nullptr);
  ~LivoxEmulator();
  LivoxEmulator(const LivoxEmulator&) = delete;
  LivoxEmulator& operator=(const LivoxEmulator&) = delete;

  // Binds and starts the threads. Throws std::system_error when the command port cannot be bound.
  void start();
  void stop();  // idempotent

  const LivoxEmulatorConfig& config() const { return config_; }
  std::uint16_t command_port() const;  // the bound port (the ephemeral one when the config says 0)

  std::optional<LivoxHostLink> connected_host() const;
  bool sampling() const;
  bool imu_push_enabled() const;
  LivoxEmulatorCounters counters() const;

  // A new status code for data packets and heartbeat acks; a non-zero one is also pushed to the host
  // (abnormal status message, general set 0 id 7).
  void set_status_code(std::uint32_t status_code);

  // The truth for time-mapping tests: the host CLOCK_REALTIME instant (ns) at which the device clock read
  // device_ns (power-on realtime + true time of that device stamp).
  std::int64_t true_realtime_ns(std::int64_t device_ns) const;
  double shot_rate_hz() const { return maker_.shot_rate_hz(); }

  // Test mode (config.record_sent): copies of every datagram sent, in send order.
  std::vector<livox::Bytes> sent_point_packets() const;
  std::vector<livox::Bytes> sent_imu_packets() const;

 private:
  using Clock = std::chrono::steady_clock;
  double now_true_s() const;
  void command_loop();
  void send_loop();
  void handle_command(std::span<const std::byte> datagram, const sockaddr_in& from);
  void reply(const livox::Frame& ack);
  void drop_host_locked();

  LivoxEmulatorConfig config_;
  LivoxPacketMaker maker_;
  bool model_has_imu_;
  Clock::time_point power_on_steady_;
  std::int64_t power_on_realtime_ns_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool running_ = false;
  std::uint16_t bound_command_port_ = 0;
  net::UdpSocket command_socket_;
  net::UdpSocket data_socket_;
  std::optional<LivoxHostLink> host_;
  sockaddr_in host_cmd_address_{};
  sockaddr_in host_data_address_{};
  sockaddr_in host_imu_address_{};
  Clock::time_point host_last_heard_{};
  bool sampling_ = false;
  bool imu_push_ = false;
  std::uint8_t return_mode_ = 0;  // as set by the host (SetReturnModeRequest); 0 single first
  std::uint32_t status_code_;
  LivoxEmulatorCounters counters_;
  std::vector<livox::Bytes> sent_points_;
  std::vector<livox::Bytes> sent_imu_;
  std::uint64_t next_imu_index_ = 0;  // persists across stop/start: the IMU source sees every tick once

  std::atomic<bool> stop_requested_{false};
  std::thread command_thread_;
  std::thread send_thread_;
};

}  // namespace thermolio::sim
