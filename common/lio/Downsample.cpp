#include "common/lio/Downsample.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

// Why not PCL (the brief asks for PCL where it fits): measured by tests/bench/lio/bench_voxel_map on this
// (shared, loaded) host, one core, CPU time, a 24 000-point Avia-like scan, PCL with the copies in and out:
//   leaf 0.5 m: this hash 0.29-0.46 ms, pcl::VoxelGrid 0.50-0.71 ms, pcl::UniformSampling 1.17 ms
//   leaf 0.2 m: this hash 0.33-0.64 ms, pcl::VoxelGrid 0.81-1.08 ms, pcl::UniformSampling 1.57 ms
// PCL fits the 10 ms budget, but VoxelGrid returns centroids, which have no stamp, and deskewing needs each
// point's own time; UniformSampling keeps a real point (the nearest the centre, as here) but returns no index
// to find its stamp by, and is 3-4x slower. So a real point per voxel from our own hash.
namespace thermolio::lio {
namespace {

constexpr float kMaxVoxelCoordinate = 1073741824.0f;  // 2^30: keeps floor() inside int32

struct Cell {
  int32_t x = 0, y = 0, z = 0;
  uint32_t generation = 0;  // the call that wrote it; any other generation reads as empty
  uint32_t index = 0;       // chosen input point
  float distance_sq = 0;    // its squared distance to the cell centre, in leaf units
};

// Scratch reused across calls of a thread: no allocation and no clearing per scan (the generation tag
// empties the table in O(1)).
struct Scratch {
  std::vector<Cell> table;
  uint32_t generation = 0;
  std::vector<uint32_t> chosen;
  std::vector<uint8_t> keep;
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
  thread_local Scratch scratch;
  std::size_t size = 1024;
  while (size < 2 * in.size()) size *= 2;
  if (scratch.table.size() < size || ++scratch.generation == 0) {
    scratch.table.assign(std::max(size, scratch.table.size()), Cell{});
    scratch.generation = 1;
  }
  size = scratch.table.size();
  Cell* table = scratch.table.data();
  const uint32_t generation = scratch.generation;
  const uint64_t mask = size - 1;
  int shift = 64;
  for (std::size_t s = size; s > 1; s >>= 1) --shift;
  std::vector<uint32_t>& chosen = scratch.chosen;  // table index of each voxel, in order of creation
  chosen.clear();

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
      if (c.generation != generation) {
        c = Cell{x, y, z, generation, static_cast<uint32_t>(i), d};
        chosen.push_back(static_cast<uint32_t>(h));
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
  // Back to input (time) order without a sort: mark the chosen points, then walk the input.
  std::vector<uint8_t>& keep = scratch.keep;
  keep.assign(in.size(), 0);
  for (uint32_t c : chosen) keep[table[c].index] = 1;
  out.reserve(chosen.size());
  for (std::size_t i = 0; i < in.size(); ++i)
    if (keep[i]) out.push_back(in[i]);
}

}  // namespace thermolio::lio
