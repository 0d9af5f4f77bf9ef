#include "common/lio/VoxelMap.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace thermolio::lio {
namespace {

// Voxel coordinates are kept well inside int32 so that neighbour offsets (+-1) never overflow; points
// beyond (|p| > 2^30 voxels: 500 000 km at 0.5 m) are not mapped.
constexpr float kMaxVoxelCoordinate = 1073741824.0f;  // 2^30

std::vector<std::array<int32_t, 3>> neighbour_offsets(int neighbourhood) {
  // Own voxel first, then faces, edges, corners: a query that stops early (a full top-k of close points)
  // would have looked at the most likely cells; ordering does not change the result.
  std::vector<std::array<int32_t, 3>> faces, edges, corners;
  for (int32_t dx = -1; dx <= 1; ++dx)
    for (int32_t dy = -1; dy <= 1; ++dy)
      for (int32_t dz = -1; dz <= 1; ++dz) {
        const int nonzero = (dx != 0) + (dy != 0) + (dz != 0);
        if (nonzero == 1) faces.push_back({dx, dy, dz});
        if (nonzero == 2) edges.push_back({dx, dy, dz});
        if (nonzero == 3) corners.push_back({dx, dy, dz});
      }
  std::vector<std::array<int32_t, 3>> out{{0, 0, 0}};
  if (neighbourhood >= 7) out.insert(out.end(), faces.begin(), faces.end());
  if (neighbourhood >= 19) out.insert(out.end(), edges.begin(), edges.end());
  if (neighbourhood >= 27) out.insert(out.end(), corners.begin(), corners.end());
  return out;
}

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
  if (window_radius_m <= voxel_size_m)
    refuse(where, "window_radius_m", window_radius_m, "must be larger than voxel_size_m");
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
  offsets_ = neighbour_offsets(config_.search_neighbourhood);
  clear();
}

void VoxelMap::clear() {
  table_.assign(1024, Entry{});
  table_.shrink_to_fit();
  table_mask_ = table_.size() - 1;
  table_shift_ = 64 - 10;
  voxels_.clear();
  voxels_.shrink_to_fit();
  blocks_.clear();
  blocks_.shrink_to_fit();
  free_slots_.clear();
  free_slots_.shrink_to_fit();
  point_count_ = 0;
  voxel_count_ = 0;
  has_centre_ = false;
}

std::size_t VoxelMap::memory_bytes() const {
  return table_.capacity() * sizeof(Entry) + voxels_.capacity() * sizeof(Voxel) +
         blocks_.capacity() * sizeof(float) + free_slots_.capacity() * sizeof(uint32_t);
}

void VoxelMap::copy_points(std::vector<Eigen::Vector3f>& out) const {
  out.clear();
  out.reserve(point_count_);
  for (uint32_t slot = 0; slot < voxels_.size(); ++slot) {
    if (!voxels_[slot].alive) continue;
    const float* b = block(slot);
    const uint32_t count = block_count(b);
    for (uint32_t n = 0; n < count; ++n) out.emplace_back(b[1 + 3 * n], b[2 + 3 * n], b[3 + 3 * n]);
  }
}

std::array<int32_t, 3> VoxelMap::voxel_of(const Eigen::Vector3f& p) const {
  return {static_cast<int32_t>(std::floor(p.x() * inv_voxel_size_)),
          static_cast<int32_t>(std::floor(p.y() * inv_voxel_size_)),
          static_cast<int32_t>(std::floor(p.z() * inv_voxel_size_))};
}

Eigen::Vector3d VoxelMap::voxel_centre(const std::array<int32_t, 3>& key) const {
  const double size = config_.voxel_size_m;
  return {(key[0] + 0.5) * size, (key[1] + 0.5) * size, (key[2] + 0.5) * size};
}

inline uint32_t VoxelMap::block_count(const float* b) {
  uint32_t count;
  std::memcpy(&count, b, sizeof count);
  return count;
}

inline void VoxelMap::set_block_count(float* b, uint32_t count) { std::memcpy(b, &count, sizeof count); }

inline uint64_t VoxelMap::hash(int32_t x, int32_t y, int32_t z) {
  // The classic spatial hash primes (Teschner et al. 2003), then a Fibonacci multiply so that the table
  // index (the top bits) depends on every input bit.
  const uint64_t h = (static_cast<uint64_t>(static_cast<uint32_t>(x)) * 73856093ULL) ^
                     (static_cast<uint64_t>(static_cast<uint32_t>(y)) * 19349669ULL) ^
                     (static_cast<uint64_t>(static_cast<uint32_t>(z)) * 83492791ULL);
  return h * 0x9E3779B97F4A7C15ULL;
}

uint32_t VoxelMap::find_slot(int32_t x, int32_t y, int32_t z) const {
  return probe(hash(x, y, z) >> table_shift_, x, y, z);
}

inline uint32_t VoxelMap::probe(uint64_t i, int32_t x, int32_t y, int32_t z) const {
  while (true) {
    const Entry& e = table_[i];
    if (e.slot == kEmpty) return kEmpty;
    if (e.x == x && e.y == y && e.z == z) return e.slot;
    i = (i + 1) & table_mask_;
  }
}

void VoxelMap::grow_table() {
  std::vector<Entry> old;
  old.swap(table_);
  table_.assign(old.size() * 2, Entry{});
  table_mask_ = table_.size() - 1;
  table_shift_ -= 1;
  for (const Entry& e : old) {
    if (e.slot == kEmpty) continue;
    uint64_t i = hash(e.x, e.y, e.z) >> table_shift_;
    while (table_[i].slot != kEmpty) i = (i + 1) & table_mask_;
    table_[i] = e;
  }
}

