#pragma once
// Z-buffered splatting: each voxel covers a square (small) or a disc (from 3 px) of pixels at one depth;
// per pixel the nearest voxel wins. The buffer keeps the winner's index and depth, so colouring and shading
// run once per pixel afterwards, not once per splat.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "common/fusion/VoxelRecord.hpp"
#include "common/render/RenderConfig.hpp"
#include "common/render/ViewCamera.hpp"

namespace thermolio::render {

class SplatBuffer {
 public:
  static constexpr uint32_t kEmpty = std::numeric_limits<uint32_t>::max();

  SplatBuffer(int width_px, int height_px);

  // A splat of `diameter_px` centred at (u, v) (pixel i covers [i, i+1)), depth in metres along the view.
  void splat(float u_px, float v_px, float depth_m, float diameter_px, uint32_t index);

  // Overwrites a pixel (hole filling).
  void set(int x, int y, float depth_m, uint32_t index) {
    depth_[offset(x, y)] = depth_m;
    index_[offset(x, y)] = index;
  }

  int width_px() const { return width_; }
  int height_px() const { return height_; }
  uint32_t index(int x, int y) const { return index_[offset(x, y)]; }
  float depth_m(int x, int y) const { return depth_[offset(x, y)]; }
  std::span<const uint32_t> indices() const { return index_; }
  std::span<const float> depths_m() const { return depth_; }

 private:
  std::size_t offset(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  }
  void write(std::size_t at, float depth_m, uint32_t index) {
    if (depth_m < depth_[at]) {
      depth_[at] = depth_m;
      index_[at] = index;
    }
  }

  int width_, height_;
  std::vector<float> depth_;
  std::vector<uint32_t> index_;
};

struct SplatStats {
  std::size_t voxels = 0;   // given
  std::size_t in_view = 0;  // finite, in front of the camera and overlapping the viewport
};

// Splats every voxel of `voxels` (index = position in the span) through `camera`; the diameter comes from
// config.point_size_px or each voxel's voxel_size_m (see RenderConfig).
SplatStats splat_voxels(std::span<const fusion::VoxelRecord> voxels, const ViewCamera& camera,
                        const RenderConfig& config, SplatBuffer& buffer);

}  // namespace thermolio::render
