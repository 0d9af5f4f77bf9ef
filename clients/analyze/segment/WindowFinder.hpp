#pragma once
// Windows in a wall: glass a centimetre in front of the wall is one plane with it to the LiDAR, but not to
// the camera. Glass mirrors the sky and its surroundings, so under a clear sky and at night it reads colder
// than brick or concrete, and far more uniform; and a window is a rectangle in the wall's plane. So: the
// wall's voxels near its plane, on a grid in the plane (u along the wall, v up); cores are connected cells
// colder than the wall's median by window_min_contrast_c, kept when large enough and filling their
// bounding rectangle; each rectangle then grows side by side while the next strip of cells is mostly colder
// than half-way between the core and the wall (the camera blurs a window's edges over a few cells).
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "clients/analyze/segment/SegmenterConfig.hpp"
#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze::segment {

struct WallPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // horizontal, unit
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // on the plane
};

// The windows among `candidates` (indices into voxels: the wall's), each as the candidates inside its
// rectangle and within window_plane_distance_m of the plane.
std::vector<std::vector<uint32_t>> find_windows(std::span<const fusion::VoxelRecord> voxels,
                                                std::span<const uint32_t> candidates, const WallPlane& wall,
                                                const SegmenterConfig& config);

}  // namespace thermolio::analyze::segment
