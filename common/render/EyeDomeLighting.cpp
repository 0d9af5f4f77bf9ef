#include "common/render/EyeDomeLighting.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace thermolio::render {

namespace {

// Response of one neighbour: depth step in footprints per pixel of distance; capped so a single deep
// silhouette does not turn the pixel black, and a background neighbour counts as this cap (an outline).
constexpr float kMaxStep = 4.0f;
// exp(-kGain * strength * sum over the 8 neighbours): a 45-degree slope (~1 footprint per pixel towards 3
// of the 8 neighbours) loses ~25 %, a silhouette against the background ~70 %.
constexpr float kGain = 0.1f;
constexpr float kMinShade = 0.25f;

}  // namespace

std::vector<float> eye_dome_shading(const SplatBuffer& buffer, std::span<const fusion::VoxelRecord> voxels,
                                    const ViewCamera& camera, double strength) {
  const int w = buffer.width_px(), h = buffer.height_px();
  std::vector<float> shade(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 1.0f);
  if (strength <= 0) return shade;
  const float gain = kGain * static_cast<float>(strength);
  constexpr std::array<std::array<int, 2>, 8> kNeighbours{
      {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}}};
  constexpr float kInvSqrt2 = 0.70710678f;
  const auto indices = buffer.indices();
  const auto depths = buffer.depths_m();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t at =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      const uint32_t id = indices[at];
      if (id == SplatBuffer::kEmpty) continue;
      const float z = depths[at];
      const float footprint_m = std::max(1.0f / camera.pixels_per_m_at(z),
                                         voxels[id].voxel_size_m > 0 ? voxels[id].voxel_size_m : 0.0f);
      const float inv_footprint = 1.0f / footprint_m;
      float sum = 0;
      for (const auto& [dx, dy] : kNeighbours) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const std::size_t n =
            static_cast<std::size_t>(ny) * static_cast<std::size_t>(w) + static_cast<std::size_t>(nx);
        if (indices[n] == SplatBuffer::kEmpty) {
          sum += kMaxStep;
          continue;
        }
        float step = (z - depths[n]) * inv_footprint;
        if (dx != 0 && dy != 0) step *= kInvSqrt2;
        sum += std::clamp(step, 0.0f, kMaxStep);
      }
      shade[at] = std::max(kMinShade, std::exp(-gain * sum));
    }
  }
  return shade;
}

}  // namespace thermolio::render
