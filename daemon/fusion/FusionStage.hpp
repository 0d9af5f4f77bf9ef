#pragma once
// The daemon's thermal fusion stage (issue 5 §2): between the LIO stage and the publishers. The camera
// callback copies each thermal frame into one bounded queue, the LIO stage's scan callback moves each
// processed scan into another (both drop the oldest on overload, counted in Health as "fusion/frames" and
// "fusion/scans"; a replay waits while either is half full), and the stage's own thread:
//   - adds each scan's IMU-rate body poses (ScanResult::body_track) to a fusion::PoseTrack and keeps the
//     world points of the last scans (the current and the previous one, more when window_s needs them);
//   - fuses each thermal frame once the pose track covers its exposure and the points within +-window_s/2 of
//     it have arrived (a scan ending at or after t + window_s/2): those points are painted, every retained
//     point takes part in the occlusion z-buffer, with normals (fusion::estimate_normals), the body pose
//     interpolated at the exposure and |omega| for the blur weight (fusion::FrameFusion);
//   - adds every observation to the thermal voxel map (fine voxels while the scan's LIO state is
//     stationary) and to a weighted mean temperature per point of its scan;
//   - hands a scan to the cloud callback once it is complete: every frame up to its end + window_s/2 was
//     fused, or none can come (no frame for camera_timeout_s: camera absent or stopped), or it waited
//     camera_timeout_s (wall time) anyway, or the end of the stream was reached. Scans leave in order.
//
// The cloud a scan becomes: only its painted points, each with its weighted mean temperature (the codec
// carries no NaN, and a viewer colouring by temperature has nothing to show for an unpainted point); a scan
// without any painted point (no camera, the camera looking elsewhere, LIO not tracking) goes out with all its
// points and no temperature column, as the LIO publisher would send it, so the geometry never disappears.
//
// Frames: counted as unmatched when no pose covers their exposure (before the LIO tracks, across a
// re-initialisation) and dropped; a frame whose size differs from the rig's intrinsics is counted and
// logged once, never fused.
//
// LIO re-initialisation (a scan that seeds a new LIO map, or a scan that is not tracked after tracked ones):
// the world frame changes, so the pose track and the retained points are cleared and the thermal map starts
// a new session (ThermalVoxelMap::begin_session): what was mapped so far stays in the map with its session
// index, new observations carry the new one. The two sessions' world frames differ; VoxelRecord's
// session_index tells them apart for an export that wants only one.
#include <Eigen/Geometry>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/camera/CameraIntrinsics.hpp"
#include "common/codec/ThermalCloud.hpp"
#include "common/fusion/FusionConfig.hpp"
#include "common/lio/LioState.hpp"
#include "common/radiometry/RadiometricParameters.hpp"
#include "common/status/HealthSnapshot.hpp"
#include "daemon/drivers/SensorDriver.hpp"
#include "daemon/pipeline/BoundedQueue.hpp"

namespace thermolio::camera {
class PinholeCamera;
}
namespace thermolio::radiometry {
class RadiometricModel;
}
namespace thermolio::fusion {
class ThermalVoxelMap;
class FrameFusion;
class PoseTrack;
struct Observation;
}  // namespace thermolio::fusion

namespace thermolio::daemon {

struct FusionStageConfig {
  fusion::FusionConfig fusion;
  camera::CameraIntrinsics intrinsics;  // the rig's camera; frames of another size are refused
  radiometry::RadiometricParameters radiometry;
  Eigen::Isometry3d T_cam_body = Eigen::Isometry3d::Identity();  // body (IMU) -> camera optical
  std::size_t frame_queue_capacity = 100;                        // 2 s of 50 Hz frames
  std::size_t scan_queue_capacity = 20;                          // 2 s of 10 Hz scans
  double camera_timeout_s = 0.5;
  std::string session_id;  // the map's first session
  // Live: a scan also stops waiting for frames after camera_timeout_s of wall time. A replay turns this off,
  // so that its output depends on the data only (whatever the machine's load): a scan then waits until a
  // frame after it arrived, or the scans ran camera_timeout_s (data time) past the newest frame, or the end.
  bool wall_clock_timeouts = true;
  // Scans whose points a frame may still need are retained up to this many (memory bound).
  std::size_t max_retained_scans = 4;
  int64_t calibration_revision = 0;  // the rig's calibration.revision the camera part above comes from

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

// The rig's camera part the stage fuses with, replaced while it runs (calib-apply, calib-rollback).
struct FusionCalibration {
  camera::CameraIntrinsics intrinsics;  // the image size must stay the running one
  radiometry::RadiometricParameters radiometry;
  Eigen::Isometry3d T_cam_body = Eigen::Isometry3d::Identity();
  int64_t revision = 0;
};

// One completed scan for thermolio/cloud.
struct FusedScan {
  lio::LioState state;          // at the scan end (stamp, pose)
  codec::ThermalCloud cloud;    // painted points with temperature, or every point without (see above)
  std::size_t scan_points = 0;  // points the scan had
};

struct FusionStageCounters {
  uint64_t frames_received = 0;
  uint64_t frames_fused = 0;
  uint64_t frames_unmatched = 0;  // no pose at the exposure (or too old for the retained points)
  uint64_t frames_bad_size = 0;   // size differs from the rig's intrinsics
  uint64_t frames_dropped = 0;    // the held frames' buffer overflowed (oldest first)
  uint64_t scans_received = 0;
  uint64_t scans_completed = 0;
  uint64_t scans_painted = 0;   // completed with at least one painted point
  uint64_t points_painted = 0;  // points of completed scans with a temperature
  uint64_t observations = 0;    // added to the map
  uint64_t sessions = 1;
  uint64_t callback_errors = 0;
};

class FusionStage {
 public:
  // Called on the fusion thread for every completed scan, in scan order; must return quickly.
  using CloudCallback = std::function<void(FusedScan&&)>;

