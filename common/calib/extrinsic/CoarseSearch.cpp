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

double mean_truncated_distance(const std::vector<Eigen::Vector3d>& points, const camera::PinholeCamera& camera,
                               const cv::Mat1f& distance, const Eigen::Isometry3d& T, double truncation_px) {
  double sum = 0;
  for (const auto& point : points) {
    const auto pixel = camera.project(T * point);
    double d = truncation_px;
    if (pixel) {
      const int u = std::clamp(static_cast<int>(std::lround(pixel->x())), 0, distance.cols - 1);
      const int v = std::clamp(static_cast<int>(std::lround(pixel->y())), 0, distance.rows - 1);
      d = std::min<double>(distance(v, u), truncation_px);
    }
    sum += d;
  }
  return sum / static_cast<double>(points.size());
}

// Scores the (2 steps + 1)^3 rotations of step_deg about `centre`; keeps the best in `result`.
void search_grid(const std::vector<Eigen::Vector3d>& points, const camera::PinholeCamera& camera,
                 const cv::Mat1f& distance, const Eigen::Isometry3d& centre, int steps, double step_deg,
                 double truncation_px, CoarseSearchResult& result) {
  const double step_rad = step_deg * std::numbers::pi / 180.0;
  for (int i = -steps; i <= steps; ++i) {
    for (int j = -steps; j <= steps; ++j) {
      for (int k = -steps; k <= steps; ++k) {
        Eigen::Matrix<double, 6, 1> delta = Eigen::Matrix<double, 6, 1>::Zero();
        delta.head<3>() = step_rad * Eigen::Vector3d(i, j, k);
        const Eigen::Isometry3d T = apply_left_perturbation(delta, centre);
        const double score = mean_truncated_distance(points, camera, distance, T, truncation_px);
        ++result.evaluated;
        if (score < result.best_score_px) {
          result.best_score_px = score;
          result.T_cam_lidar = T;
        }
      }
    }
  }
}

}  // namespace

void CoarseSearchConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  // The grid is (2 range / step + 1)^3 poses.
  if (rotation_range_deg / rotation_step_deg > 15) {
    config::refuse(where, "rotation_step_deg", rotation_step_deg, "must be at least rotation_range_deg / 15");
  }
  if (refine_step_deg != 0 && rotation_step_deg / refine_step_deg > 15) {
    config::refuse(where, "refine_step_deg", refine_step_deg, "must be at least rotation_step_deg / 15");
  }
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

  // An even spread of the edge points keeps the cost per pose bounded.
  std::vector<Eigen::Vector3d> points;
  const std::size_t n = lidar_edges.points.size();
  const std::size_t count = std::min(n, config.max_points);
  points.reserve(count);
  for (std::size_t i = 0; i < count; ++i) points.push_back(lidar_edges.points[i * n / count].point_m);

  CoarseSearchResult result;
  result.T_cam_lidar = initial_T_cam_lidar;
  result.initial_score_px = mean_truncated_distance(points, camera, distance, initial_T_cam_lidar, config.truncation_px);
  result.best_score_px = result.initial_score_px;
  const int steps = static_cast<int>(std::floor(config.rotation_range_deg / config.rotation_step_deg + 1e-9));
  search_grid(points, camera, distance, initial_T_cam_lidar, steps, config.rotation_step_deg, config.truncation_px,
              result);
  if (config.refine_step_deg > 0) {
    const int refine_steps = static_cast<int>(std::floor(config.rotation_step_deg / config.refine_step_deg + 1e-9));
    search_grid(points, camera, distance, Eigen::Isometry3d(result.T_cam_lidar), refine_steps, config.refine_step_deg,
                config.truncation_px, result);
  }
  return result;
}

}  // namespace thermolio::calib
