#pragma once
// The rules that turn smooth regions of cells into structures (see SurfaceSegmenter.hpp for the order).
// Every cell ends in one group; a group is one component to be, of one class.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "clients/analyze/segment/PclRegions.hpp"
#include "clients/analyze/segment/SegmenterConfig.hpp"
#include "clients/analyze/segment/SurfaceClass.hpp"
#include "clients/analyze/segment/VoxelCells.hpp"
#include "clients/analyze/segment/WindowFinder.hpp"
#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze::segment {

struct CellGroup {
  SurfaceClass surface_class = SurfaceClass::kOther;
  std::vector<WallPlane> wall_planes;  // walls: the planes of their main regions (where windows are sought)
};

struct CellGroups {
  std::vector<CellGroup> groups;
  std::vector<uint32_t> group_of_cell;  // every cell's group
};

// `ground_cells`: cells on the ground plane (they form group 0, class ground, when there are any).
CellGroups label_structures(const VoxelCells& cells, std::span<const fusion::VoxelRecord> voxels,
                            const GroundPlane& ground, const std::vector<uint8_t>& ground_cells,
                            const std::vector<std::vector<uint32_t>>& regions, const SegmenterConfig& config);

}  // namespace thermolio::analyze::segment
