#include "common/calib/extrinsic/CoarseSearch.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "common/calib/extrinsic/PointToLineResidual.hpp"

namespace thermolio::calib {
namespace {

void require(bool ok, const char* field, const std::string& what, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("CoarseSearchConfig.") + field + " " + what + ", got " +
                                std::to_string(value));
  }
}

double mean_truncated_distance(const LidarEdges& lidar_edges, const camera::PinholeCamera& camera,
                               const cv::Mat1f& distance, const Eigen::Isometry3d& T, double truncation_px) {
  double sum = 0;
  for (const auto& point : lidar_edges.points) {
    const auto pixel = camera.project(T * point.point_m);
    double d = truncation_px;
    if (pixel) {
      const int u = std::clamp(static_cast<int>(std::lround(pixel->x())), 0, distance.cols - 1);
      const int v = std::clamp(static_cast<int>(std::lround(pixel->y())), 0, distance.rows - 1);
      d = std::min<double>(distance(v, u), truncation_px);
    }
    sum += d;
  }
  return sum / static_cast<double>(lidar_edges.points.size());
}

}  // namespace

void CoarseSearchConfig::validate() const {
  require(std::isfinite(rotation_range_deg) && rotation_range_deg >= 0 && rotation_range_deg <= 30,
          "rotation_range_deg", "must be in [0, 30]", rotation_range_deg);
  require(std::isfinite(rotation_step_deg) && rotation_step_deg > 0, "rotation_step_deg", "must be positive",
          rotation_step_deg);
  require(rotation_range_deg / rotation_step_deg <= 15, "rotation_step_deg",
          "must be at least rotation_range_deg / 15 (the grid is (2 range / step + 1)^3 poses)", rotation_step_deg);
  require(std::isfinite(truncation_px) && truncation_px > 0, "truncation_px", "must be positive", truncation_px);
}

CoarseSearchResult coarse_rotation_search(const LidarEdges& lidar_edges, const ThermalEdges& thermal_edges,
                                          const camera::PinholeCamera& camera,
                                          const Eigen::Isometry3d& initial_T_cam_lidar,
                                          const CoarseSearchConfig& config) {
  config.validate();
  if (lidar_edges.points.empty()) throw std::invalid_argument("coarse_rotation_search: no LiDAR edge points");
  if (thermal_edges.pixels.empty() || thermal_edges.mask.empty()) {
    throw std::invalid_argument("coarse_rotation_search: no thermal edges");
  }
  // Distance of every pixel to the nearest edge pixel.
  cv::Mat1b background;
  cv::compare(thermal_edges.mask, 0, background, cv::CMP_EQ);
  cv::Mat1f distance;
  cv::distanceTransform(background, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);

  CoarseSearchResult result;
  result.T_cam_lidar = initial_T_cam_lidar;
  result.initial_score_px =
      mean_truncated_distance(lidar_edges, camera, distance, initial_T_cam_lidar, config.truncation_px);
  result.best_score_px = result.initial_score_px;
  const int steps = static_cast<int>(std::floor(config.rotation_range_deg / config.rotation_step_deg + 1e-9));
  const double step_rad = config.rotation_step_deg * std::numbers::pi / 180.0;
  for (int i = -steps; i <= steps; ++i) {
    for (int j = -steps; j <= steps; ++j) {
      for (int k = -steps; k <= steps; ++k) {
        Eigen::Matrix<double, 6, 1> delta = Eigen::Matrix<double, 6, 1>::Zero();
        delta.head<3>() = step_rad * Eigen::Vector3d(i, j, k);
        const Eigen::Isometry3d T = apply_left_perturbation(delta, initial_T_cam_lidar);
        const double score = mean_truncated_distance(lidar_edges, camera, distance, T, config.truncation_px);
        ++result.evaluated;
        if (score < result.best_score_px) {
          result.best_score_px = score;
          result.T_cam_lidar = T;
        }
      }
    }
  }
  return result;
}

}  // namespace thermolio::calib
