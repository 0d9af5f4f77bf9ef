#pragma once
// The merged voxels as a thermal voxel map that `save_map` writes and every map reader takes (map.tlmap): the
// reference session's map configuration (voxel sizes, tiles), one entry of the session table per merged
// session (a voxel's session_index says which view it comes from), each voxel's statistics as the view
// measured them (mean, West's sum from the standard deviation, min, max, weight, observations, times).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "common/fusion/FusionConfig.hpp"
#include "common/fusion/ThermalVoxelMap.hpp"
#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze::merge {

struct MergedMap {
  fusion::ThermalVoxelMap map;
  // Voxels that met another in one cell of the map's tiles (float rounding at a cell boundary of a position
  // the fusion placed in the neighbouring cell): the one with the larger weight sum stays.
  std::size_t duplicates = 0;
};

// session_ids: the session table (at least one, and more than any voxel's session_index). Throws
// std::invalid_argument naming what does not fit (a voxel's session, more voxels than config.max_voxels).
MergedMap build_merged_map(std::span<const fusion::VoxelRecord> voxels, const fusion::FusionConfig& config,
                           std::vector<std::string> session_ids);

}  // namespace thermolio::analyze::merge
