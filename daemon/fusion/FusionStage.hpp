#pragma once
// The daemon's thermal fusion stage (issue 5 §2): between the LIO stage and the publishers, the thread around
// fusion::FusionPipeline (common/fusion/FusionPipeline.hpp says what the fusion does: which frames paint
// which scans, when a scan is complete, what its cloud carries, sessions, calibration changes). The camera
// callback copies each thermal frame into one bounded queue, the LIO stage's scan callback moves each
// processed scan into another (both drop the oldest on overload, counted in Health as "fusion/frames" and
// "fusion/scans"; a replay waits while either is half full), and the stage's worker (daemon/pipeline/
// StageWorker) hands them to the pipeline with the monotonic clock's time (live, a scan also stops waiting
// for frames after camera_timeout_s of wall time) and every completed scan to the cloud callback.
//
// Order: one scan at a time, and before it every frame queued so far: a frame is always queued before the
// scan that needs it (the LIO emits a scan only after data later than its frames), so the scan finds its
// frames held whatever the threads' timing (a replay gives the same result on any machine).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common/fusion/FusedScan.hpp"
#include "common/fusion/FusionPipeline.hpp"
#include "common/lio/LioState.hpp"
#include "common/status/HealthSnapshot.hpp"
#include "daemon/drivers/SensorDriver.hpp"
#include "daemon/fusion/FusionStageConfig.hpp"
#include "daemon/pipeline/BoundedQueue.hpp"
#include "daemon/pipeline/StageWorker.hpp"

namespace thermolio::fusion {
class ThermalVoxelMap;
}

namespace thermolio::daemon {

// The rig's camera part the stage fuses with, replaced while it runs (calib-apply, calib-rollback).
using FusionCalibration = fusion::FusionCalibration;
// One completed scan for thermolio/cloud.
using FusedScan = fusion::FusedScan;

struct FusionStageCounters : fusion::FusionPipelineCounters {
  uint64_t callback_errors = 0;  // exceptions of the pipeline (logged once) or the cloud callback
};

class FusionStage {
 public:
  // Called on the fusion thread for every completed scan, in scan order; must return quickly.
  using CloudCallback = std::function<void(FusedScan&&)>;

  // Validates the config (std::invalid_argument naming the field), builds the pipeline, starts the thread.
  explicit FusionStage(FusionStageConfig config, CloudCallback on_cloud = {});
  ~FusionStage();
  FusionStage(const FusionStage&) = delete;
  FusionStage& operator=(const FusionStage&) = delete;

  // Camera thread: queue the frame (never blocks beyond the queue's lock).
  void push_frame(drivers::ThermalFrame&& frame);
  // LIO thread: queue the processed scan.
  void push_scan(lio::ScanResult&& scan);

  // Waits until everything queued so far was processed; with end_of_stream also fuses the frames still
  // waiting for points that will not come and completes every scan. False on timeout.
  bool drain(double timeout_s, bool end_of_stream = false);
  // A source that can wait (a replay) should: a queue is more than half full, or the held frames are far
  // ahead of the scans while scans still arrive.
  bool backlogged() const;
  // "fusion/frames" (queued + held frames) and "fusion/scans".
  std::vector<status::QueueStatus> queue_health() const;
  FusionStageCounters counters() const;

  // The thermal map under the stage's lock (the fusion thread holds it while the pipeline may add to it: each
  // add_scan, poll and finish call; the tile publisher and `save` read it). `fn` must be quick or copy what
  // it needs.
  void with_map(const std::function<void(fusion::ThermalVoxelMap&)>& fn);
  void read_map(const std::function<void(const fusion::ThermalVoxelMap&)>& fn) const;

  // Stops the thread (idempotent); whatever is still queued is left unprocessed.
  void stop();

  // Any thread: every frame fused from now on (those already held included) uses `calibration`. The models
  // are built here, so a bad calibration throws std::invalid_argument (naming what is wrong: another image
  // size, an invalid camera or radiometry) and the one in use stays.
  void set_calibration(const FusionCalibration& calibration);
  // The revision of the calibration the fusion thread fuses with (it takes a new one before its next frame).
  int64_t calibration_revision() const;

 private:
  void pass(std::chrono::milliseconds wait, uint64_t& handled);
  void take_new_calibration();
  void hand_out(std::vector<FusedScan>&& scans);
  void publish_counters();

  FusionStageConfig config_;
  CloudCallback on_cloud_;
  BoundedQueue<drivers::ThermalFrame> frames_;
  BoundedQueue<lio::ScanResult> scans_;

  // The worker calls it; the map (pipeline_->map()) also under map_mutex_, which the worker holds whenever it
  // calls what may write the map (add_scan, poll, finish).
  std::unique_ptr<fusion::FusionPipeline> pipeline_;
  mutable std::mutex map_mutex_;
  uint64_t errors_ = 0;  // worker only, published in counters_
  bool error_logged_ = false;

  mutable std::mutex
      mutex_;  // guards what the worker publishes for other threads and the pending calibration
  FusionStageCounters counters_;
  std::size_t held_count_ = 0;
  std::unique_ptr<fusion::PreparedCalibration> pending_calibration_;
  int64_t calibration_revision_ = 0;
  std::atomic<int64_t> last_scan_mono_ns_{0};

  StageWorker worker_;
};

}  // namespace thermolio::daemon
