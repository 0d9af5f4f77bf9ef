#pragma once
// Synthetic voxels of flat surfaces for the merge's tests: a grid of voxels on a rectangle, optionally
// turned, thickened and with a given observation weight.
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze::merge::test {

// Voxels every `step_m` over a `width_m` x `height_m` rectangle in the plane spanned by u and v through
// `origin`, `layers` deep along u x v (every step_m), each with `weight` per observation and `temperature_c`.
inline std::vector<fusion::VoxelRecord> plane_voxels(const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
                                                     const Eigen::Vector3d& v, double width_m,
                                                     double height_m, double step_m, float weight,
                                                     float temperature_c, int layers = 1) {
  std::vector<fusion::VoxelRecord> out;
  const Eigen::Vector3d n = u.cross(v).normalized();
  for (double a = step_m / 2; a < width_m; a += step_m)
    for (double b = step_m / 2; b < height_m; b += step_m)
      for (int l = 0; l < layers; ++l) {
        fusion::VoxelRecord r;
        r.position_m = (origin + a * u.normalized() + b * v.normalized() + l * step_m * n).cast<float>();
        r.temperature_c = r.temperature_min_c = r.temperature_max_c = temperature_c;
        r.observations = 4;
        r.weight_sum = 4 * weight;
        r.voxel_size_m = 0.02f;
        r.first_ns = 1000;
        r.last_ns = 2000;
        out.push_back(r);
      }
  return out;
}

}  // namespace thermolio::analyze::merge::test
