#include "common/lio/VoxelMap.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "common/geometry/VoxelNeighbours.hpp"

namespace thermolio::lio {
namespace {

using geometry::kMaxVoxelCoordinate;
using geometry::VoxelKey;

bool finite(const Eigen::Vector3f& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

}  // namespace

void VoxelMapConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  using config::refuse;
  if (min_point_spacing_m > voxel_size_m) {
    refuse(where, "min_point_spacing_m", min_point_spacing_m, "must be at most voxel_size_m");
  }
  if (window_radius_m <= voxel_size_m) {
    refuse(where, "window_radius_m", window_radius_m, "must be larger than voxel_size_m");
  }
  if (recentre_min_travel_m >= window_radius_m) {
    refuse(where, "recentre_min_travel_m", recentre_min_travel_m, "must be less than window_radius_m");
  }
}

VoxelMap::VoxelMap(VoxelMapConfig config) : config_(config) {
  config_.validate("VoxelMapConfig");
  inv_voxel_size_ = static_cast<float>(1.0 / config_.voxel_size_m);
  min_spacing_sq_ = static_cast<float>(config_.min_point_spacing_m * config_.min_point_spacing_m);
  capacity_ = static_cast<std::size_t>(config_.max_points_per_voxel);
  block_floats_ = (1 + 3 * capacity_ + 3) / 4 * 4;
  offsets_ = geometry::neighbour_offsets(config_.search_neighbourhood);
  clear();
}

void VoxelMap::clear() {
  grid_.release();
  blocks_.clear();
  blocks_.shrink_to_fit();
  point_count_ = 0;
  has_centre_ = false;
}

std::size_t VoxelMap::memory_bytes() const {
  return grid_.memory_bytes() + blocks_.capacity() * sizeof(float);
}

void VoxelMap::copy_points(std::vector<Eigen::Vector3f>& out) const {
  out.clear();
  out.reserve(point_count_);
  grid_.for_each([&](uint32_t index, const VoxelKey&, const geometry::NoContents&) {
    const float* b = block(index);
    const uint32_t count = block_count(b);
    for (uint32_t n = 0; n < count; ++n) out.emplace_back(b[1 + 3 * n], b[2 + 3 * n], b[3 + 3 * n]);
  });
}

std::array<int32_t, 3> VoxelMap::voxel_of(const Eigen::Vector3f& p) const {
  const VoxelKey k = geometry::voxel_key_of_scaled(Eigen::Vector3f(p * inv_voxel_size_));
  return {k.x, k.y, k.z};
}

inline uint32_t VoxelMap::block_count(const float* b) {
  uint32_t count;
  std::memcpy(&count, b, sizeof count);
  return count;
}

inline void VoxelMap::set_block_count(float* b, uint32_t count) { std::memcpy(b, &count, sizeof count); }

void VoxelMap::drop_voxel(uint32_t index) {
  point_count_ -= block_count(block(index));
  set_block_count(block(index), 0);
  grid_.erase(index);
}

void VoxelMap::insert(std::span<const Eigen::Vector3f> world_points) {
  const double window_sq = config_.window_radius_m * config_.window_radius_m;
  // s = p / voxel size; false for NaN too
  auto mappable = [](const Eigen::Vector3f& s) { return geometry::has_voxel_key(s); };
  auto key_of = [&](const Eigen::Vector3f& p) {
    return geometry::voxel_key_of_scaled(Eigen::Vector3f(p * inv_voxel_size_));
  };
  // A two-stage software pipeline, as in search(): the table entry of the point kTableAhead ahead is
  // prefetched, and the block of the one kBlockAhead ahead (its entry by then cached). The insert itself
  // then rarely waits on memory: ~2x faster into a large map. Prefetches are hints; a voxel created in the
  // meantime, or a table that grew, only costs a miss.
  constexpr std::size_t kTableAhead = 8, kBlockAhead = 4;
  const std::size_t n = world_points.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kTableAhead < n) {
      const Eigen::Vector3f s = world_points[i + kTableAhead] * inv_voxel_size_;
      if (mappable(s)) {
        grid_.prefetch_home(grid_.home(key_of(world_points[i + kTableAhead])));
      }
    }
    if (i + kBlockAhead < n) {
      const Eigen::Vector3f s = world_points[i + kBlockAhead] * inv_voxel_size_;
      if (mappable(s)) {
        const uint32_t index = grid_.find(key_of(world_points[i + kBlockAhead]));
        if (index != Grid::kNone) __builtin_prefetch(block(index));
      }
    }
    const Eigen::Vector3f& p = world_points[i];
    if (!mappable(p * inv_voxel_size_)) continue;  // not finite, or beyond the coordinate range
    const VoxelKey key = key_of(p);
    // The window test is on the voxel's centre, as in recentre(), so a point is never added only to be
    // dropped by the next sweep.
    if (has_centre_ &&
        (geometry::voxel_centre(key, config_.voxel_size_m) - centre_m_).squaredNorm() > window_sq)
      continue;
    const auto [index, created] = grid_.insert(key);
    if (created) {
      if (blocks_.size() < grid_.index_bound() * block_floats_)
        blocks_.resize(grid_.index_bound() * block_floats_);
      set_block_count(block(index), 0);
    }
    float* b = block(index);
    const uint32_t count = block_count(b);
    if (count >= capacity_) continue;
    bool too_close = false;
    for (uint32_t m = 0; m < count; ++m) {
      const float dx = b[1 + 3 * m] - p.x(), dy = b[2 + 3 * m] - p.y(), dz = b[3 + 3 * m] - p.z();
      if (dx * dx + dy * dy + dz * dz < min_spacing_sq_) {
        too_close = true;
        break;
      }
    }
    if (too_close) continue;
    b[1 + 3 * count] = p.x();
    b[2 + 3 * count] = p.y();
    b[3 + 3 * count] = p.z();
    set_block_count(b, count + 1);
    ++point_count_;
  }
}

