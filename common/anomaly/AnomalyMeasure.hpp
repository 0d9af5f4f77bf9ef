#pragma once
// A cluster of voxels warmer or colder than their surface, measured on its half-maximum region
// (AnomalyConfig::extent_fraction) and classified (AnomalyDetector.hpp lists the kinds and why).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "common/anomaly/Anomaly.hpp"
#include "common/anomaly/AnomalyConfig.hpp"
#include "common/anomaly/SurfaceVoxel.hpp"

namespace thermolio::anomaly {

// The cluster `grown` (voxel indices, seeded at `seed`, peak |dT| `peak`), per voxel index its residual,
// noise and background; seed_patch_normal: of the surface patch the seed lies on. nullopt when fewer than
// three of its voxels reach the half-maximum. Anomaly::voxel_indices: those of `grown` in the region.
std::optional<Anomaly> measure_cluster(std::span<const std::uint32_t> grown, std::span<const float> residual,
                                       std::span<const float> noise, std::span<const float> background,
                                       std::span<const SurfaceVoxel> voxels,
                                       const std::optional<Eigen::Vector3d>& seed_patch_normal,
                                       std::uint32_t seed, double peak, const AnomalyConfig& config,
                                       double voxel_size_m);

// Area of points on a plane (u, v: its axes): the cells of edge cell_m they fall in, after a closing (the
// LiDAR's scan lines leave gaps of a cell or two between the voxels of a surface seen once).
double area_on_plane(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& u,
                     const Eigen::Vector3d& v, double cell_m);

// The q-quantile (0..1) of `values` (by rank, no interpolation); 0 for none.
double quantile(std::vector<double> values, double q);

}  // namespace thermolio::anomaly
