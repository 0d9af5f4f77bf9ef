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

// The points of one view to score and its image's distance to the nearest edge pixel.
struct ScoredView {
  std::vector<Eigen::Vector3d> points;
  cv::Mat1f distance;
};

// Sum over the view's points of the distance of their projection to the nearest thermal edge pixel,
// truncated (a point behind the camera or outside the image scores the truncation).
double sum_truncated_distance(const ScoredView& view, const camera::PinholeCamera& camera, const Eigen::Isometry3d& T,
                              double truncation_px) {
  double sum = 0;
  for (const auto& point : view.points) {
    const auto pixel = camera.project(T * point);
    double d = truncation_px;
    if (pixel) {
      const int u = std::clamp(static_cast<int>(std::lround(pixel->x())), 0, view.distance.cols - 1);
      const int v = std::clamp(static_cast<int>(std::lround(pixel->y())), 0, view.distance.rows - 1);
      d = std::min<double>(view.distance(v, u), truncation_px);
    }
    sum += d;
  }
  return sum;
}

double mean_truncated_distance(const std::vector<ScoredView>& views, const camera::PinholeCamera& camera,
                               const Eigen::Isometry3d& T, double truncation_px) {
  double sum = 0;
  std::size_t count = 0;
  for (const auto& view : views) {
    sum += sum_truncated_distance(view, camera, T, truncation_px);
    count += view.points.size();
  }
  return sum / static_cast<double>(count);
}

// Scores the (2 steps + 1)^3 rotations of step_deg about `centre`; keeps the best in `result`.
void search_grid(const std::vector<ScoredView>& views, const camera::PinholeCamera& camera,
                 const Eigen::Isometry3d& centre, int steps, double step_deg, double truncation_px,
                 CoarseSearchResult& result) {
  const double step_rad = step_deg * std::numbers::pi / 180.0;
  for (int i = -steps; i <= steps; ++i) {
    for (int j = -steps; j <= steps; ++j) {
      for (int k = -steps; k <= steps; ++k) {
        Eigen::Matrix<double, 6, 1> delta = Eigen::Matrix<double, 6, 1>::Zero();
        delta.head<3>() = step_rad * Eigen::Vector3d(i, j, k);
        const Eigen::Isometry3d T = apply_left_perturbation(delta, centre);
        const double score = mean_truncated_distance(views, camera, T, truncation_px);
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
  const ExtrinsicView view{&lidar_edges, &thermal_edges};
  return coarse_rotation_search(std::span<const ExtrinsicView>(&view, 1), camera, initial_T_cam_lidar, config);
}

CoarseSearchResult coarse_rotation_search(std::span<const ExtrinsicView> input, const camera::PinholeCamera& camera,
                                          const Eigen::Isometry3d& initial_T_cam_lidar,
                                          const CoarseSearchConfig& config) {
  config.validate();
  if (input.empty()) throw std::invalid_argument("coarse_rotation_search: no views");
  std::size_t total = 0;
  for (const ExtrinsicView& view : input) {
    if (view.lidar_edges == nullptr || view.lidar_edges->points.empty()) {
      throw std::invalid_argument("coarse_rotation_search: no LiDAR edge points");
    }
    if (view.thermal_edges == nullptr || view.thermal_edges->pixels.empty() || view.thermal_edges->mask.empty()) {
      throw std::invalid_argument("coarse_rotation_search: no thermal edges");
    }
    total += view.lidar_edges->points.size();
  }
  std::vector<ScoredView> views;
  views.reserve(input.size());
  for (const ExtrinsicView& in : input) {
    ScoredView view;
    // Distance of every pixel to the nearest edge pixel.
    cv::Mat1b background;
    cv::compare(in.thermal_edges->mask, 0, background, cv::CMP_EQ);
    cv::distanceTransform(background, view.distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    // An even spread of the edge points keeps the cost per pose bounded: max_points over all views, each
    // view its share.
    const std::size_t n = in.lidar_edges->points.size();
    const std::size_t share = std::max<std::size_t>(1, config.max_points * n / total);
    const std::size_t count = std::min(n, share);
    view.points.reserve(count);
    for (std::size_t i = 0; i < count; ++i) view.points.push_back(in.lidar_edges->points[i * n / count].point_m);
    views.push_back(std::move(view));
  }

  CoarseSearchResult result;
  result.T_cam_lidar = initial_T_cam_lidar;
  result.initial_score_px = mean_truncated_distance(views, camera, initial_T_cam_lidar, config.truncation_px);
  result.best_score_px = result.initial_score_px;
  const int steps = static_cast<int>(std::floor(config.rotation_range_deg / config.rotation_step_deg + 1e-9));
  search_grid(views, camera, initial_T_cam_lidar, steps, config.rotation_step_deg, config.truncation_px, result);
  if (config.refine_step_deg > 0) {
    const int refine_steps = static_cast<int>(std::floor(config.rotation_step_deg / config.refine_step_deg + 1e-9));
    search_grid(views, camera, Eigen::Isometry3d(result.T_cam_lidar), refine_steps, config.refine_step_deg,
                config.truncation_px, result);
  }
  return result;
}

}  // namespace thermolio::calib
