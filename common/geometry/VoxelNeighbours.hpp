#pragma once
// The offsets of a voxel's neighbourhood: 1 (itself), 7 (+ 6 faces), 19 (+ 12 edges) or 27 (+ 8 corners)
// cells, own voxel first, then faces, edges, corners. A search that stops early (a full top-k of close
// points) has then looked at the most likely cells; the order never changes which points are nearest, only
// which of two equally near ones comes first.
#include <vector>

#include "common/geometry/VoxelKey.hpp"

namespace thermolio::geometry {

// Throws std::invalid_argument unless cells is 1, 7, 19 or 27.
std::vector<VoxelKey> neighbour_offsets(int cells);

}  // namespace thermolio::geometry