uint32_t VoxelMap::find_or_add_slot(int32_t x, int32_t y, int32_t z) {
  if ((voxel_count_ + 1) * 2 > table_.size()) grow_table();
  uint64_t i = hash(x, y, z) >> table_shift_;
  while (true) {
    Entry& e = table_[i];
    if (e.slot == kEmpty) break;
    if (e.x == x && e.y == y && e.z == z) return e.slot;
    i = (i + 1) & table_mask_;
  }
  uint32_t slot;
  if (!free_slots_.empty()) {
    slot = free_slots_.back();
    free_slots_.pop_back();
  } else {
    slot = static_cast<uint32_t>(voxels_.size());
    voxels_.emplace_back();
    blocks_.resize(voxels_.size() * block_floats_);
  }
  voxels_[slot] = Voxel{x, y, z, true};
  set_block_count(block(slot), 0);
  table_[i] = Entry{x, y, z, slot};
  ++voxel_count_;
  return slot;
}

void VoxelMap::erase_entry(std::size_t index) {
  // Backward-shift deletion: keeps every remaining key reachable from its home without tombstones, so
  // lookups never slow down after many recentres.
  std::size_t hole = index;
  table_[hole].slot = kEmpty;
  std::size_t j = hole;
  while (true) {
    j = (j + 1) & table_mask_;
    const Entry e = table_[j];
    if (e.slot == kEmpty) return;
    const std::size_t home = hash(e.x, e.y, e.z) >> table_shift_;
    // e stays if its home lies cyclically in (hole, j]; otherwise it moves into the hole.
    if (((j - home) & table_mask_) < ((j - hole) & table_mask_)) continue;
    table_[hole] = e;
    table_[j].slot = kEmpty;
    hole = j;
  }
}

void VoxelMap::drop_voxel(uint32_t slot) {
  Voxel& v = voxels_[slot];
  uint64_t i = hash(v.x, v.y, v.z) >> table_shift_;
  while (!(table_[i].slot == slot)) i = (i + 1) & table_mask_;
  erase_entry(i);
  point_count_ -= block_count(block(slot));
  set_block_count(block(slot), 0);
  --voxel_count_;
  v.alive = false;
  free_slots_.push_back(slot);
}

void VoxelMap::insert(std::span<const Eigen::Vector3f> world_points) {
  const double window_sq = config_.window_radius_m * config_.window_radius_m;
  auto mappable = [](const Eigen::Vector3f& s) {  // s = p / voxel size; false for NaN too
    return std::abs(s.x()) < kMaxVoxelCoordinate && std::abs(s.y()) < kMaxVoxelCoordinate &&
           std::abs(s.z()) < kMaxVoxelCoordinate;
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
        const auto k = voxel_of(world_points[i + kTableAhead]);
        __builtin_prefetch(&table_[hash(k[0], k[1], k[2]) >> table_shift_]);
      }
    }
    if (i + kBlockAhead < n) {
      const Eigen::Vector3f s = world_points[i + kBlockAhead] * inv_voxel_size_;
      if (mappable(s)) {
        const auto k = voxel_of(world_points[i + kBlockAhead]);
        const uint32_t slot = find_slot(k[0], k[1], k[2]);
        if (slot != kEmpty) __builtin_prefetch(block(slot));
      }
    }
    const Eigen::Vector3f& p = world_points[i];
    if (!mappable(p * inv_voxel_size_)) continue;  // not finite, or beyond the coordinate range
    const auto key = voxel_of(p);
    // The window test is on the voxel's centre, as in recentre(), so a point is never added only to be
    // dropped by the next sweep.
    if (has_centre_ && (voxel_centre(key) - centre_m_).squaredNorm() > window_sq) continue;
    const uint32_t slot = find_or_add_slot(key[0], key[1], key[2]);
    float* b = block(slot);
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
  if (std::abs(s.x()) >= kMaxVoxelCoordinate || std::abs(s.y()) >= kMaxVoxelCoordinate ||
      std::abs(s.z()) >= kMaxVoxelCoordinate)
    return 0;
  const auto key = voxel_of(q);
  const float max_sq = max_distance_m * max_distance_m;

  // Resolve every cell first and prefetch its block: the blocks' cache misses then overlap.
  // Table entries first (27 independent loads), then the blocks.
  std::array<uint64_t, 27> home;
  for (std::size_t c = 0; c < offsets_.size(); ++c) {
    const auto& o = offsets_[c];
    home[c] = hash(key[0] + o[0], key[1] + o[1], key[2] + o[2]) >> table_shift_;
    __builtin_prefetch(&table_[home[c]]);
  }
  std::array<const float*, 27> cells;
  std::size_t cell_count = 0;
  for (std::size_t c = 0; c < offsets_.size(); ++c) {
    const auto& o = offsets_[c];
    const uint32_t slot = probe(home[c], key[0] + o[0], key[1] + o[1], key[2] + o[2]);
    if (slot == kEmpty) continue;
    const float* b = block(slot);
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
  for (uint32_t slot = 0; slot < voxels_.size(); ++slot) {
    const Voxel& v = voxels_[slot];
    if (!v.alive) continue;
    if ((voxel_centre({v.x, v.y, v.z}) - rig_position_m).squaredNorm() > window_sq) drop_voxel(slot);
  }
}

}  // namespace thermolio::lio
