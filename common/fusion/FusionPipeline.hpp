#pragma once
// The thermal fusion between the LIO and the publishers (issue 5 §2) as one single-threaded algorithm: no
// thread, no lock, no clock read; every time comes in as an argument, so a test drives it deterministically
// and daemon/fusion/FusionStage is only the thread around it. Fed frames and processed scans in any order:
//   - add_scan adds the scan's IMU-rate body poses (ScanResult::body_track) to a PoseTrack and keeps the
//     world points of the last scans (the current and the previous one, more when window_s needs them);
//   - a thermal frame is fused once the pose track covers its exposure and the points within +-window_s/2 of
//     it have arrived (a scan ending at or after t + window_s/2): those points are painted, every retained
//     point takes part in the occlusion z-buffer, with normals (estimate_normals), the body pose interpolated
//     at the exposure and |omega| for the blur weight (FrameFusion);
//   - every observation goes to the thermal voxel map (fine voxels while the scan's LIO state is stationary)
//     and to a weighted mean temperature per point of its scan;
//   - poll(now_ns) returns the scans that are complete: every frame up to its end + window_s/2 was fused, or
//     none can come (the scans ran camera_timeout_s past the newest frame, or with wall_clock_timeouts no
//     frame arrived for camera_timeout_s of now_ns: camera absent or stopped), or with wall_clock_timeouts
//     it waited camera_timeout_s since it was added; finish(now_ns) (the end of the stream) fuses what is
//     held and returns every scan. Scans leave in order.
//
// The cloud a scan becomes: only its painted points, each with its weighted mean temperature (the codec
// carries no NaN, and a viewer colouring by temperature has nothing to show for an unpainted point); a scan
// without any painted point (no camera, the camera looking elsewhere, LIO not tracking) goes out with all its
// points and no temperature column, as the LIO publisher would send it, so the geometry never disappears.
//
// Frames: counted as unmatched when no pose covers their exposure (before the LIO tracks, across a
// re-initialisation) or their stamp is not on the LIO's clock, and dropped; a frame whose size differs from
// the rig's intrinsics is counted and logged once, never fused. Held frames beyond max_held_frames: the
// oldest is dropped and counted.
//
// LIO re-initialisation (a scan that seeds a new LIO map, or a scan that is not tracked after tracked ones):
// the world frame changes, so the pose track and the retained points are cleared and the thermal map starts
// a new session (ThermalVoxelMap::begin_session): what was mapped so far stays in the map with its session
// index, new observations carry the new one. The two sessions' world frames differ; VoxelRecord's
// session_index tells them apart for an export that wants only one.
//
// Calibration change (calib-apply, calib-rollback): prepare_calibration builds and checks the models (it
// reads only its arguments, so a caller may run it on another thread), use_calibration makes every frame
// fused from then on (those already held included) use them.
#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/camera/CameraIntrinsics.hpp"
#include "common/fusion/FusedScan.hpp"
#include "common/fusion/FusionConfig.hpp"
#include "common/fusion/FusionPipelineConfig.hpp"
#include "common/lio/LioState.hpp"
#include "common/radiometry/RadiometricParameters.hpp"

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

// A thermal frame as the camera delivered it.
struct TimedThermalFrame {
  int64_t stamp_ns = 0;       // exposure on the LIO's (host) clock
  bool stamp_mapped = false;  // false: a receive time (the camera's clock sync is not locked yet)
  uint64_t frame_number = 0;
  uint32_t width_px = 0, height_px = 0;
  std::vector<uint16_t> dn;  // row-major
};

// The rig's camera part the fusion uses, replaced while it runs.
struct FusionCalibration {
  camera::CameraIntrinsics intrinsics;  // the image size must stay the running one
  radiometry::RadiometricParameters radiometry;
  Eigen::Isometry3d T_cam_body = Eigen::Isometry3d::Identity();
  int64_t revision = 0;
};

// The models built from a FusionCalibration (prepare_calibration), ready for use_calibration.
struct PreparedCalibration {
  std::unique_ptr<camera::PinholeCamera> camera;
  std::unique_ptr<radiometry::RadiometricModel> radiometry;
  std::unique_ptr<FrameFusion> frame_fusion;  // refers to the two above
  int64_t revision = 0;

