#pragma once
// The two steps of the segmentation that PCL does (its headers stay in PclRegions.cpp): the ground plane
// by RANSAC among near-horizontal cells, and region growing over the cells' normals.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "clients/analyze/segment/SegmenterConfig.hpp"
#include "clients/analyze/segment/VoxelCells.hpp"

namespace thermolio::analyze::segment {

// A plane n . x + offset_m = 0, n unit and pointing up (n.z > 0).
struct GroundPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset_m = 0;
  double height_m(const Eigen::Vector3d& p) const { return normal.dot(p) + offset_m; }
};

// RANSAC (pcl::SACMODEL_PERPENDICULAR_PLANE about world z, within max_tilt_deg) over `points`: the plane
// with the most points within distance_m. nullopt with fewer than 3 points or no plane found.
std::optional<GroundPlane> fit_ground_plane(std::span<const Eigen::Vector3d> points, double max_tilt_deg,
                                            double distance_m);

struct RegionGrowingOptions {
  int neighbours = 16;
  double smoothness_deg = 8.0;
  double curvature = 0.08;
  int min_cells = 10;
};

// pcl::RegionGrowing over the cells `cells` (each with a normal): regions of cells whose normals change
// by less than smoothness_deg from neighbour to neighbour, as lists of cell indices. Cells of no region
// (too rough, or in a region smaller than min_cells) are not listed.
std::vector<std::vector<uint32_t>> grow_regions(const VoxelCells& voxel_cells, std::span<const uint32_t> cells,
                                                const RegionGrowingOptions& options);

// Splits a region into planes (pcl::SACMODEL_PLANE, RANSAC, inliers within distance_m): the largest plane,
// then the largest of the rest, while the rest holds at least min_cells. A ramp running into its landing
// at a 5 degree crease is one smooth region to region growing; it is two planes.
std::vector<std::vector<uint32_t>> split_planes(const VoxelCells& voxel_cells, const std::vector<uint32_t>& region,
                                                double distance_m, std::size_t min_cells);

}  // namespace thermolio::analyze::segment
