#pragma once
// The thermal camera frame that sees each anomaly best, from the recording a session was made from (a session
// folder holds the model, not the frames). For every raw/thermal frame of the session's device in the
// recording: the camera pose at the frame's stamp (the session's trajectory.tum interpolated, times the rig's
// camera-from-body extrinsics, fusion::camera_from_body), then per anomaly its centroid projected with the
// rig's intrinsics (camera::PinholeCamera, distortion included). A frame may show an anomaly when the
// centroid is in front of the camera, no farther than max_range_m, seen within max_incidence_deg of its
// surface's normal and inside the image at least border_margin of its size from every edge; of those frames
// the one of the largest fusion weight (fusion::ObservationWeights: head-on, near, not blurred by the camera
// turning) is chosen. The chosen frames are converted to degC (radiometry::temperature_image, the rig's
// radiometric model and the emissivity and reflected temperature the session's fusion corrected the model's
// voxels with).
//
// Stamps: raw/thermal's stamp_ns is the exposure on the host clock, as the time sync mapped it when recording
// (the rig's camera.fixed_offset_s already added); the daemon's replay and fusion use it as it stands, so the
// trajectory is looked up at that stamp, and fixed_offset_s is not added again.
//
// Lines of sight: a frame does not show an anomaly when the model has a surface between the camera and the
// centroid (the segment from start_margin_m after the camera to end_margin_m short of the centroid crosses a
// cell of occlusion_cell_m that holds a voxel): a column or a wing in front of it.
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "clients/analyze/trajectory/TumTrajectory.hpp"
#include "common/camera/PinholeCamera.hpp"
#include "common/config/Key.hpp"
#include "common/fusion/ObservationWeight.hpp"
#include "common/fusion/VoxelRecord.hpp"
#include "common/geometry/VoxelGrid.hpp"
#include "common/radiometry/TemperatureImage.hpp"
#include "common/rig/RigCalibration.hpp"
#include "common/session/SessionFolder.hpp"

namespace thermolio::analyze::report {

// A recording that cannot give frames for a session: not MCAP, unreadable, without thermal frames of the
// session's device, or not covering the session's trajectory. The message names the file.
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FrameChoiceConfig {
  double max_range_m =
      config::key(&max_range_m, "max_range_m", 15.0, {0.5, 200.0}, "Farthest camera-to-anomaly distance, m");
  double max_incidence_deg = config::key(&max_incidence_deg, "max_incidence_deg", 70.0, {1.0, 89.0},
                                         "Largest angle between the view ray and the anomaly's normal, deg");
  double border_margin = config::key(&border_margin, "border_margin", 0.12, {0.0, 0.45},
                                     "Least distance of the projected centroid from the image's edges, "
                                     "as a share of the image's width (and height)");
  double occlusion_cell_m = config::key(&occlusion_cell_m, "occlusion_cell_m", 0.1, {0.02, 1.0},
                                        "Cells of the model a line of sight must not cross, m");
  // The anomaly's own surface: at 70 deg from its normal the last 0.5 m run within 0.17 m of it.
  double occlusion_end_margin_m =
      config::key(&occlusion_end_margin_m, "occlusion_end_margin_m", 0.5, {0.0, 5.0},
                  "The line of sight is checked up to this short of the centroid, m");
  double occlusion_start_margin_m = config::key(&occlusion_start_margin_m, "occlusion_start_margin_m", 0.2,
                                                {0.0, 5.0}, "... and from this far from the camera, m");
};

// The model's occupied cells, for lines of sight. Single-threaded once built.
class OcclusionCells {
 public:
  OcclusionCells(std::span<const fusion::VoxelRecord> voxels, double cell_m);
  // Whether a cell with a voxel lies on the segment from start_margin_m after `eye` to end_margin_m short of
  // `target` (false when the two are closer than the margins).
  bool blocks(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double start_margin_m,
              double end_margin_m) const;
  std::size_t cells() const { return grid_.size(); }

 private:
  double cell_m_;
  geometry::VoxelGrid<geometry::NoContents> grid_;
};

// One view of an anomaly's centroid from a frame.
struct FrameView {
  Eigen::Vector2d centroid_px = Eigen::Vector2d::Zero();  // distorted pixel (OpenCV convention)
  double range_m = 0, incidence_deg = 0;
  double weight = 0;  // fusion::ObservationWeights' product; 0: the frame does not show the anomaly
};

// How frame `T_world_cam` (with the camera turning at `angular_rate_rad_s`) sees centroid `c` on a surface of
// normal `n` (either sign). weight 0 when a condition of the header is not met.
FrameView view_of(const Eigen::Vector3d& c, const Eigen::Vector3d& n, const Eigen::Isometry3d& T_world_cam,
                  double angular_rate_rad_s, const camera::PinholeCamera& camera,
                  const fusion::ObservationWeights& weights, const FrameChoiceConfig& config);

struct AnomalyFrame {
  int64_t stamp_ns = 0;  // the frame's exposure (the recording's stamp_ns)
  uint64_t frame_number = 0;
  std::size_t message_index = 0;                                  // 1-based, in the recording's file order
  Eigen::Isometry3d T_world_cam = Eigen::Isometry3d::Identity();  // the session's (LIO world) frame
  FrameView view;
  std::shared_ptr<const radiometry::TemperatureImage> image;  // degC, the whole frame
};

struct RecordingFrames {
  std::filesystem::path recording;
  std::vector<std::optional<AnomalyFrame>> frames;  // per anomaly given, nullopt: no frame shows it
  std::size_t frames_read = 0;                      // the device's thermal frames in the recording
  std::size_t frames_in_span = 0;                   // of those, within the trajectory's span
  std::size_t malformed = 0;                        // skipped
  std::size_t occluded = 0;  // better views refused because the model stood in the line of sight
  int64_t first_stamp_ns = 0, last_stamp_ns = 0;  // of the frames read
  std::string note;                               // a recording cut short, etc.
};

// The anomalies' centroids and normals (towards the observer) in the session's frame.
struct AnomalyTarget {
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

// The surface correction the session's fusion applied to its voxels (config.yaml's fusion.emissivity and
// fusion.reflected_temperature_c), so that a frame's degC read as the model's do. The fusion's defaults, and
// a note saying so, when the session saved no config.yaml or it lacks the keys or holds values out of range.
radiometry::SurfaceCorrection session_surface_correction(const session::SessionFolder& session,
                                                         std::string& note);

// Reads `recording` once; the chosen frames are converted with `correction`. `occlusion` (may be null: no
// check) holds the session's model. Throws RecordingError (see above; also when no frame lies within the
// trajectory's span) and std::invalid_argument for a rig whose camera or radiometry the models refuse.
RecordingFrames choose_anomaly_frames(const std::filesystem::path& recording, const std::string& device_id,
                                      const Trajectory& trajectory, const rig::RigCalibration& rig,
                                      std::span<const AnomalyTarget> targets, const FrameChoiceConfig& config,
                                      const radiometry::SurfaceCorrection& correction,
                                      const OcclusionCells* occlusion);

// The time span of a recording's messages (log times, from its summary or a scan), for telling which session
// a recording belongs to. Throws RecordingError naming the file when it is not MCAP or cannot be read.
std::pair<int64_t, int64_t> recording_time_span(const std::filesystem::path& recording);

}  // namespace thermolio::analyze::report
