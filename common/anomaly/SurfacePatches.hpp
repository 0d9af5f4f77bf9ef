#pragma once
// The model's surfaces, locally: the voxels are binned into cubic cells (AnomalyConfig::cell_size_m) and up to
// two planes are fitted in each (a wall, and the floor or a step where they meet), the second from what the
// first leaves (a small RANSAC, then a least-squares refit on the inliers). Every voxel then belongs to one
// plane patch, or to none (clutter: vegetation, a railing's bars, too few voxels). The background and the
// anomaly search only ever compare a voxel with voxels of its own surface (AnomalyDetector keeps the patches
// of every cell and fits a cell again only when its voxels change).
//
// A cell's fit depends on that cell's voxels only, and on nothing else: the RANSAC's samples come from the
// cell's key and the voxels are taken in the order of their positions, whatever order they came in.
// Single-threaded, no I/O.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "common/anomaly/AnomalyConfig.hpp"
#include "common/geometry/PlaneFit.hpp"
#include "common/geometry/VoxelKey.hpp"

namespace thermolio::anomaly {

struct CellPlane {
  geometry::Plane plane;              // through its members' mean
  std::vector<std::uint32_t> members; // into the cell's voxels as given, edges included
};

// The cell's key (cell_size_m cubes) of a position.
geometry::VoxelKey surface_cell_of(const Eigen::Vector3f& position_m, double cell_size_m);

// Up to two planes of the voxels at `positions` (one cell's, sorted by position_before()), first the
// larger; a voxel is on at most one.
std::vector<CellPlane> fit_cell_planes(const geometry::VoxelKey& cell, std::span<const Eigen::Vector3f> positions,
                                       const AnomalyConfig& config);

// The order a cell's voxels are fitted in: by x, then y, then z.
inline bool position_before(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

}  // namespace thermolio::anomaly
