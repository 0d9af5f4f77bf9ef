#pragma once
// What the LiDAR side of the targetless extrinsic calibration (paper §3.3) hands to the matcher: points
// sampled along depth-continuous edges (the intersection lines of two fitted, non-parallel planes that
// both carry points up to the line), in the LiDAR frame. No PCL in this header: it is included by the
// solver and the client.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace thermolio::calib {

// One intersection line of two fitted planes, clipped to where both planes have points.
struct LidarEdgeLine {
  Eigen::Vector3d start_m = Eigen::Vector3d::Zero();  // LiDAR frame
  Eigen::Vector3d end_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_a = Eigen::Vector3d::Zero();  // unit normals of the two planes
  Eigen::Vector3d normal_b = Eigen::Vector3d::Zero();
  double angle_between_planes_deg = 0;
  std::uint32_t plane_a = 0, plane_b = 0;  // indices into LidarEdges::plane_count
};

// A point sampled on an edge line (every sample_spacing_m).
struct LidarEdgePoint {
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();    // LiDAR frame
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit, along the edge
  std::uint32_t line = 0;                                 // index into LidarEdges::lines
};

struct LidarEdges {
  std::vector<LidarEdgeLine> lines;
  std::vector<LidarEdgePoint> points;
  std::size_t input_points = 0;  // of the accumulated scan
  std::size_t plane_count = 0;   // planes fitted
};

}  // namespace thermolio::calib