template <typename Emit>
std::size_t VoxelMap::search(const Eigen::Vector3f& q, std::size_t k, float max_distance_m, Emit emit) const {
  if (k > kMaxNeighbours) {
    std::ostringstream s;
    s << "VoxelMap::nearest: k = " << k << " exceeds the largest supported " << kMaxNeighbours;
    throw std::invalid_argument(s.str());
  }
  if (k == 0 || !finite(q) || !(max_distance_m >= 0)) return 0;
  const Eigen::Vector3f s = q * inv_voxel_size_;
  if (!geometry::has_voxel_key(s)) return 0;
  const VoxelKey key = geometry::voxel_key_of_scaled(s);
  const float max_sq = max_distance_m * max_distance_m;

  // Resolve every cell first and prefetch its block: the blocks' cache misses then overlap.
  // Table entries first (27 independent loads), then the blocks.
  std::array<std::size_t, 27> home;
  for (std::size_t c = 0; c < offsets_.size(); ++c) {
    home[c] = grid_.home(key + offsets_[c]);
    grid_.prefetch_home(home[c]);
  }
  std::array<const float*, 27> cells;
  std::size_t cell_count = 0;
  for (std::size_t c = 0; c < offsets_.size(); ++c) {
    const uint32_t index = grid_.find_from(home[c], key + offsets_[c]);
    if (index == Grid::kNone) continue;
    const float* b = block(index);
    __builtin_prefetch(b);
    __builtin_prefetch(b + 16);
    cells[cell_count++] = b;
  }

  // The current best k, sorted by distance: an insertion sort into a fixed array (k is small).
  std::array<float, kMaxNeighbours> best_d;
  std::array<const float*, kMaxNeighbours> best_p;
  std::size_t found = 0;
  float bound = max_sq;  // a candidate must be <= bound; once full, the k-th distance
  const float qx = q.x(), qy = q.y(), qz = q.z();
  for (std::size_t c = 0; c < cell_count; ++c) {
    const float* b = cells[c];
    const uint32_t count = block_count(b);
    for (uint32_t n = 0; n < count; ++n) {
      const float* p = b + 1 + 3 * n;
      const float dx = p[0] - qx, dy = p[1] - qy, dz = p[2] - qz;
      const float d = dx * dx + dy * dy + dz * dz;
      if (d > bound || (found == k && d >= best_d[k - 1])) continue;
      std::size_t pos = found < k ? found++ : k - 1;
      while (pos > 0 && best_d[pos - 1] > d) {
        best_d[pos] = best_d[pos - 1];
        best_p[pos] = best_p[pos - 1];
        --pos;
      }
      best_d[pos] = d;
      best_p[pos] = p;
      if (found == k) bound = best_d[k - 1];
    }
  }
  for (std::size_t i = 0; i < found; ++i)
    emit(Eigen::Vector3f(best_p[i][0], best_p[i][1], best_p[i][2]), best_d[i]);
  return found;
}

std::size_t VoxelMap::nearest(const Eigen::Vector3f& q, std::size_t k, float max_distance_m,
                              std::vector<Eigen::Vector3f>& out) const {
  out.clear();
  return search(q, k, max_distance_m, [&](const Eigen::Vector3f& p, float) { out.push_back(p); });
}

std::size_t VoxelMap::nearest(const Eigen::Vector3f& q, std::size_t k, float max_distance_m,
                              std::vector<Eigen::Vector3f>& out, std::vector<float>& distance_sq_m2) const {
  out.clear();
  distance_sq_m2.clear();
  return search(q, k, max_distance_m, [&](const Eigen::Vector3f& p, float d) {
    out.push_back(p);
    distance_sq_m2.push_back(d);
  });
}

void VoxelMap::recentre(const Eigen::Vector3d& rig_position_m) {
  if (!rig_position_m.allFinite()) {
    std::ostringstream s;
    s << "VoxelMap::recentre: rig position (" << rig_position_m.transpose() << ") is not finite";
    throw std::invalid_argument(s.str());
  }
  centre_m_ = rig_position_m;
  const bool first = !has_centre_;
  has_centre_ = true;
  if (!first && (rig_position_m - last_sweep_m_).norm() < config_.recentre_min_travel_m) return;
  last_sweep_m_ = rig_position_m;
  const double window_sq = config_.window_radius_m * config_.window_radius_m;
  // Erasing during the walk is safe: it only empties table entries and frees the index walked past.
  for (uint32_t index = 0; index < grid_.index_bound(); ++index) {
    if (!grid_.alive(index)) continue;
    if ((geometry::voxel_centre(grid_.key(index), config_.voxel_size_m) - rig_position_m).squaredNorm() >
        window_sq)
      drop_voxel(index);
  }
}

}  // namespace thermolio::lio
