#pragma once
// Per component: voxel count, surface area, axis-aligned box, temperature statistics (mean, min, max, 5th
// and 95th percentile over its voxels) and where its hottest and coldest working cells are.
#include <cstdint>
#include <span>
#include <vector>

#include "clients/analyze/segment/Segmentation.hpp"
#include "clients/analyze/segment/VoxelCells.hpp"
#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze::segment {

// `voxel_component`: each voxel's index into `classes` (Segmentation::kNoComponent: none). Components
// without voxels are dropped and the others renumbered in order; voxel_component is renumbered with them.
std::vector<SegmentedComponent> component_statistics(std::span<const fusion::VoxelRecord> voxels,
                                                     const VoxelCells& cells,
                                                     std::vector<uint32_t>& voxel_component,
                                                     const std::vector<SurfaceClass>& classes);

}  // namespace thermolio::analyze::segment
