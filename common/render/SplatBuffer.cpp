#include "common/render/SplatBuffer.hpp"

#include <algorithm>
#include <cmath>

namespace thermolio::render {

SplatBuffer::SplatBuffer(int width_px, int height_px)
    : width_(width_px),
      height_(height_px),
      depth_(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px),
             std::numeric_limits<float>::infinity()),
      index_(depth_.size(), kEmpty) {}

void SplatBuffer::splat(float u_px, float v_px, float depth_m, float diameter_px, uint32_t index) {
  if (diameter_px <= 1.5f) {
    // The common case at survey scale: a voxel smaller than a pixel.
    const float fx = std::floor(u_px), fy = std::floor(v_px);
    if (fx < 0 || fy < 0 || fx >= static_cast<float>(width_) || fy >= static_cast<float>(height_)) return;
    write(offset(static_cast<int>(fx), static_cast<int>(fy)), depth_m, index);
    return;
  }
  // Pixels whose centre (i + 0.5) lies within the splat.
  const float r = 0.5f * diameter_px;
  const float x_lo = std::ceil(u_px - r - 0.5f), x_hi = std::floor(u_px + r - 0.5f);
  const float y_lo = std::ceil(v_px - r - 0.5f), y_hi = std::floor(v_px + r - 0.5f);
  if (x_hi < 0 || y_hi < 0 || x_lo >= static_cast<float>(width_) || y_lo >= static_cast<float>(height_))
    return;
  const int x0 = std::max(0, static_cast<int>(x_lo)), x1 = std::min(width_ - 1, static_cast<int>(x_hi));
  const int y0 = std::max(0, static_cast<int>(y_lo)), y1 = std::min(height_ - 1, static_cast<int>(y_hi));
  if (diameter_px < 3.0f) {
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) write(offset(x, y), depth_m, index);
    }
    return;
  }
  const float r2 = r * r;
  for (int y = y0; y <= y1; ++y) {
    const float dy = static_cast<float>(y) + 0.5f - v_px;
    const float span2 = r2 - dy * dy;
    if (span2 < 0) continue;
    const float half = std::sqrt(span2);
    const int xa = std::max(x0, static_cast<int>(std::ceil(u_px - half - 0.5f)));
    const int xb = std::min(x1, static_cast<int>(std::floor(u_px + half - 0.5f)));
    for (int x = xa; x <= xb; ++x) write(offset(x, y), depth_m, index);
  }
}

SplatStats splat_voxels(std::span<const fusion::VoxelRecord> voxels, const ViewCamera& camera,
                        const RenderConfig& config, SplatBuffer& buffer) {
  SplatStats stats;
  stats.voxels = voxels.size();
  const float fixed_px = static_cast<float>(config.point_size_px);
  const float scale = static_cast<float>(config.splat_scale),
              max_px = static_cast<float>(config.max_splat_px);
  const float w = static_cast<float>(buffer.width_px()), h = static_cast<float>(buffer.height_px());
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const fusion::VoxelRecord& v = voxels[i];
    float u = 0, vv = 0, depth = 0;
    if (!camera.project(v.position_m, u, vv, depth)) continue;  // NaN positions fail here too
    float diameter = fixed_px;
    if (diameter <= 0) {
      const float size_m = v.voxel_size_m > 0 ? v.voxel_size_m : 0.0f;
      diameter = std::clamp(size_m * scale * camera.pixels_per_m_at(depth), 1.0f, max_px);
    }
    const float r = 0.5f * diameter;
    if (!(u + r >= 0 && vv + r >= 0 && u - r < w && vv - r < h)) continue;
    ++stats.in_view;
    buffer.splat(u, vv, depth, diameter, static_cast<uint32_t>(i));
  }
  return stats;
}

}  // namespace thermolio::render
