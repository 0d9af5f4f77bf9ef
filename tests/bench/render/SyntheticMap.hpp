#pragma once
// A thermal voxel map of a plausible inspection site, built without recorded data: a street (ground 40 x 30
// m) in front of a 12 m facade with windows, a warm delamination patch and a hot pipe, crossed by a
// pedestrian overpass (deck on two pillars). Surfaces are sampled on a regular grid of `spacing_m` (the
// voxel size) with the mean position jittered inside the voxel, as ThermalVoxelMap reports it. At 2 cm
// the site gives ~5 million voxels.
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::render::bench {

struct Rectangle {
  Eigen::Vector3f origin_m, u_axis, v_axis;  // unit axes
  float u_size_m, v_size_m;
  std::function<float(float u_m, float v_m)> temperature_c;
};

inline std::vector<Rectangle> site_surfaces() {
  const Eigen::Vector3f X = Eigen::Vector3f::UnitX(), Y = Eigen::Vector3f::UnitY(),
                        Z = Eigen::Vector3f::UnitZ();
  std::vector<Rectangle> s;
  // Ground, sun-warmed towards +y, cooler in the overpass' shadow (y in 8 .. 12).
  s.push_back({{-20, -15, 0}, X, Y, 40, 30, [](float u, float v) {
                 const float y = v - 15;
                 float t = 17 + 0.25f * y + 1.5f * std::sin(0.3f * u);
                 if (y > 8 && y < 12) t -= 4;
                 return t;
               }});
  // Facade at y = 15, 12 m high; windows (cold glass) on a 4 m grid, a warm delamination patch, a pipe.
  s.push_back({{-20, 15, 0}, X, Z, 40, 12, [](float u, float v) {
                 float t = 19 + 0.3f * v;
                 const float wu = std::fmod(u, 4.0f), wv = std::fmod(v, 4.0f);
                 if (v > 1 && wu > 1.2f && wu < 2.8f && wv > 1.0f && wv < 3.0f) t = 11 + 0.5f * wv;
                 const float du = u - 27.0f, dv = v - 6.5f;
                 t += 8.0f * std::exp(-(du * du + dv * dv) / 1.2f);
                 if (std::abs(u - 6.0f) < 0.08f) t = 48;
                 return t;
               }});
  // Overpass deck: 40 m along x at y 8 .. 12, 5 m up, 0.8 m thick: top, underside, two sides.
  s.push_back(
      {{-20, 8, 5.8f}, X, Y, 40, 4, [](float u, float v) { return 30 + 0.5f * std::sin(u) + 0.2f * v; }});
  s.push_back({{-20, 8, 5.0f}, X, Y, 40, 4, [](float u, float) { return 14 + 0.05f * u; }});
  s.push_back({{-20, 8, 5.0f}, X, Z, 40, 0.8f, [](float u, float) { return 24 + 0.1f * u; }});
  s.push_back({{-20, 12, 5.0f}, X, Z, 40, 0.8f, [](float u, float) { return 22 + 0.1f * u; }});
  // Two pillars 1 x 1 m under the deck.
  for (float px : {-8.0f, 8.0f}) {
    s.push_back({{px, 9.5f, 0}, X, Z, 1, 5, [](float, float v) { return 16 + 0.4f * v; }});
    s.push_back({{px, 10.5f, 0}, X, Z, 1, 5, [](float, float v) { return 15 + 0.4f * v; }});
    s.push_back({{px, 9.5f, 0}, Y, Z, 1, 5, [](float, float v) { return 16.5f + 0.4f * v; }});
    s.push_back({{px + 1, 9.5f, 0}, Y, Z, 1, 5, [](float, float v) { return 17 + 0.4f * v; }});
  }
  return s;
}

inline std::vector<fusion::VoxelRecord> site_map(float spacing_m, uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-0.25f * spacing_m, 0.25f * spacing_m);
  std::normal_distribution<float> noise(0.0f, 0.1f);
  std::vector<fusion::VoxelRecord> out;
  for (const Rectangle& r : site_surfaces()) {
    const int nu = static_cast<int>(r.u_size_m / spacing_m), nv = static_cast<int>(r.v_size_m / spacing_m);
    const Eigen::Vector3f normal = r.u_axis.cross(r.v_axis);
    for (int i = 0; i < nu; ++i) {
      for (int j = 0; j < nv; ++j) {
        const float u = (static_cast<float>(i) + 0.5f) * spacing_m,
                    v = (static_cast<float>(j) + 0.5f) * spacing_m;
        fusion::VoxelRecord rec;
        rec.position_m = r.origin_m + r.u_axis * (u + jitter(rng)) + r.v_axis * (v + jitter(rng)) +
                         normal * (0.2f * jitter(rng));
        rec.temperature_c = r.temperature_c(u, v) + noise(rng);
        rec.temperature_std_c = 0.1f;
        rec.temperature_min_c = rec.temperature_c - 0.2f;
        rec.temperature_max_c = rec.temperature_c + 0.2f;
        rec.weight_sum = 3;
        rec.observations = 4;
        rec.voxel_size_m = spacing_m;
        out.push_back(rec);
      }
    }
  }
  return out;
}

}  // namespace thermolio::render::bench
