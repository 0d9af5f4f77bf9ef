#pragma once
// Eye-dome lighting (Boucheny 2009, as in CloudCompare and Potree): shading from the depth buffer alone,
// so a point cloud without normals reads as surfaces. A pixel is darkened by how much nearer than it its
// neighbours are; the depth step is measured in pixel footprints (metres one pixel spans at that depth,
// or the voxel's own size if larger: a surface is not resolved finer than its voxels), so the look is the
// same for perspective and orthographic views and any scale: silhouettes get a dark outline, a slope
// facing away from the viewer a darker tone, a surface facing it none.
#include <span>
#include <vector>

#include "common/fusion/VoxelRecord.hpp"
#include "common/render/SplatBuffer.hpp"
#include "common/render/ViewCamera.hpp"

namespace thermolio::render {

// Per pixel a factor in (0, 1] to multiply the colour with (1 for empty pixels and strength 0).
std::vector<float> eye_dome_shading(const SplatBuffer& buffer, std::span<const fusion::VoxelRecord> voxels,
                                    const ViewCamera& camera, double strength);

}  // namespace thermolio::render
