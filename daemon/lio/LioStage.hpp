#pragma once
// The daemon's LIO stage: between the sensor drivers and the publishers, the thread around
// livox::LivoxLioPipeline (scan assembly from Livox packets into lio::LioPipeline; common/lio/LioPipeline.hpp
// says what the LIO does: estimator, re-initialisation, world frames). The drivers' callbacks copy each
// LiDAR packet and IMU reading into one bounded queue (arrival order kept; never blocks a driver; on
// overload the oldest item is dropped and counted in Health), and the stage's worker (daemon/pipeline/
// StageWorker) hands them to the pipeline and every processed scan to the trajectory, the statistics file
// and the scan callback (the publishers).
//
// A replay must not lose data: it polls backlogged() and waits (daemon/replay/ReplaySource.hpp), and at the
// end drain(end_of_stream = true) hands the assembler's last partial scan to the estimator and waits until
// everything queued was processed.
//
// Re-initialisation without restarting the daemon: request_reset() (the `lio-reset` command, a restart of
// acquisition) is taken before the next item; the pipeline re-initialises by itself on an IMU gap or a step
// back of the host clock, and on repeated divergence. Each starts a new trajectory segment.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/lio/LioState.hpp"
#include "common/livox/DataPacket.hpp"
#include "common/livox/scan/LivoxLioPipeline.hpp"
#include "common/status/HealthSnapshot.hpp"
#include "daemon/lio/LioStageConfig.hpp"
#include "daemon/lio/LioStatsFile.hpp"
#include "daemon/lio/TrajectoryRecorder.hpp"
#include "daemon/pipeline/BoundedQueue.hpp"
#include "daemon/pipeline/StageWorker.hpp"

namespace thermolio::daemon {

// What the publishers and Health read, refreshed by the LIO thread.
struct LioSnapshot {
  lio::LioState state;  // Estimator::latest(): the last update propagated to the newest IMU sample
  bool valid = false;   // false until the estimator produced a state
  uint64_t scans_processed = 0;
  uint64_t resets = 0;
};

// lidar_packets, imu_samples: taken from the queue; scans_added: assembled scans.
struct LioStageCounters : livox::LivoxLioPipelineCounters {
  uint64_t callback_errors = 0;  // exceptions from the scan callback (logged once)
};

class LioStage {
 public:
  // Called on the LIO thread for every processed scan, after the trajectory and the statistics took what
  // they need; must return quickly (copy or move into a queue).
  using ScanCallback = std::function<void(lio::ScanResult&&)>;

  // Validates the config (std::invalid_argument), opens the statistics file (std::runtime_error), starts the
  // thread.
  LioStage(LioStageConfig config, ScanCallback on_scan = {});
  ~LioStage();
  LioStage(const LioStage&) = delete;
  LioStage& operator=(const LioStage&) = delete;

  // Driver threads: copy and queue, never block beyond the queue's lock.
  void push_lidar(int64_t packet_stamp_ns, const livox::DataPacket& packet);
  void push_imu(int64_t stamp_ns, const livox::ImuSample& sample);

  // Any thread: the LIO thread resets the estimator before the next item.
  void request_reset(std::string why);

  // Waits until every item queued so far was processed (and, with end_of_stream, the assembler's partial
  // scan too). False on timeout.
  bool drain(double timeout_s, bool end_of_stream = false);
  // More than half the queue is waiting: a source that can wait (a replay) should.
  bool backlogged() const;
  status::QueueStatus queue_health() const { return queue_.health(); }

  LioSnapshot latest() const;
  lio::LioStatus status() const;
  LioStageCounters counters() const;
  const TrajectoryRecorder& trajectory() const { return trajectory_; }
  TrajectoryRecorder& trajectory() { return trajectory_; }

  // Stops the thread (idempotent); whatever is still queued is left unprocessed.
  void stop();

 private:
  // One queued input: a LiDAR packet (points non-empty or not) or an IMU reading (is_imu).
  struct Item {
    bool is_imu = false;
    int64_t stamp_ns = 0;
    livox::ImuSample imu;
    livox::DataPacket packet;
  };

  void pass(std::chrono::milliseconds wait, uint64_t& handled);
  void take_reset_request();
  void reset(const std::string& why);
  void hand_out(std::vector<lio::LioPipelineScan>&& scans);
  void refresh_snapshot(bool force);
  void note_status(const lio::LioState& state);

  LioStageConfig config_;
  ScanCallback on_scan_;
  BoundedQueue<Item> queue_;
  TrajectoryRecorder trajectory_;

  // The worker only.
  std::unique_ptr<livox::LivoxLioPipeline> pipeline_;
  std::unique_ptr<LioStatsFile> stats_;
  uint32_t trajectory_world_frame_ = 0;  // the pipeline's world frame of the trajectory's current segment
  int64_t last_snapshot_mono_ns_ = 0;
  uint64_t callback_errors_ = 0;
  std::optional<lio::LioStatus> logged_status_;

  mutable std::mutex mutex_;  // guards snapshot_, counters_, reset_why_
  LioSnapshot snapshot_;
  LioStageCounters counters_;
  std::optional<std::string> reset_why_;

  StageWorker worker_;
};

}  // namespace thermolio::daemon
