#pragma once
// A thermal map made straight from the simulator's truth, to check bench_fusion_accuracy itself (and to
// develop it without a daemon): from the true camera pose every frame_step_s, rays through every
// pixel_step_px-th pixel hit the scene; each hit is one observation (true temperature + Gaussian noise)
// of the 2 cm voxel it falls in. The map and the trajectory are written in a made-up LIO world (the scene
// moved by a known rigid transform), so the evaluation has to align them as it would the daemon's.
// leak_occluded: a ray that hits an occluder (a surface named *pillar*) also paints the surface behind it
// with the occluder's temperature - what a fusion without an occlusion test would do.
#include <string>

namespace thermolio::bench {

struct SyntheticMapConfig {
  double frame_step_s = 0.2;
  int pixel_step_px = 4;
  double noise_c = 0.1;            // 1 sigma per observation
  double voxel_size_m = 0.02;
  double position_noise_m = 0.0;   // 1 sigma per observation and axis
  bool leak_occluded = false;
  unsigned seed = 1;
};

// Writes map_path (binary PLY, the daemon's --map-out fields) and estimate_path (TUM). Throws
// std::runtime_error naming the input or output that is wrong.
void write_synthetic_map(const std::string& truth_dir, const std::string& map_path,
                         const std::string& estimate_path, const SyntheticMapConfig& config);

}  // namespace thermolio::bench
