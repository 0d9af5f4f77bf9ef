#pragma once
// Edges from pairs of fitted planes (paper §3.3 a): the intersection line of two non-parallel planes,
// clipped to the stretches where both planes carry points up to the line (depth-continuous: the two faces
// really meet there, so the thermal image shows the edge at the same place). Pairs that only meet in the
// planes' extensions (a foreground face in front of a background) give nothing.
#include <vector>

#include "common/calib/lidar_edges/LidarEdge.hpp"
#include "common/calib/lidar_edges/LidarEdgeConfig.hpp"
#include "common/calib/lidar_edges/PlaneFit.hpp"

namespace thermolio::calib {

// The depth-continuous stretches of every pair's intersection line; plane indices refer to `planes`.
// scan_m: the (denoised) scan the support is looked for in, LiDAR frame. Throws std::invalid_argument for
// an invalid config.
std::vector<LidarEdgeLine> intersect_planes(const std::vector<FittedPlane>& planes,
                                            const std::vector<Eigen::Vector3d>& scan_m, const LidarEdgeConfig& config);

}  // namespace thermolio::calib
