#pragma once
// The daemon's online refinement of T_cam_lidar (issue 14 §5): the thread around
// calib::OnlineExtrinsicRefiner (common/calib/online/OnlineExtrinsicRefiner.hpp says what it does). The LIO's
// scan callback copies each tracked scan into a bounded queue (the oldest dropped on overload, counted as
// "calibration/scans"; a replay waits while it is half full), the camera callback copies a frame only when
// the refiner will take it (about one every keyframe_interval_s), and the worker, at thread_nice, converts
// that frame to degC with the rig in force, builds views and solves. A proposal goes to the callback (the
// daemon hands it to the CalibrationService: held for calib-accept-online, or applied at once with
// calibration.online.mode apply).
//
// Order: frames are queued before the scans that cover them (the LIO emits a scan only after later data), and
// the worker takes every queued frame before each scan, so a replay gives the same views on any machine.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "common/calib/online/OnlineExtrinsicRefiner.hpp"
#include "common/lio/LioState.hpp"
#include "common/rig/RigCalibration.hpp"
#include "common/status/HealthSnapshot.hpp"
#include "daemon/calib/OnlineRefinementStageConfig.hpp"
#include "daemon/drivers/SensorDriver.hpp"
#include "daemon/pipeline/BoundedQueue.hpp"
#include "daemon/pipeline/StageWorker.hpp"

namespace thermolio::radiometry {
class RadiometricModel;
}

namespace thermolio::daemon {

class OnlineRefinementStage {
 public:
  // Called on the refinement's thread with the revision of the rig the proposal corrects; must return
  // quickly (the service applies or holds the rig).
  using ProposalCallback = std::function<void(const calib::RefinementProposal&, int64_t based_on_revision)>;

  // `rig`: the rig in force; T_lidar_body: the LIO's body frame in the LiDAR's (T_imu_lidar^-1 of the rig the
  // LIO started with). Validates the config (std::invalid_argument naming calibration.online.<key>).
  OnlineRefinementStage(OnlineRefinementStageConfig config, const rig::RigCalibration& rig,
                        const Eigen::Isometry3d& T_lidar_body, ProposalCallback on_proposal);
  ~OnlineRefinementStage();
  OnlineRefinementStage(const OnlineRefinementStage&) = delete;
  OnlineRefinementStage& operator=(const OnlineRefinementStage&) = delete;

  // LIO thread: a tracked scan is copied into the queue (an untracked one only tells the refiner to start
  // over).
  void push_scan(const lio::ScanResult& scan);
  // Camera thread: copied only when the refiner will take a frame of this exposure.
  void push_frame(const drivers::ThermalFrame& frame);
  // Any thread: a new rig in force (a proposal applied, calib-apply, calib-rollback).
  void set_in_force(const rig::RigCalibration& rig);

  bool drain(double timeout_s, bool end_of_stream = false);
  bool backlogged() const;
  status::QueueStatus queue_health() const;
  // The refiner's counters and its last view, solve and decision, for calib-show.
  nlohmann::json status_json() const;
  void stop();

 private:
  void pass(std::chrono::milliseconds wait, uint64_t& handled);
  void take_frame(drivers::ThermalFrame&& frame);

  OnlineRefinementStageConfig config_;
  ProposalCallback on_proposal_;
  BoundedQueue<lio::ScanResult> scans_;
  BoundedQueue<drivers::ThermalFrame> frames_;
  std::unique_ptr<calib::OnlineExtrinsicRefiner> refiner_;          // the worker's
  std::shared_ptr<const radiometry::RadiometricModel> radiometry_;  // the worker's
  int64_t revision_ = 0;                                            // the worker's: the rig in force

  mutable std::mutex mutex_;  // guards what follows
  std::optional<rig::RigCalibration> pending_rig_;
  nlohmann::json status_;
  std::atomic<int64_t> next_frame_ns_{0};  // the refiner wants no frame exposed before this
  bool niced_ = false;
  bool error_logged_ = false;
  uint64_t errors_ = 0;

  StageWorker worker_;
};

}  // namespace thermolio::daemon
