#pragma once
// Emulator <-> driver over real UDP on 127.0.0.1 with ephemeral ports only (tests may run in parallel):
// the driver binds its broadcast port first, the emulator broadcasts there and listens on an ephemeral
// command port, which the driver learns from the broadcast's source port.
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "daemon/drivers/lidar/LivoxDriver.hpp"
#include "sim/livox/AnalyticSources.hpp"
#include "sim/livox/LivoxEmulator.hpp"
#include "sim/livox/LivoxPacketMaker.hpp"

namespace thermolio::test {

inline bool wait_until(const std::function<bool()>& condition, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return condition();
}

// The driver on 127.0.0.1 with ephemeral ports; the device's timings.
inline drivers::LivoxDriverConfig loopback_driver_config() {
  drivers::LivoxDriverConfig c;
  c.host_address = "127.0.0.1";
  c.listen_address = "127.0.0.1";
  c.broadcast_port = 0;
  c.device_command_port = 0;
  return c;
}

// Short timeouts so a test takes a second or two, not the real device's 3 s.
inline drivers::LivoxDriverConfig fast_driver_config() {
  drivers::LivoxDriverConfig c = loopback_driver_config();
  c.heartbeat_period_s = 0.1;
  c.ack_timeout_s = 0.2;
  c.command_retries = 3;
  c.reconnect_after_s = 0.6;
  c.stall_timeout_s = 0.3;
  return c;
}

// The emulator on 127.0.0.1 with an ephemeral command port, broadcasting every 50 ms to the driver's
// broadcast_port.
inline sim::LivoxEmulatorConfig loopback_emulator_config(livox::DeviceType type,
                                                         std::uint16_t broadcast_port) {
  sim::LivoxEmulatorConfig c;
  c.device_type = type;
  c.bind_address = "127.0.0.1";
  c.command_port = 0;
  c.broadcast_address = "127.0.0.1";
  c.broadcast_port = broadcast_port;
  c.broadcast_period_s = 0.05;
  return c;
}

inline sim::LivoxEmulatorConfig fast_emulator_config(livox::DeviceType type, std::uint16_t broadcast_port) {
  sim::LivoxEmulatorConfig c = loopback_emulator_config(type, broadcast_port);
  c.broadcast_code = type == livox::DeviceType::kMid70 ? "3GGDJ6K00100101" : "1PQDH7600100321";
  c.heartbeat_timeout_s = 0.5;
  c.startup_s = 0.2;  // the driver waits for "normal" each time; a real device takes seconds
  return c;
}

inline sim::LivoxScanPatternConfig pattern_for(livox::DeviceType type) {
  return type == livox::DeviceType::kMid70 ? sim::LivoxScanPatternConfig{} : sim::avia_scan_pattern_config();
}

struct ReceivedPoints {
  std::vector<std::uint8_t> bytes;
  std::int64_t device_ns = 0;
  std::int64_t host_ns = 0;
  std::int64_t receive_ns = 0;
  bool mapped = false;
  std::uint8_t data_type = 0;
  std::vector<livox::LidarPoint> points;
};

struct ReceivedImu {
  std::int64_t device_ns = 0;
  std::int64_t host_ns = 0;
  bool mapped = false;
  livox::ImuSample sample;
};

// Copies what the driver delivers (on its receive thread) for the test thread to inspect.
class Recorder {
 public:
  drivers::LidarCallbacks callbacks() {
    return {[this](const drivers::LidarPacket& p) {
              ReceivedPoints r;
              r.bytes.assign(p.bytes.begin(), p.bytes.end());
              r.device_ns = p.device_stamp_ns;
              r.host_ns = p.host_stamp_ns;
              r.receive_ns = p.host_receive_ns;
              r.mapped = p.host_stamp_mapped;
              r.data_type = p.parsed->header.data_type;
              r.points = p.parsed->points;
              std::lock_guard lock(mutex_);
              points_.push_back(std::move(r));
            },
            [this](const drivers::ImuReading& r) {
              std::lock_guard lock(mutex_);
              imu_.push_back({r.device_stamp_ns, r.host_stamp_ns, r.host_stamp_mapped, r.sample});
            }};
  }
  std::vector<ReceivedPoints> points() const {
    std::lock_guard lock(mutex_);
    return points_;
  }
  std::vector<ReceivedImu> imu() const {
    std::lock_guard lock(mutex_);
    return imu_;
  }
  std::size_t point_count() const {
    std::lock_guard lock(mutex_);
    return points_.size();
  }
  std::size_t imu_count() const {
    std::lock_guard lock(mutex_);
    return imu_.size();
  }

 private:
  mutable std::mutex mutex_;
  std::vector<ReceivedPoints> points_;
  std::vector<ReceivedImu> imu_;
};

// A driver listening first, then an emulator broadcasting to it.
struct Link {
  Link(livox::DeviceType type, const std::function<void(sim::LivoxEmulatorConfig&)>& tune_emulator = {},
       const std::function<void(drivers::LivoxDriverConfig&)>& tune_driver = {},
       const sim::SphereSourceConfig& sphere = {})
      : points(pattern_for(type), sphere), imu(sim::ImuNoiseModelConfig{}, false) {
    drivers::LivoxDriverConfig dc = fast_driver_config();
    if (tune_driver) tune_driver(dc);
    driver = std::make_unique<drivers::LivoxDriver>(dc, recorder.callbacks());
    driver->start();
    emulator_config = fast_emulator_config(type, driver->ports().broadcast);
    if (tune_emulator) tune_emulator(emulator_config);
    emulator = std::make_unique<sim::LivoxEmulator>(emulator_config, points, &imu);
    emulator->start();
  }
  ~Link() {
    driver->stop();
    emulator->stop();
  }

  drivers::SensorLinkStatus lidar() const { return driver->status().at(0); }
  drivers::SensorLinkStatus imu_status() const { return driver->status().at(1); }
  bool lidar_in(thermolio_msg_SensorState s) const { return lidar().state == s; }

  sim::SphereSource points;
  sim::StationaryImuSource imu;
  Recorder recorder;
  sim::LivoxEmulatorConfig emulator_config;
  std::unique_ptr<drivers::LivoxDriver> driver;
  std::unique_ptr<sim::LivoxEmulator> emulator;
};

// The shot index of a packet's first point, from its device stamp (the emulator's clock model inverted).
inline std::uint64_t first_shot_of(const sim::LivoxEmulatorConfig& config, sim::LidarPointSource& source,
                                   std::int64_t device_ns) {
  sim::LivoxPacketMaker maker(config, source, nullptr);
  return static_cast<std::uint64_t>(std::llround(maker.true_time_s(device_ns) * maker.shot_rate_hz()));
}

}  // namespace thermolio::test
