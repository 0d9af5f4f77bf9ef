#pragma once
// Voxel-grid filter of a scan: one representative point per occupied cube of side leaf_m. The
// representative is a real point of the scan (the one nearest to its voxel's centre), not a centroid, so it
// keeps its own stamp and intensity and deskewing it is exact. The output keeps input (time) order.
#include <vector>

#include "common/lio/LioTypes.hpp"

namespace thermolio::lio {

// leaf_m <= 0 copies the input. `out` is overwritten (its capacity reused); in and out must differ.
// Throws std::invalid_argument for a non-finite leaf_m.
void voxel_downsample(const std::vector<LidarPoint>& in, float leaf_m, std::vector<LidarPoint>& out);

}  // namespace thermolio::lio
