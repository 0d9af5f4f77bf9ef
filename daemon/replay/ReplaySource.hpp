#pragma once
// `thermolio-daemon --replay FILE.mcap`: a recording's raw topics (raw/lidar, raw/imu, raw/thermal, as
// thermolio-record or `thermolio-sim --record` wrote them) as the daemon's sensor source, so an inspection
// can be reprocessed with new calibration or parameters. It is a SensorDriver like the Livox and Aravis
// drivers: the same callbacks, the same Health entries.
//
// Samples keep their recorded stamps (stamp_ns, device_stamp_ns, receive_ns), and are delivered in the
// file's log-time order, paced by their log times scaled by rate (0: as fast as possible). So replaying a
// file twice gives the same samples with the same stamps, whatever the pacing.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "daemon/drivers/SensorDriver.hpp"

namespace thermolio::daemon {

struct ReplayConfig {
  std::filesystem::path path;
  std::string device_id;  // replay only this device's streams; empty: every device in the file
  double rate = 1.0;      // 1: recorded speed, 2: twice as fast, 0: as fast as possible
};

class ReplaySource final : public drivers::SensorDriver {
 public:
  // Opens the file and reads its summary right away: throws std::runtime_error naming the file when it
  // cannot be read, is not MCAP, or holds no raw sensor topic (for the device asked for).
  ReplaySource(ReplayConfig config, drivers::LidarCallbacks lidar, drivers::ThermalCallback thermal);
  ~ReplaySource() override;

  void start() override;
  void stop() override;
  std::vector<drivers::SensorLinkStatus> status() const override;

  // Polled before each delivery; while it returns true the replay waits (a consumer that cannot keep up
  // with an as-fast-as-possible replay slows it down instead of losing samples). Set before start().
  void set_backpressure(std::function<bool()> backlogged) { backlogged_ = std::move(backlogged); }

  // True once every message was delivered (or the file ended early at a damaged record).
  bool finished() const { return finished_.load(); }
  // Waits until finished() or timeout; false on timeout.
  bool wait_finished(double timeout_s) const;

 private:
  struct Stream {
    bool present = false;
    std::atomic<uint64_t> received{0};
    std::atomic<uint64_t> malformed{0};
  };
  void run();

  ReplayConfig config_;
  drivers::LidarCallbacks lidar_;
  drivers::ThermalCallback thermal_;
  std::function<bool()> backlogged_;
  Stream lidar_stream_, imu_stream_, thermal_stream_;
  mutable std::mutex mutex_;
  std::string error_;  // why the file ended early
  std::atomic<bool> stop_{false};
  std::atomic<bool> finished_{false};
  std::atomic<bool> started_{false};
  std::thread thread_;
};

}  // namespace thermolio::daemon
