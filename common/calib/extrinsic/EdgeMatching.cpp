#include "common/calib/extrinsic/EdgeMatching.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace thermolio::calib {

void EdgeMatchingConfig::validate(const std::string& where) const { config::validate_keys(*this, where); }

std::vector<EdgeMatch> match_edges(const LidarEdges& lidar_edges, const ThermalEdgeIndex& thermal_index,
                                   const camera::PinholeCamera& camera, const Eigen::Isometry3d& T_cam_lidar,
                                   const EdgeMatchingConfig& config, double match_radius_px,
                                   EdgeMatchStats* stats) {
  config.validate();
  if (!(match_radius_px > 0) || !std::isfinite(match_radius_px)) {
    throw std::invalid_argument("match_edges: match_radius_px must be positive, got " +
                                std::to_string(match_radius_px));
  }
  EdgeMatchStats counts;
  counts.edge_points = lidar_edges.points.size();
  std::vector<EdgeMatch> matches;
  const double cos_max_angle = std::cos(config.max_direction_angle_deg * std::numbers::pi / 180.0);
  const auto k = static_cast<std::size_t>(config.k_neighbours);

  for (std::size_t i = 0; i < lidar_edges.points.size(); ++i) {
    const LidarEdgePoint& edge_point = lidar_edges.points[i];
    const Eigen::Vector3d pc = T_cam_lidar * edge_point.point_m;
    const auto pixel = camera.project(pc);
    if (!pixel) continue;
    ++counts.projected;

    const auto neighbours = thermal_index.nearest(*pixel, config.k_neighbours, match_radius_px);
    if (neighbours.size() < k) {
      ++counts.too_few_neighbours;
      continue;
    }
    // Eq. 5: the line through the neighbours.
    Eigen::Vector2d q = Eigen::Vector2d::Zero();
    for (const auto& nb : neighbours) q += thermal_index.pixel(nb.index);
    q /= static_cast<double>(k);
    Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
    for (const auto& nb : neighbours) {
      const Eigen::Vector2d d = thermal_index.pixel(nb.index) - q;
      s += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(s);
    const double thickness = std::sqrt(std::max(0.0, eigen.eigenvalues()(0)) / static_cast<double>(k));
    if (thickness > config.max_line_thickness_px) {
      ++counts.not_collinear;
      continue;
    }
    const Eigen::Vector2d normal = eigen.eigenvectors().col(0).normalized();
    const Eigen::Vector2d line_direction(-normal.y(), normal.x());

    // The LiDAR edge's direction in the image: the chord to a point a step further along the edge.
    const auto ahead = camera.project_unbounded(T_cam_lidar * (edge_point.point_m +
                                                               config.direction_step_m * edge_point.direction));
    Eigen::Vector2d chord = ahead ? Eigen::Vector2d(*ahead - *pixel) : Eigen::Vector2d::Zero();
    if (chord.norm() < 1e-3) {
      // The edge runs along the viewing ray: its image direction cannot be verified.
      ++counts.not_parallel;
      continue;
    }
    chord.normalize();
    const double cos_angle = std::abs(chord.dot(line_direction));
    if (cos_angle < cos_max_angle) {
      ++counts.not_parallel;
      continue;
    }
    EdgeMatch match;
    match.point = i;
    match.projected_px = *pixel;
    match.line_point_px = q;
    match.line_normal = normal;
    match.distance_px = normal.dot(*pixel - q);
    match.direction_angle_deg = std::acos(std::min(1.0, cos_angle)) * 180.0 / std::numbers::pi;
    matches.push_back(match);
  }
  counts.matched = matches.size();
  if (stats) *stats = counts;
  return matches;
}

}  // namespace thermolio::calib
