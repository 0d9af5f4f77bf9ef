#pragma once
// A flight controller's MAVLink stream to a companion computer over UDP, for the simulator's live mode with an
// external IMU (a Mid-70 on a drone: the autopilot's IMU is the rig's): HEARTBEAT and SYSTEM_TIME once a
// second, the IMU (HIGHRES_IMU as PX4 sends it, or SCALED_IMU as ArduPilot does) at imu_rate_hz stamped with
// the FC's own clock (time since boot, with an offset and a drift), and TIMESYNC answered as PX4 answers it
// (tc1 = the FC's time in ns when the request arrived, ts1 echoed). The IMU samples come from an ImuSource
// (the simulator's noise model on the trajectory), asked at the true time of each tick.
//
//   FlightControllerEmulator fc(config, imu);  // the FC boots: its clock starts
//   fc.start();                                // streaming to target_address:target_port
//
// Threads: one, which sends what is due and answers TIMESYNC in between (poll). The source is called only
// from it.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

#include "common/net/UdpSocket.hpp"
#include "sim/livox/EmulatedSources.hpp"
#include "sim/mavlink/FlightControllerConfig.hpp"

namespace thermolio::sim {

struct FlightControllerCounters {
  std::uint64_t imu_sent = 0;
  std::uint64_t heartbeats_sent = 0;
  std::uint64_t timesync_answered = 0;
  std::uint64_t malformed_received = 0;
  std::uint64_t send_failures = 0;
};

class FlightControllerEmulator {
 public:
  // Throws std::invalid_argument for a config validate() refuses. imu must outlive the emulator.
  FlightControllerEmulator(const FlightControllerConfig& config, ImuSource& imu);
  ~FlightControllerEmulator();
  FlightControllerEmulator(const FlightControllerEmulator&) = delete;
  FlightControllerEmulator& operator=(const FlightControllerEmulator&) = delete;

  void start();  // binds and starts the threads; throws std::system_error when the port cannot be bound
  void stop();   // idempotent

  std::uint16_t port() const;  // the bound port
  FlightControllerCounters counters() const;
  // The FC clock (ns since its boot) at a true time (ns since the emulator was made), and the host
  // (CLOCK_REALTIME) time of an FC stamp: the truth the tests score the driver's clock mapping against.
  std::int64_t fc_time_ns(double true_s) const;
  std::int64_t true_realtime_ns(std::int64_t fc_ns) const;

 private:
  void run();
  void answer(std::span<const std::byte> datagram, const sockaddr_in& from, std::int64_t receive_true_ns);
  void send(const std::vector<std::byte>& frame);
  double now_true_s() const;

  FlightControllerConfig config_;
  ImuSource& imu_;
  std::chrono::steady_clock::time_point boot_steady_;
  std::int64_t boot_realtime_ns_ = 0;
  net::UdpSocket socket_;
  sockaddr_in target_{};
  std::atomic<bool> stop_requested_{false};
  std::thread thread_;
  mutable std::mutex mutex_;
  FlightControllerCounters counters_;
  std::uint8_t sequence_ = 0;  // the thread's
};

}  // namespace thermolio::sim
