#include "common/render/HoleFilling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace thermolio::render {

namespace {

constexpr int kMinNearerNeighbours = 6;
// "Far behind": more than this many footprints (pixel footprint or voxel size, whichever is larger) deeper
// than the neighbour; a slope seen at an angle changes by ~1 footprint per pixel.
constexpr float kBehindFootprints = 4.0f;

}  // namespace

std::size_t fill_holes(SplatBuffer& buffer, std::span<const fusion::VoxelRecord> voxels,
                       const ViewCamera& camera, int passes) {
  const int w = buffer.width_px(), h = buffer.height_px();
  std::size_t changed_total = 0;
  std::vector<uint32_t> src_index;
  std::vector<float> src_depth;
  constexpr std::array<std::array<int, 2>, 8> kNeighbours{
      {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}}};
  for (int pass = 0; pass < passes; ++pass) {
    // Read from a copy so a pass does not feed on its own fills (a hole would grow from one side).
    src_index.assign(buffer.indices().begin(), buffer.indices().end());
    src_depth.assign(buffer.depths_m().begin(), buffer.depths_m().end());
    std::size_t changed = 0;
    for (int y = 1; y + 1 < h; ++y) {
      for (int x = 1; x + 1 < w; ++x) {
        const std::size_t at =
            static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
        const float z = src_depth[at];  // +inf when empty
        int nearer = 0;
        float best_z = z;
        uint32_t best_id = SplatBuffer::kEmpty;
        for (const auto& [dx, dy] : kNeighbours) {
          const std::size_t n = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(at) + dy * w + dx);
          const uint32_t nid = src_index[n];
          if (nid == SplatBuffer::kEmpty) continue;
          const float nz = src_depth[n];
          const float size_m = std::max(1.0f / camera.pixels_per_m_at(nz), voxels[nid].voxel_size_m);
          if (nz + kBehindFootprints * size_m < z) {
            ++nearer;
            if (nz < best_z) {
              best_z = nz;
              best_id = nid;
            }
          }
        }
        if (nearer >= kMinNearerNeighbours) {
          buffer.set(x, y, best_z, best_id);
          ++changed;
        }
      }
    }
    changed_total += changed;
    if (changed == 0) break;
  }
  return changed_total;
}

}  // namespace thermolio::render
