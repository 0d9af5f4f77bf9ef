#pragma once
// Closes the pinholes splatting leaves: a voxel holds the mean position of its points, not the voxel
// centre, so neighbouring splats do not tile the surface exactly. A pixel that is empty, or shows a surface
// far behind what nearly all of its neighbours show (seen through a pinhole of the near surface), takes
// the nearest of its neighbours. Requiring 6 of the 8 neighbours keeps straight edges and corners (5 or
// fewer) and real gaps wider than 2 pixels (windows, the sky) untouched.
#include <span>

#include "common/fusion/VoxelRecord.hpp"
#include "common/render/SplatBuffer.hpp"
#include "common/render/ViewCamera.hpp"

namespace thermolio::render {

// `passes` rounds (each closes holes up to ~2 pixels wide); returns the pixels changed.
std::size_t fill_holes(SplatBuffer& buffer, std::span<const fusion::VoxelRecord> voxels,
                       const ViewCamera& camera, int passes = 2);

}  // namespace thermolio::render
