#pragma once
// The cells of edge cell_m a straight segment crosses, in order from its start: Amanatides & Woo 1987, "A
// fast voxel traversal algorithm for ray tracing". For free-space checks (align's FreeSpaceCheck: what a
// LiDAR ray crossed) and lines of sight (the report's thermal frames: what stands between the camera and an
// anomaly).
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "common/geometry/VoxelKey.hpp"

namespace thermolio::geometry {

// Calls visit(key) for each cell from `from`'s to `to`'s (both included); nothing for a segment of no length
// or with an end that has no key. `visit` may return void, or bool: false stops the walk.
template <typename Visit>
void traverse_segment_cells(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double cell_m,
                            Visit&& visit) {
  const Eigen::Vector3d d = to - from;
  const double length = d.norm();
  if (!(length > 0)) return;
  const Eigen::Vector3d dir = d / length;
  const Eigen::Vector3d s = from / cell_m;
  if (!geometry::has_voxel_key(s) || !geometry::has_voxel_key(Eigen::Vector3d(to / cell_m))) return;
  geometry::VoxelKey key = geometry::voxel_key_of_scaled(s);
  int32_t* k[3] = {&key.x, &key.y, &key.z};
  int step[3];
  double t_max[3], t_delta[3];
  for (int i = 0; i < 3; ++i) {
    if (dir(i) > 0) {
      step[i] = 1;
      t_max[i] = ((*k[i] + 1) * cell_m - from(i)) / dir(i);
      t_delta[i] = cell_m / dir(i);
    } else if (dir(i) < 0) {
      step[i] = -1;
      t_max[i] = (*k[i] * cell_m - from(i)) / dir(i);
      t_delta[i] = -cell_m / dir(i);
    } else {
      step[i] = 0;
      t_max[i] = t_delta[i] = std::numeric_limits<double>::infinity();
    }
  }
  for (;;) {
    if constexpr (std::is_same_v<decltype(visit(key)), bool>) {
      if (!visit(key)) return;
    } else {
      visit(key);
    }
    const int axis = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    if (t_max[axis] > length) return;
    *k[axis] += step[axis];
    t_max[axis] += t_delta[axis];
  }
}

}  // namespace thermolio::geometry
