#pragma once
// Voxel-grid downsampling that keeps real points: one representative per occupied cube of side leaf_m, the
// point nearest its voxel's centre (the first of equally near ones), not a centroid, so a representative
// keeps its own attributes (stamp, intensity). The selection is returned as input indices in input order.
//
//   VoxelDownsampler filter;   // reuse it: once warm it allocates nothing
//   filter.select(points.size(), 0.5f, [&](std::size_t i) { return points[i].position_m; }, kept);
//
// Not thread-safe (it holds its scratch grid); one per thread.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/geometry/VoxelGrid.hpp"
#include "common/geometry/VoxelKey.hpp"

namespace thermolio::geometry {

class VoxelDownsampler {
 public:
  // position_of(i) -> Eigen::Vector3f for i in [0, count). `kept` is overwritten with the chosen indices,
  // ascending. Points that are not finite or beyond the key range (VoxelKey.hpp) are never chosen. Throws
  // std::invalid_argument unless leaf_m is positive and finite.
  template <typename PositionOf>
  void select(std::size_t count, float leaf_m, PositionOf&& position_of, std::vector<uint32_t>& kept) {
    if (!(leaf_m > 0) || !std::isfinite(leaf_m))
      throw std::invalid_argument("VoxelDownsampler::select: leaf_m = " + std::to_string(leaf_m) +
                                  " must be positive and finite");
    grid_.clear();
    const float inv_leaf = 1.0f / leaf_m;
    for (std::size_t i = 0; i < count; ++i) {
      const Eigen::Vector3f s = position_of(i) * inv_leaf;
      if (!has_voxel_key(s)) continue;  // not finite or absurdly far: no voxel for it
      const VoxelKey key = voxel_key_of_scaled(s);
      const Eigen::Vector3f centre(static_cast<float>(key.x) + 0.5f, static_cast<float>(key.y) + 0.5f,
                                   static_cast<float>(key.z) + 0.5f);
      const float d = (s - centre).squaredNorm();  // in leaf units
      const auto [index, created] = grid_.insert(key);
      Candidate& c = grid_[index];
      if (created || d < c.distance_sq) c = Candidate{static_cast<uint32_t>(i), d};
    }
    // Back to input order without a sort: mark the chosen points, then walk the input.
    keep_.assign(count, 0);
    grid_.for_each([&](uint32_t, const VoxelKey&, const Candidate& c) { keep_[c.index] = 1; });
    kept.clear();
    kept.reserve(grid_.size());
    for (std::size_t i = 0; i < count; ++i)
      if (keep_[i]) kept.push_back(static_cast<uint32_t>(i));
  }

 private:
  struct Candidate {
    uint32_t index = 0;     // input point
    float distance_sq = 0;  // its squared distance to the voxel centre, in leaf units
  };
  VoxelGrid<Candidate> grid_;
  std::vector<uint8_t> keep_;
};

}  // namespace thermolio::geometry
