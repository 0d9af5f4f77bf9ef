#pragma once
// The LIO between the sensors' samples and the publishers as one single-threaded algorithm: no thread, no
// lock, no clock read, so a test drives it deterministically and daemon/lio/LioStage is only the thread
// around it. It takes IMU samples and assembled scans (points with host times; a sensor's packets are cut
// into scans on the driver side, e.g. common/livox/scan) in arrival order and adds to the Estimator what a
// running rig needs:
//   - re-initialisation: on request (reset()), on a gap in the IMU stream longer than reset_after_gap_s or a
//     step back of the host clock by as much (sensors stopped and started, clock stepped: propagating across
//     it would be meaningless), and when the estimator stays Diverged for reset_after_diverged_scans results
//     (it re-initialises by itself after one; should that not help, the pipeline starts it over);
//   - the world frame each processed scan's pose is in: a number that changes at every re-initialisation and
//     after every Diverged result, so a trajectory starts a new segment there (only Tracking and Degenerate
//     scans give a pose: before initialisation there is no world frame yet, and a diverged pose is not one);
//   - the map's size after each scan, for the per-scan statistics.
//
// When the estimator runs (a scan's result depends on the IMU the estimator holds then): add_imu runs the
// queued scans the new sample completes; add_scan only queues, poll() runs what is queued (a caller adds the
// scans one sensor packet completed, then polls). Results wait in the pipeline until poll() hands them out,
// in scan order.
//
// Stamps: int64 ns on the host clock, the raw topics' stamp_ns (the trajectory's time base).
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/lio/LioConfig.hpp"
#include "common/lio/LioPipelineConfig.hpp"
#include "common/lio/LioState.hpp"
#include "common/lio/LioTypes.hpp"

namespace thermolio::lio {

class Estimator;

// One processed scan as the pipeline hands it out.
struct LioPipelineScan {
  ScanResult result;
  // The world frame its pose is in: poses of different numbers are not comparable (a re-initialisation or a
  // divergence lies between them).
  uint32_t world_frame = 0;
  std::size_t map_points = 0;  // the estimator's map once this scan was taken

  // Tracking or Degenerate: the pose is the best there is and belongs in the trajectory.
  bool has_pose() const;
};

struct LioPipelineCounters {
  uint64_t imu_samples = 0;      // add_imu calls
  uint64_t scans_added = 0;      // add_scan calls
  uint64_t scans_processed = 0;  // results produced (handed out by poll() or waiting for it)
  uint64_t resets = 0;           // re-initialisations: requested, IMU gaps, repeated divergence
};

class LioPipeline {
 public:
  // Validates the config (std::invalid_argument naming the field) and builds the estimator.
  explicit LioPipeline(LioPipelineConfig config);
  ~LioPipeline();
  LioPipeline(const LioPipeline&) = delete;
  LioPipeline& operator=(const LioPipeline&) = delete;

  // First re-initialises when the sample is more than reset_after_gap_s after (or before) the previous one.
  void add_imu(const ImuSample& sample);
  void add_scan(Scan&& scan);
  // Runs the queued scans the IMU covers and hands out every result produced since the last call, in order.
  std::vector<LioPipelineScan> poll();
  // Back to Initialising, a new world frame from the next pose (results already produced keep theirs).
  void reset(const std::string& why);

  // The last update propagated with the IMU to the newest sample (Estimator::latest()).
  LioState latest() const;
  const LioPipelineCounters& counters() const { return counters_; }
  uint32_t world_frame() const { return world_frame_; }
  const Estimator& estimator() const { return *estimator_; }
  const LioPipelineConfig& config() const { return config_; }

 private:
  void process();
  void take(ScanResult&& result);

  LioPipelineConfig config_;
  std::unique_ptr<Estimator> estimator_;
  LioPipelineCounters counters_;
  std::vector<LioPipelineScan> done_;  // produced, not yet handed out
  std::optional<int64_t> last_imu_ns_;
  // Scans added to the estimator and not yet returned by it: it runs only while there are any. A reset zeroes
  // it (the estimator keeps the scans it holds; they come back, untracked, with the next scan's run).
  uint64_t scans_pending_ = 0;
  int diverged_scans_ = 0;  // consecutive Diverged results
  uint32_t world_frame_ = 0;
};

}  // namespace thermolio::lio
