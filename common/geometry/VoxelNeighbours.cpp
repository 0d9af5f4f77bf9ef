#include "common/geometry/VoxelNeighbours.hpp"

#include <stdexcept>
#include <string>

namespace thermolio::geometry {

std::vector<VoxelKey> neighbour_offsets(int cells) {
  if (cells != 1 && cells != 7 && cells != 19 && cells != 27)
    throw std::invalid_argument("neighbour_offsets: cells = " + std::to_string(cells) +
                                " must be 1, 7, 19 or 27");
  std::vector<VoxelKey> faces, edges, corners;
  for (int32_t dx = -1; dx <= 1; ++dx)
    for (int32_t dy = -1; dy <= 1; ++dy)
      for (int32_t dz = -1; dz <= 1; ++dz) {
        const int nonzero = (dx != 0) + (dy != 0) + (dz != 0);
        if (nonzero == 1) faces.push_back({dx, dy, dz});
        if (nonzero == 2) edges.push_back({dx, dy, dz});
        if (nonzero == 3) corners.push_back({dx, dy, dz});
      }
  std::vector<VoxelKey> out{{0, 0, 0}};
  if (cells >= 7) out.insert(out.end(), faces.begin(), faces.end());
  if (cells >= 19) out.insert(out.end(), edges.begin(), edges.end());
  if (cells >= 27) out.insert(out.end(), corners.begin(), corners.end());
  return out;
}

}  // namespace thermolio::geometry
