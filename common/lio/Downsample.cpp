#include "common/lio/Downsample.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace thermolio::lio {
namespace {

constexpr float kMaxVoxelCoordinate = 1073741824.0f;  // 2^30: keeps floor() inside int32

struct Cell {
  int32_t x = 0, y = 0, z = 0;
  uint32_t index = kNone;   // chosen input point
  float distance_sq = 0;    // its squared distance to the cell centre, in leaf units
  static constexpr uint32_t kNone = 0xFFFFFFFFu;
};

uint64_t cell_hash(int32_t x, int32_t y, int32_t z) {
  const uint64_t h = (static_cast<uint64_t>(static_cast<uint32_t>(x)) * 73856093ULL) ^
                     (static_cast<uint64_t>(static_cast<uint32_t>(y)) * 19349669ULL) ^
                     (static_cast<uint64_t>(static_cast<uint32_t>(z)) * 83492791ULL);
  return h * 0x9E3779B97F4A7C15ULL;
}

}  // namespace

void voxel_downsample(const std::vector<LidarPoint>& in, float leaf_m, std::vector<LidarPoint>& out) {
  if (&in == &out) throw std::invalid_argument("voxel_downsample: in and out are the same vector");
  if (!std::isfinite(leaf_m)) {
    std::ostringstream s;
    s << "voxel_downsample: leaf_m = " << leaf_m << " is not finite";
    throw std::invalid_argument(s.str());
  }
  out.clear();
  if (leaf_m <= 0) {
    out = in;
    return;
  }
  // A private open-addressing table sized for the scan (load <= 1/2), reused across calls of this thread.
  thread_local std::vector<Cell> table;
  thread_local std::vector<uint32_t> chosen;
  std::size_t size = 1024;
  while (size < 2 * in.size()) size *= 2;
  table.assign(size, Cell{});
  const uint64_t mask = size - 1;
  int shift = 64;
  for (std::size_t s = size; s > 1; s >>= 1) --shift;

  const float inv_leaf = 1.0f / leaf_m;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector3f s = in[i].position_m * inv_leaf;
    if (!(std::abs(s.x()) < kMaxVoxelCoordinate && std::abs(s.y()) < kMaxVoxelCoordinate &&
          std::abs(s.z()) < kMaxVoxelCoordinate))
      continue;  // not finite or absurdly far: no voxel for it
    const float fx = std::floor(s.x()), fy = std::floor(s.y()), fz = std::floor(s.z());
    const auto x = static_cast<int32_t>(fx), y = static_cast<int32_t>(fy), z = static_cast<int32_t>(fz);
    const float d = (s - Eigen::Vector3f(fx + 0.5f, fy + 0.5f, fz + 0.5f)).squaredNorm();
    uint64_t h = cell_hash(x, y, z) >> shift;
    while (true) {
      Cell& c = table[h];
      if (c.index == Cell::kNone) {
        c = Cell{x, y, z, static_cast<uint32_t>(i), d};
        break;
      }
      if (c.x == x && c.y == y && c.z == z) {
        if (d < c.distance_sq) {
          c.index = static_cast<uint32_t>(i);
          c.distance_sq = d;
        }
        break;
      }
      h = (h + 1) & mask;
    }
  }
  chosen.clear();
  for (const Cell& c : table)
    if (c.index != Cell::kNone) chosen.push_back(c.index);
  std::sort(chosen.begin(), chosen.end());  // back to input (time) order
  out.reserve(chosen.size());
  for (uint32_t i : chosen) out.push_back(in[i]);
}

}  // namespace thermolio::lio
