#pragma once
// The optional coarse search before the fine solve (paper §3.3: the CAD initial guess can be a few degrees
// off, which at the thermal camera's focal length moves edges by tens of pixels, and a scene with many
// parallel edges, like window frames and steps, then offers the fine solve a wrong neighbour to converge
// to). Rotation dominates that misalignment, so the search is a grid over small rotations about the
// initial guess (left perturbation, camera frame), refined by a finer grid around its best pose, each pose
// scored by the mean distance of the projected LiDAR edge points to the nearest thermal edge pixel,
// truncated at a radius (a distance transform of the edge mask, computed once).
#include <Eigen/Geometry>
#include <cstddef>
#include <span>
#include <string>

#include "common/calib/extrinsic/ExtrinsicView.hpp"
#include "common/calib/extrinsic/ThermalEdges.hpp"
#include "common/calib/lidar_edges/LidarEdge.hpp"
#include "common/camera/PinholeCamera.hpp"
#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct CoarseSearchConfig {
  double rotation_range_deg =
      config::key(&rotation_range_deg, "rotation_range_deg", 10.0, {0.0, 30.0},
                  "The rotation grid spans +-this about each axis of the initial guess, degrees");
  double rotation_step_deg =
      config::key(&rotation_step_deg, "rotation_step_deg", 1.0, config::positive,
                  "Step of the rotation grid, degrees; at least rotation_range_deg / 15");
  // A second grid of this step over +-rotation_step_deg around the best pose of the first (0: none).
  double refine_step_deg =
      config::key(&refine_step_deg, "refine_step_deg", 0.25, config::non_negative,
                  "Step of a second grid over +-rotation_step_deg around the best pose, degrees (0: none)");
  double truncation_px = config::key(&truncation_px, "truncation_px", 30.0, config::positive,
                                     "A projected edge point scores its distance to the nearest thermal edge "
                                     "pixel up to this, pixels");
  // At most this many edge points (evenly spread over the list) are scored per pose.
  std::size_t max_points =
      config::key(&max_points, "max_points", std::size_t{400}, config::at_least<std::size_t>(10),
                  "At most this many LiDAR edge points (evenly spread) are scored per pose");
  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key>. The solver fills this Config from its own keys (ExtrinsicSolverConfig::coarse_*).
  void validate(const std::string& where = "extrinsic.coarse") const;
};

struct CoarseSearchResult {
  Eigen::Isometry3d T_cam_lidar = Eigen::Isometry3d::Identity();  // best grid pose
  double initial_score_px = 0;  // mean truncated distance at the initial guess
  double best_score_px = 0;
  std::size_t evaluated = 0;    // grid poses
};

// Requires at least one edge point and one edge pixel (throws std::invalid_argument otherwise).
CoarseSearchResult coarse_rotation_search(const LidarEdges& lidar_edges, const ThermalEdges& thermal_edges,
                                          const camera::PinholeCamera& camera,
                                          const Eigen::Isometry3d& initial_T_cam_lidar,
                                          const CoarseSearchConfig& config);

// Several still positions: each view's points are scored on its own image's distance transform, and a pose
// scores the mean over all views' points (max_points spread over the views in proportion to their edge
// points). One view gives exactly the single-view search. Every view needs edge points and edge pixels.
CoarseSearchResult coarse_rotation_search(std::span<const ExtrinsicView> views, const camera::PinholeCamera& camera,
                                          const Eigen::Isometry3d& initial_T_cam_lidar,
                                          const CoarseSearchConfig& config);

}  // namespace thermolio::calib
