#pragma once
// Clouds of known geometry for the renderer tests: voxels on a regular grid of a rectangle.
#include <vector>

#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::render::test {

// Voxels at the centres of a `spacing_m` grid over x in [x0, x1], z in [z0, z1] at depth y, all at
// `temperature_c`.
inline void add_xz_rectangle(std::vector<fusion::VoxelRecord>& out, float x0, float x1, float z0, float z1,
                             float y, float temperature_c, float spacing_m = 0.01f) {
  const int nx = static_cast<int>((x1 - x0) / spacing_m + 0.5f),
            nz = static_cast<int>((z1 - z0) / spacing_m + 0.5f);
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < nz; ++k) {
      fusion::VoxelRecord r;
      r.position_m = {x0 + (static_cast<float>(i) + 0.5f) * spacing_m, y,
                      z0 + (static_cast<float>(k) + 0.5f) * spacing_m};
      r.temperature_c = temperature_c;
      r.temperature_min_c = r.temperature_max_c = temperature_c;
      r.observations = 1;
      r.weight_sum = 1;
      r.voxel_size_m = spacing_m;
      out.push_back(r);
    }
  }
}

// A cold plane (10 degC, x -2..2 m, z -1.5..1.5 m at y = 1) with a hot square (40 degC, x 0.5..1.5,
// z 0.2..1.0) 1 m in front of it (y = 0), towards a camera on -y. The square comes first, so a renderer
// that let later voxels win instead of nearer ones would show the plane through it.
inline std::vector<fusion::VoxelRecord> hot_square_before_plane() {
  std::vector<fusion::VoxelRecord> v;
  add_xz_rectangle(v, 0.5f, 1.5f, 0.2f, 1.0f, 0, 40);
  add_xz_rectangle(v, -2, 2, -1.5f, 1.5f, 1, 10);
  return v;
}

}  // namespace thermolio::render::test
