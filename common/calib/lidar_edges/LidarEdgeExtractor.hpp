#pragma once
// The LiDAR side of the targetless extrinsic calibration (paper §3.3 a) end to end: a static scan (LiDAR
// frame) -> means along the beams -> voxel centroids -> planes -> depth-continuous intersection lines -> points every
// sample_spacing_m along them, for the matcher (common/calib/extrinsic).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/calib/lidar_edges/LidarEdge.hpp"
#include "common/calib/lidar_edges/LidarEdgeConfig.hpp"

namespace thermolio::calib {

// Throws std::invalid_argument for an invalid config. A scan without planes or edges is not an error:
// the result says so (lidar_edges_verdict).
LidarEdges extract_lidar_edges(const std::vector<Eigen::Vector3f>& points_lidar_m, const LidarEdgeConfig& config = {});

// Empty when the edges can drive a calibration; otherwise why not ("no planes in 12345 points ...").
std::string lidar_edges_verdict(const LidarEdges& edges, std::size_t min_lines = 3);

}  // namespace thermolio::calib
