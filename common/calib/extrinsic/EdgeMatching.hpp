#pragma once
// Data association of the targetless extrinsic calibration (paper §3.3 a, Eq. 5): each LiDAR edge point is
// projected into the thermal image with the current extrinsic and the camera model including distortion,
// its k nearest thermal edge pixels are looked up in a k-d tree, and the line through them is
//   q = mean of the neighbours,  S = sum (q_j - q)(q_j - q)^T,  n = eigenvector of S's smallest eigenvalue.
// A match is kept only when the neighbours are collinear (thin along n) and the LiDAR edge direction,
// projected into the image, is parallel to that line: two nearby but non-parallel edges are not the same
// edge (the projected edge direction must be orthogonal to the thermal gradient n).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "common/calib/extrinsic/ThermalEdgeIndex.hpp"
#include "common/calib/lidar_edges/LidarEdge.hpp"
#include "common/camera/PinholeCamera.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct EdgeMatchingConfig {
  int k_neighbours =
      config::key(&k_neighbours, "k_neighbours", 5, {2, 100},
                  "Thermal edge pixels the line of a match is fitted through (kappa of Eq. 5)");
  double max_direction_angle_deg =
      config::key(&max_direction_angle_deg, "max_direction_angle_deg", 15.0, {config::positive, 90.0},
                  "Largest angle between the projected LiDAR edge and the image line, degrees");
  // Collinearity: RMS distance of the neighbours from their line, sqrt(lambda_min / k).
  double max_line_thickness_px =
      config::key(&max_line_thickness_px, "max_line_thickness_px", 1.0, config::positive,
                  "Largest RMS distance of the neighbours from their line, pixels (collinearity)");
  // Step along the LiDAR edge used to project its direction (a chord, so distortion is included).
  double direction_step_m = config::key(&direction_step_m, "direction_step_m", 0.05, config::positive,
                                        "Chord along the LiDAR edge whose projection gives its image "
                                        "direction, metres");
  // The keys' own checks; throws config::KeyRefused (an std::invalid_argument) naming `where`.<key>.
  void validate(const std::string& where = "extrinsic.solver.matching") const;
};

struct EdgeMatch {
  std::size_t point = 0;                                  // index into LidarEdges::points
  std::size_t view = 0;                                   // of several still positions: whose (ExtrinsicView)
  Eigen::Vector2d projected_px = Eigen::Vector2d::Zero();  // f(pi(T P)), distorted pixel
  Eigen::Vector2d line_point_px = Eigen::Vector2d::Zero(); // q_i
  Eigen::Vector2d line_normal = Eigen::Vector2d::UnitX();  // n_i, unit
  double distance_px = 0;                                  // n^T (p - q)
  double direction_angle_deg = 0;                          // projected edge vs line
};

// Why edge points did not become matches (for verdicts and reports).
struct EdgeMatchStats {
  std::size_t edge_points = 0;
  std::size_t projected = 0;        // in front of the camera and inside the image
  std::size_t too_few_neighbours = 0;  // fewer than k thermal edge pixels within the radius
  std::size_t not_collinear = 0;
  std::size_t not_parallel = 0;
  std::size_t matched = 0;
};

// All k neighbours of a match lie within match_radius_px (> 0) of its projection: the radius is the solver's
// stage (ExtrinsicSolverConfig::match_radius_px), not a setting of the matching.
std::vector<EdgeMatch> match_edges(const LidarEdges& lidar_edges, const ThermalEdgeIndex& thermal_index,
                                   const camera::PinholeCamera& camera, const Eigen::Isometry3d& T_cam_lidar,
                                   const EdgeMatchingConfig& config, double match_radius_px,
                                   EdgeMatchStats* stats = nullptr);

}  // namespace thermolio::calib