  // Validates the config (std::invalid_argument naming the field), builds the models, starts the thread.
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

  // The thermal map under the stage's lock (the fusion thread adds to it; the tile publisher and `save`
  // read it). `fn` must be quick or copy what it needs.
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
  struct ScanEntry;
  struct PendingCalibration;
  struct Frame {
    int64_t stamp_ns = 0;
    int width_px = 0, height_px = 0;
    std::vector<uint16_t> dn;
  };

  void run();
  void take_new_calibration();
  void handle_frame(drivers::ThermalFrame&& frame, int64_t now_mono_ns);
  void handle_scan(lio::ScanResult&& scan, int64_t now_mono_ns);
  void new_world_frame(const std::string& why);
  void rebuild_points();
  void fuse_ready_frames(bool end_of_stream);
  void fuse(const Frame& frame);
  void complete_scans(int64_t now_mono_ns, bool end_of_stream);
  void publish(ScanEntry& scan);

  FusionStageConfig config_;
  CloudCallback on_cloud_;
  BoundedQueue<drivers::ThermalFrame> frames_;
  BoundedQueue<lio::ScanResult> scans_;

  // Fusion thread only.
  std::unique_ptr<camera::PinholeCamera> camera_;
  std::unique_ptr<radiometry::RadiometricModel> radiometry_;
  std::unique_ptr<fusion::FrameFusion> frame_fusion_;
  std::unique_ptr<fusion::PoseTrack> track_;
  std::deque<std::shared_ptr<ScanEntry>> retained_;  // points for painting and the z-buffer
  std::deque<std::shared_ptr<ScanEntry>> waiting_;   // not yet handed out, in order
  std::deque<Frame> held_;                           // frames waiting for their points, by stamp
  // The retained scans' points joined (rebuilt when a scan arrives): owner scan and index per point.
  std::vector<Eigen::Vector3f> points_, normals_;
  std::vector<int64_t> point_stamp_ns_;
  std::vector<ScanEntry*> owners_;  // retained_ in order, for point_owner_
  std::vector<uint32_t> point_owner_, point_index_;
  std::vector<uint8_t> paint_;
  std::vector<fusion::Observation> observations_;
  int64_t latest_scan_end_ns_ = 0;
  std::optional<int64_t> newest_frame_ns_;
  int64_t last_frame_mono_ns_ = 0;
  bool tracked_before_ = false;  // a tracked scan was seen in this world frame
  bool bad_size_logged_ = false;
  bool session_used_ = false;  // observations were added in the map's current session
  bool error_logged_ = false;

  std::unique_ptr<fusion::ThermalVoxelMap> map_;
  mutable std::mutex map_mutex_;

  mutable std::mutex mutex_;  // guards counters_, held_count_, flags below
  FusionStageCounters counters_;
  std::size_t held_count_ = 0;
  int64_t last_scan_mono_ns_ = 0;
  bool flush_requested_ = false;
  uint64_t flush_generation_ = 0;
  std::condition_variable idle_cv_;
  std::atomic<uint64_t> pending_{0};  // items pushed and not yet handled
  std::unique_ptr<PendingCalibration> pending_calibration_;  // guarded by mutex_
  int64_t calibration_revision_ = 0;                           // guarded by mutex_

  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace thermolio::daemon