  PreparedCalibration();
  PreparedCalibration(PreparedCalibration&&) noexcept;
  PreparedCalibration& operator=(PreparedCalibration&&) noexcept;
  ~PreparedCalibration();
};

// Throws std::invalid_argument naming what is wrong: another image size than `config`'s camera, a
// T_cam_body that is not finite, an invalid camera or radiometry.
PreparedCalibration prepare_calibration(const FusionPipelineConfig& config,
                                        const FusionCalibration& calibration);

struct FusionPipelineCounters {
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
};

class FusionPipeline {
 public:
  // Validates the config (std::invalid_argument naming the field) and builds the models.
  explicit FusionPipeline(FusionPipelineConfig config);
  ~FusionPipeline();
  FusionPipeline(const FusionPipeline&) = delete;
  FusionPipeline& operator=(const FusionPipeline&) = delete;

  // now_ns: the caller's monotonic clock (only read with wall_clock_timeouts).
  void add_frame(TimedThermalFrame&& frame, int64_t now_ns);
  // Also fuses the held frames this scan's points complete.
  void add_scan(lio::ScanResult&& scan, int64_t now_ns);
  // Fuses the frames that are ready and returns the scans that are complete, in order.
  std::vector<FusedScan> poll(int64_t now_ns);
  // The end of the stream: fuses the frames still waiting for points that will not come and returns every
  // scan still waiting.
  std::vector<FusedScan> finish(int64_t now_ns);

  void use_calibration(PreparedCalibration&& calibration);
  // prepare_calibration + use_calibration.
  void set_calibration(const FusionCalibration& calibration);
  int64_t calibration_revision() const { return calibration_revision_; }

  const FusionPipelineConfig& config() const { return config_; }
  const FusionPipelineCounters& counters() const { return counters_; }
  std::size_t held_frames() const { return held_.size(); }
  std::size_t waiting_scans() const { return waiting_.size(); }
  ThermalVoxelMap& map() { return *map_; }
  const ThermalVoxelMap& map() const { return *map_; }

 private:
  struct ScanEntry;
  struct Frame {
    int64_t stamp_ns = 0;
    int width_px = 0, height_px = 0;
    std::vector<uint16_t> dn;
  };

  void new_world_frame(const std::string& why);
  void rebuild_points();
  void fuse_ready_frames(bool end_of_stream);
  void fuse(const Frame& frame);
  void complete_scans(int64_t now_ns, bool end_of_stream, std::vector<FusedScan>& out);
  FusedScan publish(ScanEntry& scan);

  FusionPipelineConfig config_;
  PreparedCalibration calibration_;
  int64_t calibration_revision_ = 0;
  std::unique_ptr<PoseTrack> track_;
  std::unique_ptr<ThermalVoxelMap> map_;
  FusionPipelineCounters counters_;

  std::deque<std::shared_ptr<ScanEntry>> retained_;  // points for painting and the z-buffer
  std::deque<std::shared_ptr<ScanEntry>> waiting_;   // not yet handed out, in order
  std::deque<Frame> held_;                           // frames waiting for their points, by stamp
  // The retained scans' points joined (rebuilt when a scan arrives): owner scan and index per point.
  std::vector<Eigen::Vector3f> points_, normals_;
  std::vector<int64_t> point_stamp_ns_;
  std::vector<ScanEntry*> owners_;  // retained_ in order, for point_owner_
  std::vector<uint32_t> point_owner_, point_index_;
  std::vector<uint8_t> paint_;
  std::vector<Observation> observations_;
  int64_t latest_scan_end_ns_ = 0;
  std::optional<int64_t> newest_frame_ns_;
  int64_t last_frame_arrival_ns_ = 0;
  bool tracked_before_ = false;  // a tracked scan was seen in this world frame
  bool bad_size_logged_ = false;
  bool session_used_ = false;  // observations were added in the map's current session
};

}  // namespace thermolio::fusion
