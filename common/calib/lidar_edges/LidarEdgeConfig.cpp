#include "common/calib/lidar_edges/LidarEdgeConfig.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace thermolio::calib {

void LidarEdgeConfig::validate() const {
  const auto positive = [](const char* field, double value) {
    if (!std::isfinite(value) || value <= 0) {
      throw std::invalid_argument(std::string("LidarEdgeConfig.") + field + ": must be finite and > 0, got " +
                                  std::to_string(value));
    }
  };
  beam_cells.validate();
  positive("voxel_size_m", voxel_size_m);
  positive("normal_radius_m", normal_radius_m);
  positive("smoothness_threshold_deg", smoothness_threshold_deg);
  positive("curvature_threshold", curvature_threshold);
  positive("plane_inlier_distance_m", plane_inlier_distance_m);
  positive("max_plane_rms_m", max_plane_rms_m);
  positive("support_inlier_distance_m", support_inlier_distance_m);
  positive("support_band_start_m", support_band_start_m);
  positive("support_band_m", support_band_m);
  positive("pair_search_distance_m", pair_search_distance_m);
  positive("support_bin_m", support_bin_m);
  positive("min_edge_length_m", min_edge_length_m);
  positive("sample_spacing_m", sample_spacing_m);
  if (!std::isfinite(max_gap_m) || max_gap_m < 0) {
    throw std::invalid_argument("LidarEdgeConfig.max_gap_m: must be finite and >= 0");
  }
  if (region_neighbours < 3) throw std::invalid_argument("LidarEdgeConfig.region_neighbours: must be >= 3");
  if (min_plane_points < 3) throw std::invalid_argument("LidarEdgeConfig.min_plane_points: must be >= 3");
  if (!(min_plane_angle_deg > 0 && min_plane_angle_deg < 90)) {
    throw std::invalid_argument("LidarEdgeConfig.min_plane_angle_deg: must be in (0, 90)");
  }
  if (normal_radius_m < voxel_size_m) {
    throw std::invalid_argument("LidarEdgeConfig.normal_radius_m: must be >= voxel_size_m");
  }
}

}  // namespace thermolio::calib
