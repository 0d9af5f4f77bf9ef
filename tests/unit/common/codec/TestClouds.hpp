#pragma once
// Synthetic clouds for the codec tests: seeded, small, and with points far enough apart (relative to the
// default precisions) that matching decoded to original points is unambiguous.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>

#include "common/codec/ThermalCloud.hpp"

namespace thermolio::codec::testing {

struct WhichAttributes {
  bool temperature = true;
  bool intensity = true;
  bool time = true;
};

// Uniform in a box of `extent_m`, offset from the origin like a scan; temperatures 20-40 degC, integer
// intensities 0-255, times in acquisition order 10 us apart.
inline ThermalCloud random_cloud(std::size_t n, std::uint32_t seed, double extent_m = 10.0,
                                 WhichAttributes which = {}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(0.0f, static_cast<float>(extent_m));
  std::uniform_real_distribution<float> temp(20.0f, 40.0f);
  std::uniform_int_distribution<int> refl(0, 255);
  ThermalCloud c;
  c.position_m.resize(n);
  for (auto& p : c.position_m)
    p = {pos(rng) + 5.0f, pos(rng) - 0.5f * static_cast<float>(extent_m), pos(rng) - 1.5f};
  if (which.temperature) {
    c.temperature_c.resize(n);
    for (auto& t : c.temperature_c) t = temp(rng);
  }
  if (which.intensity) {
    c.intensity.resize(n);
    for (auto& v : c.intensity) v = static_cast<float>(refl(rng));
  }
  if (which.time) {
    c.time_s.resize(n);
    for (std::size_t i = 0; i < n; ++i) c.time_s[i] = static_cast<float>(i) * 1e-5f;
  }
  return c;
}

// A floor and a wall on a 2 cm grid with a smooth temperature field (a warm patch on the wall), per-surface
// intensity, times in raster order.
inline ThermalCloud structured_cloud(std::size_t side, WhichAttributes which = {}) {
  ThermalCloud c;
  const float spacing_m = 0.02f;
  for (int surface = 0; surface < 2; ++surface) {
    for (std::size_t i = 0; i < side; ++i) {
      for (std::size_t j = 0; j < side; ++j) {
        const float u = static_cast<float>(i) * spacing_m;
        const float v = static_cast<float>(j) * spacing_m;
        const std::array<float, 3> p = surface == 0 ? std::array<float, 3>{6.0f + u, v, -1.5f}
                                                    : std::array<float, 3>{12.0f, v, -1.5f + u};
        c.position_m.push_back(p);
        const float hot = std::exp(-((u - 0.4f) * (u - 0.4f) + (v - 0.3f) * (v - 0.3f)) / 0.05f);
        if (which.temperature) c.temperature_c.push_back(26.0f + 3.0f * std::sin(u) + 8.0f * hot);
        if (which.intensity) c.intensity.push_back(surface == 0 ? 40.0f : 180.0f + static_cast<float>(i % 7));
      }
    }
  }
  if (which.time) {
    c.time_s.resize(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) c.time_s[i] = static_cast<float>(i) * 1e-5f;
  }
  return c;
}

}  // namespace thermolio::codec::testing
