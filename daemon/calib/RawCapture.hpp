#pragma once
// calib-capture's recording: the daemon's own raw streams (thermolio/raw/lidar, raw/imu, raw/thermal, this
// device only) for duration_s into one MCAP file, in exactly the layout thermolio-record and
// `thermolio-sim --record` write (common/recording/TopicChannels: the published CDR bytes as they are, one
// omgidl schema per type, a channel per topic and device), so the offline procedures and
// `thermolio-daemon --replay` read it like any recording.
//
// It reads the raw topics through the daemon's participant (local delivery, no network), so the raw topics
// must be published (raw.publish). Its own thread takes and writes the samples, flushing at least once a
// second, so the command thread stays free: calib-capture replies at once and the status says how far the
// capture is.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "common/dds/Participant.hpp"

namespace thermolio::daemon {

struct RawCaptureConfig {
  std::filesystem::path path;  // the MCAP file to write (its folder is created)
  std::string device_id;       // only this device's samples
  double duration_s = 15.0;    // the paper's static scan; (0, max_duration_s]
  double max_duration_s = 600.0;
  uint64_t max_bytes = 8ull << 30;  // stop early once the file reaches this (a full disk is not a crash)
  double flush_period_s = 1.0;

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

struct RawCaptureProgress {
  enum class State { Recording, Done, Failed };
  State state = State::Recording;
  double elapsed_s = 0;
  uint64_t lidar_packets = 0, imu_samples = 0, thermal_frames = 0;
  int64_t first_stamp_ns = 0, last_stamp_ns = 0;  // sample stamps (source times), 0 while none
  uint64_t bytes = 0;
  std::string error;  // why it failed or stopped early
};

const char* to_string(RawCaptureProgress::State state);

class RawCapture {
 public:
  // Called once on the capture thread when the file is closed (done or failed).
  using DoneCallback = std::function<void(const RawCaptureProgress&)>;

  // Creates the readers and opens the file (throws std::runtime_error naming the path, std::invalid_argument
  // for a bad config); recording starts right away on its own thread.
  RawCapture(dds::Participant& participant, RawCaptureConfig config, DoneCallback on_done = {});
  ~RawCapture();  // cancels and joins
  RawCapture(const RawCapture&) = delete;
  RawCapture& operator=(const RawCapture&) = delete;

  RawCaptureProgress progress() const;
  bool finished() const { return finished_.load(); }
  // Stops early; the file is closed with what was recorded.
  void cancel();
  const RawCaptureConfig& config() const { return config_; }

 private:
  struct Impl;
  void run();

  RawCaptureConfig config_;
  DoneCallback on_done_;
  std::unique_ptr<Impl> impl_;
  mutable std::mutex mutex_;
  RawCaptureProgress progress_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> finished_{false};
  std::thread thread_;
};

}  // namespace thermolio::daemon
