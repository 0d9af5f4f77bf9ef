#pragma once
// The report's renderings of the thermal model (common/render), written as PNG files into the report folder:
// the model from the front, the side, above and in perspective; that perspective view again with a numbered
// ring at every anomaly; and per anomaly a perspective crop of the model around it and an orthographic
// close-up of its surface seen along its normal.
//
// "Front" faces where the rig walked: the view looks from the model's centre towards the trajectory's mean
// position (horizontally), so it shows the surfaces the camera saw.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "clients/analyze/report/AnomalyFrames.hpp"
#include "clients/analyze/report/ReportContent.hpp"
#include "common/config/Key.hpp"
#include "common/fusion/VoxelRecord.hpp"
#include "common/mapio/Colormap.hpp"

namespace thermolio::analyze::report {

struct ReportViewConfig {
  int view_width_px = config::key(&view_width_px, "view_width_px", 1600, {320, 8000}, "Width of the model's views, px");
  int view_height_px =
      config::key(&view_height_px, "view_height_px", 1000, {200, 8000}, "Height of the model's views, px");
  int crop_width_px = config::key(&crop_width_px, "crop_width_px", 640, {160, 4000}, "Width of an anomaly's views, px");
  int crop_height_px =
      config::key(&crop_height_px, "crop_height_px", 360, {120, 4000}, "Height of an anomaly's views, px");
  // An anomaly's views show at least this much of the model on each side of its centroid (more for a larger
  // anomaly: 1.2 x its length).
  double crop_min_half_m =
      config::key(&crop_min_half_m, "crop_min_half_m", 0.75, {0.05, 50.0}, "Least half-width of an anomaly's views, m");
  // The close-up keeps the voxels within this distance of the anomaly's plane (what stands in front of the
  // surface would hide it).
  double close_up_slab_m = config::key(&close_up_slab_m, "close_up_slab_m", 0.25, {0.01, 5.0},
                                       "Close-up: voxels within this distance of the anomaly's plane, m");
  // An anomaly's views span its background +- this many times its peak |dT| (at least 1 degC each way), so
  // its contrast fills the palette.
  double crop_range_peaks = config::key(&crop_range_peaks, "crop_range_peaks", 1.5, {0.5, 20.0},
                                        "Anomaly views: colour range of background +- this x peak |dT|");
  mapio::Colormap colormap = mapio::Colormap::kIron;
};

// Azimuth (degrees, counter-clockwise from +x) of the front view: from the model's robust centre towards
// the trajectory's mean position; -90 (looking along +y) without a trajectory or when the two coincide.
double front_azimuth_deg(std::span<const fusion::VoxelRecord> voxels, std::span<const Eigen::Vector3d> trajectory_m);

// The anomaly's normal turned towards the observer: towards the trajectory position nearest to its centroid
// (up, +z, for a horizontal surface without a trajectory; as it is otherwise).
Eigen::Vector3d observer_side_normal(const anomaly::Anomaly& a, std::span<const Eigen::Vector3d> trajectory_m);

// Front, side, plan (orthographic, true scale) and perspective views into `dir` (files prefixed `prefix`),
// all over `range`; then the perspective view with each anomaly's id in a ring at its centroid as `overview`
// (when there are anomalies). Throws std::runtime_error / std::invalid_argument naming the PNG.
struct ModelViews {
  std::vector<ReportImage> views;
  std::optional<ReportImage> overview;
};
ModelViews render_model_views(std::span<const fusion::VoxelRecord> voxels, std::span<const AnomalyEntry> anomalies,
                              double front_azimuth_deg, const mapio::TemperatureRange& range,
                              const std::filesystem::path& dir, const std::string& prefix,
                              const ReportViewConfig& config);

// The anomaly's crop and close-up into `dir`, set in `entry`. `normal` points to the observer's side.
void render_anomaly_views(std::span<const fusion::VoxelRecord> voxels, AnomalyEntry& entry,
                          const Eigen::Vector3d& normal, std::span<const Eigen::Vector3d> trajectory_m,
                          const std::filesystem::path& dir, const std::string& prefix, const ReportViewConfig& config);

// The anomaly's chosen thermal frame cropped around its projected centroid (the part of the frame that spans
// what the 3D crop spans at the anomaly's distance, at least 24 px, kept inside the frame), resampled
// bilinearly to the crop's size, in the palette over entry.view_range (the 3D crop's colours), with a ring at
// the centroid, the degC colour bar, a scale bar true at the anomaly's distance and the world axes as the camera
// saw them; into `dir`, set in entry.frame and entry.frame_facts. `utc_offset_h` words the frame's local time.
// Throws std::runtime_error naming the PNG when it cannot be written.
void render_frame_crop(AnomalyEntry& entry, const AnomalyFrame& frame, const camera::CameraIntrinsics& intrinsics,
                       double utc_offset_h, const std::filesystem::path& dir, const std::string& prefix,
                       const ReportViewConfig& config);

}  // namespace thermolio::analyze::report
