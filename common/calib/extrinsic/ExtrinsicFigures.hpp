#pragma once
// The paper's Fig. 4 for a calibration result, as PNGs:
//   - thermal edges: the temperature image (iron palette over its robust range) with the edge pixels;
//   - LiDAR depth on the thermal image: the cloud projected through T_cam_lidar and the camera model
//     (nearest point per pixel, coloured by depth) over the grey thermal image, with the thermal edges and
//     the projected LiDAR edge points, so a misalignment shows as an offset between the two;
//   - the colourised cloud: every LiDAR point coloured by the temperature it samples in the thermal image
//     through the calibration (rendered with common/render from behind and above the sensor).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <span>
#include <string>
#include <vector>

#include "common/calib/extrinsic/ThermalEdges.hpp"
#include "common/calib/lidar_edges/LidarEdge.hpp"
#include "common/camera/CameraIntrinsics.hpp"
#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct ExtrinsicFigureConfig {
  // Depth colour scale; 0: the 2nd..98th percentile of the projected depths.
  double min_depth_m = config::key(&min_depth_m, "min_depth_m", 0.0, config::non_negative,
                                   "Near end of the depth colour scale, metres (with max_depth_m 0: the 2nd "
                                   "percentile of the projected depths)");
  double max_depth_m = config::key(&max_depth_m, "max_depth_m", 0.0, config::non_negative,
                                   "Far end of the depth colour scale, metres; above min_depth_m, or 0: the "
                                   "2nd..98th percentile of the projected depths");
  int point_radius_px =
      config::key(&point_radius_px, "point_radius_px", 1, {0, 10},
                  "Radius of the projected cloud points, pixels (edge points are drawn 2 px)");
  int upscale = config::key(&upscale, "upscale", 2, {1, 8},
                            "Image figures are enlarged by this factor (nearest neighbour) for reading");
  int cloud_width_px = config::key(&cloud_width_px, "cloud_width_px", 1600, config::at_least(64),
                                   "Width of the colourised-cloud figure, pixels");
  int cloud_height_px = config::key(&cloud_height_px, "cloud_height_px", 1000, config::at_least(64),
                                    "Height of the colourised-cloud figure, pixels");
  double cloud_voxel_size_m = config::key(&cloud_voxel_size_m, "cloud_voxel_size_m", 0.05, config::positive,
                                          "Splat size of the colourised cloud, metres");
  // Direction from the cloud towards the eye of the colourised-cloud view, LiDAR frame (x forward, z up):
  // azimuth counter-clockwise from +x, elevation above the horizontal. 200 / 25: behind the sensor, above.
  double cloud_azimuth_deg =
      config::key(&cloud_azimuth_deg, "cloud_azimuth_deg", 200.0, config::Check<double>{},
                  "Colourised-cloud view: azimuth of the eye counter-clockwise from the LiDAR's +x, degrees");
  double cloud_elevation_deg =
      config::key(&cloud_elevation_deg, "cloud_elevation_deg", 25.0, config::interval(-90, false, 90, false),
                  "Colourised-cloud view: elevation of the eye above the LiDAR's horizontal, degrees");
  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key>.
  void validate(const std::string& where = "extrinsic.figures") const;
};

struct ExtrinsicFigureInput {
  const cv::Mat1f* temperature_c = nullptr;           // required
  const ThermalEdges* thermal_edges = nullptr;        // optional (drawn when given)
  std::span<const Eigen::Vector3f> cloud_lidar_m;     // the accumulated scan, LiDAR frame
  const LidarEdges* lidar_edges = nullptr;            // optional (drawn when given)
  camera::CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_cam_lidar = Eigen::Isometry3d::Identity();
};

// The temperature each point samples through the calibration (bilinear in the image, at the distorted
// projection); NaN for points not seen by the camera.
std::vector<float> sample_point_temperatures(std::span<const Eigen::Vector3f> cloud_lidar_m,
                                             const cv::Mat1f& temperature_c,
                                             const camera::CameraIntrinsics& intrinsics,
                                             const Eigen::Isometry3d& T_cam_lidar);

// BGR images of the first two panels (for tests and for callers that compose their own figure).
cv::Mat3b render_thermal_edges(const cv::Mat1f& temperature_c, const ThermalEdges* edges,
                               const ExtrinsicFigureConfig& config = {});
cv::Mat3b render_depth_overlay(const ExtrinsicFigureInput& input, const ExtrinsicFigureConfig& config = {});

struct ExtrinsicFigurePaths {
  std::string thermal_edges_png, depth_overlay_png, colourised_cloud_png;
  std::size_t points_coloured = 0;  // cloud points the camera sees
};

// Writes <out_dir>/<prefix>_thermal_edges.png, <prefix>_lidar_depth.png and <prefix>_colourised_cloud.png
// (the directory is created). The colourised cloud is skipped (empty path) when no point is seen. Throws
// std::invalid_argument naming the input when temperature_c is missing, empty or not the camera's size,
// std::runtime_error naming the path when a file cannot be written.
ExtrinsicFigurePaths write_extrinsic_figures(const ExtrinsicFigureInput& input, const std::string& out_dir,
                                             const std::string& prefix = "extrinsic",
                                             const ExtrinsicFigureConfig& config = {});

}  // namespace thermolio::calib
