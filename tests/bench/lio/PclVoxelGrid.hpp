#pragma once
// PCL's VoxelGrid and UniformSampling on a scan, in its own translation unit so that PCL's heavy headers compile once.
#include <cstddef>
#include <vector>

#include "common/lio/LioTypes.hpp"

namespace thermolio::lio::bench {

// Median CPU ms over `repetitions` of: copy into a pcl::PointCloud<PointXYZI>, VoxelGrid at leaf_m, copy back
// (what Downsample.cpp would have to do). out_points: the filtered size.
double pcl_voxel_grid_ms(const std::vector<LidarPoint>& scan, float leaf_m, int repetitions, std::size_t& out_points);
// The same with pcl::UniformSampling (keeps the point nearest each voxel's centre, as voxel_downsample does).
double pcl_uniform_sampling_ms(const std::vector<LidarPoint>& scan, float leaf_m, int repetitions,
                               std::size_t& out_points);

}  // namespace thermolio::lio::bench
