#include "common/fusion/ThermalVoxelMap.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "common/geometry/VoxelHash.hpp"

namespace thermolio::fusion {
namespace {

// Linear probing stays short (expected ~1.8 probes per hit) below this load.
constexpr std::size_t kMaxLoadNumerator = 3;
constexpr std::size_t kMaxLoadDenominator = 5;
constexpr std::size_t kInitialTableSize = 16;
constexpr double kAbsoluteZeroC = -273.15;

// Cells per axis of a tile: the last cell is partial when the tile is not a whole multiple of the voxel
// (a tiny relative slack absorbs 4 / 0.02 = 199.99999...).
uint64_t cells_across(double tile_m, double voxel_m) {
  return static_cast<uint64_t>(std::ceil(tile_m / voxel_m - 1e-9));
}

uint64_t cell_index(double offset_m, double voxel_m, uint64_t cells) {
  const double c = std::floor(offset_m / voxel_m);
  if (c <= 0.0) return 0;  // rounding of the tile origin can put a point a hair below it
  return std::min(static_cast<uint64_t>(c), cells - 1);
}

std::size_t slot_of(uint64_t key, std::size_t table_size) {
  // Fibonacci hashing: consecutive cell keys (neighbouring voxels) spread over the table.
  return static_cast<std::size_t>(geometry::fibonacci_mix(key) >> (64 - std::countr_zero(table_size)));
}

geometry::VoxelKey voxel_key(const TileKey& k) { return {k.ix, k.iy, k.iz}; }

}  // namespace

ThermalVoxelMap::ThermalVoxelMap(const FusionConfig& config, std::string session_id) : config_(config) {
  config_.validate();
  cells_coarse_ = cells_across(config_.tile_size_m, config_.voxel_size_m);
  cells_fine_ = cells_across(config_.tile_size_m, config_.stationary_voxel_size_m);
  // validate() bounds cells per axis by 2^20, so n^3 < 2^60 fits below the level bit.
  max_voxels_ = std::min<std::size_t>(config_.max_voxels, kEmptySlot - 1);
  sessions_.push_back(std::move(session_id));
}

uint32_t ThermalVoxelMap::begin_session(std::string session_id) {
  if (sessions_.size() >= std::numeric_limits<uint32_t>::max()) {
    throw std::length_error("ThermalVoxelMap: session table full");
  }
  sessions_.push_back(std::move(session_id));
  current_session_ = static_cast<uint32_t>(sessions_.size() - 1);
  return current_session_;
}

TileKey ThermalVoxelMap::tile_of(const Eigen::Vector3f& p) const {
  const double t = config_.tile_size_m;
  return {static_cast<int32_t>(std::floor(p.x() / t)), static_cast<int32_t>(std::floor(p.y() / t)),
          static_cast<int32_t>(std::floor(p.z() / t))};
}

Eigen::Vector3d ThermalVoxelMap::tile_origin(const TileKey& key) const {
  const double t = config_.tile_size_m;
  return {key.ix * t, key.iy * t, key.iz * t};
}

const ThermalVoxelMap::Tile* ThermalVoxelMap::find_tile(const TileKey& key) const {
  const uint32_t index = tiles_.find(voxel_key(key));
  return index == geometry::VoxelGrid<Tile>::kNone ? nullptr : &tiles_[index];
}

uint32_t ThermalVoxelMap::tile_for(const TileKey& key) {
  if (last_tile_ != kEmptySlot && tiles_[last_tile_].key == key) return last_tile_;
  const auto [index, inserted] = tiles_.insert(voxel_key(key));
  if (inserted) tiles_[index].key = key;
  last_tile_ = index;
  return index;
}

std::pair<uint32_t, std::size_t> ThermalVoxelMap::find_slot(const Tile& tile, uint64_t key) const {
  const std::size_t mask = tile.table.size() - 1;
  for (std::size_t s = slot_of(key, tile.table.size());; s = (s + 1) & mask) {
    const uint32_t index = tile.table[s];
    if (index == kEmptySlot) return {kEmptySlot, s};
    if (voxel(index).key == key) return {index, s};
  }
}

void ThermalVoxelMap::grow_table(Tile& tile) {
  std::vector<uint32_t> old = std::move(tile.table);
  tile.table.assign(old.empty() ? kInitialTableSize : old.size() * 2, kEmptySlot);
  for (const uint32_t index : old) {
    if (index == kEmptySlot) continue;
    tile.table[find_slot(tile, voxel(index).key).second] = index;
  }
}

uint32_t ThermalVoxelMap::allocate_voxel() {
  if (voxel_count_ == blocks_.size() * kBlockVoxels) {
    blocks_.push_back(std::make_unique<StoredVoxel[]>(kBlockVoxels));
  }
  return static_cast<uint32_t>(voxel_count_++);
}

void ThermalVoxelMap::mark_changed(uint32_t tile_index) {
  Tile& tile = tiles_[tile_index];
  if (tile.changed) return;
  tile.changed = true;
  changed_.push_back(tile_index);
}

bool ThermalVoxelMap::add(const Eigen::Vector3f& position_m, float temperature_c, float weight,
                          int64_t stamp_ns, bool fine) {
  if (!position_m.allFinite() || position_m.cwiseAbs().maxCoeff() > kMaxCoordinateM ||
      !std::isfinite(temperature_c) || temperature_c < kAbsoluteZeroC || !std::isfinite(weight) ||
      !(weight > 0.0f)) {
    ++invalid_;
    return false;
  }
  const TileKey tk = tile_of(position_m);
  const Eigen::Vector3d offset = position_m.cast<double>() - tile_origin(tk);
  const double voxel_m = fine ? config_.stationary_voxel_size_m : config_.voxel_size_m;
  const uint64_t n = fine ? cells_fine_ : cells_coarse_;
  const uint64_t key = (fine ? kFineBit : 0) |
                       ((cell_index(offset.x(), voxel_m, n) * n + cell_index(offset.y(), voxel_m, n)) * n +
                        cell_index(offset.z(), voxel_m, n));
  // Refuse before creating the tile, so a refused observation leaves no trace but the count.
  Tile* tile = nullptr;
  if (last_tile_ != kEmptySlot && tiles_[last_tile_].key == tk) {
    tile = &tiles_[last_tile_];
  } else if (const uint32_t found = tiles_.find(voxel_key(tk)); found != geometry::VoxelGrid<Tile>::kNone) {
    last_tile_ = found;
    tile = &tiles_[found];
  }
  uint32_t index = kEmptySlot;
  std::size_t slot = 0;
  // Neighbouring points of a scan line often share a voxel: the previous hit is checked first.
  if (tile != nullptr && last_voxel_ != kEmptySlot && last_voxel_tile_ == last_tile_ &&
      voxel(last_voxel_).key == key) {
    index = last_voxel_;
  } else if (tile != nullptr && !tile->table.empty()) {
    std::tie(index, slot) = find_slot(*tile, key);
  }
  if (index == kEmptySlot) {
    if (voxel_count_ >= max_voxels_) {
      ++refused_;
      return false;
    }
    if (tile == nullptr) tile = &tiles_[tile_for(tk)];
    if ((tile->count + 1) * kMaxLoadDenominator > tile->table.size() * kMaxLoadNumerator) {
      grow_table(*tile);
      slot = find_slot(*tile, key).second;
    }
    index = allocate_voxel();
    tile->table[slot] = index;
    ++tile->count;
    StoredVoxel& v = voxel(index);
    v = StoredVoxel{};
    v.key = key;
    v.offset_m = offset.cast<float>();
    v.weight_sum = weight;
    v.mean_c = temperature_c;
    v.m2 = 0.0f;
    v.min_c = v.max_c = temperature_c;
    v.observations = 1;
    v.session_index = current_session_;
    v.first_ns = v.last_ns = stamp_ns;
  } else {
    StoredVoxel& v = voxel(index);
    // Running mean of the positions (unweighted: geometry does not depend on the thermal weight).
    const uint32_t count =
        v.observations == std::numeric_limits<uint32_t>::max() ? v.observations : v.observations + 1;
    v.offset_m += (offset.cast<float>() - v.offset_m) / static_cast<float>(count);
    // West (1979), weighted: W' = W + w, mean' = mean + (w / W') (x - mean), S' = S + w (x - mean)(x -
    // mean').
    const double w_old = v.weight_sum;
    const double w_new = w_old + weight;
    const double x = temperature_c;
    const double delta = x - v.mean_c;
    const double mean = v.mean_c + delta * (weight / w_new);
    v.m2 = static_cast<float>(v.m2 + weight * delta * (x - mean));
    v.mean_c = static_cast<float>(mean);
    v.weight_sum = static_cast<float>(w_new);
    v.min_c = std::min(v.min_c, temperature_c);
    v.max_c = std::max(v.max_c, temperature_c);
    v.observations = count;
    v.session_index = current_session_;
    v.first_ns = std::min(v.first_ns, stamp_ns);
    v.last_ns = std::max(v.last_ns, stamp_ns);
  }
  last_voxel_ = index;
  last_voxel_tile_ = last_tile_;
  tile->stamp_ns = std::max(tile->stamp_ns, stamp_ns);
  mark_changed(last_tile_);
  return true;
}

std::size_t ThermalVoxelMap::tile_count() const {
  std::size_t count = 0;
  tiles_.for_each([&](uint32_t, const geometry::VoxelKey&, const Tile& t) { count += t.count > 0 ? 1 : 0; });
  return count;
}

std::size_t ThermalVoxelMap::memory_bytes() const {
  std::size_t bytes = sizeof(*this) + blocks_.capacity() * sizeof(blocks_[0]) +
                      blocks_.size() * kBlockVoxels * sizeof(StoredVoxel) + tiles_.memory_bytes() +
                      changed_.capacity() * sizeof(uint32_t);
  tiles_.for_each([&](uint32_t, const geometry::VoxelKey&, const Tile& t) {
    bytes += t.table.capacity() * sizeof(uint32_t);
  });
  for (const std::string& s : sessions_) bytes += sizeof(std::string) + s.capacity();
  return bytes;
}

std::vector<TileKey> ThermalVoxelMap::take_changed_tiles() {
  std::vector<TileKey> out;
  out.reserve(changed_.size());
  for (const uint32_t i : changed_) {
    Tile& t = tiles_[i];
    t.changed = false;
    ++t.revision;
    out.push_back(t.key);
  }
  changed_.clear();
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<TileKey> ThermalVoxelMap::tiles() const {
  std::vector<TileKey> out;
  out.reserve(tiles_.size());
  tiles_.for_each([&](uint32_t, const geometry::VoxelKey&, const Tile& t) { out.push_back(t.key); });
  std::sort(out.begin(), out.end());
  return out;
}

VoxelRecord ThermalVoxelMap::record_of(const Tile& tile, const StoredVoxel& v) const {
  VoxelRecord r;
  r.position_m = (tile_origin(tile.key) + v.offset_m.cast<double>()).cast<float>();
  r.temperature_c = v.mean_c;
  r.temperature_std_c =
      v.weight_sum > 0.0f ? static_cast<float>(std::sqrt(std::max(0.0, double(v.m2) / v.weight_sum))) : 0.0f;
  r.temperature_min_c = v.min_c;
  r.temperature_max_c = v.max_c;
  r.weight_sum = v.weight_sum;
  r.observations = v.observations;
  r.first_ns = v.first_ns;
  r.last_ns = v.last_ns;
  r.session_index = v.session_index;
  r.voxel_size_m =
      static_cast<float>((v.key & kFineBit) != 0 ? config_.stationary_voxel_size_m : config_.voxel_size_m);
  return r;
}

std::vector<VoxelRecord> ThermalVoxelMap::tile_voxels(const TileKey& key) const {
  std::vector<VoxelRecord> out;
  const Tile* t = find_tile(key);
  if (t == nullptr) return out;
  out.reserve(t->count);
  for (const uint32_t index : t->table) {
    if (index != kEmptySlot) out.push_back(record_of(*t, voxel(index)));
  }
  return out;
}

std::size_t ThermalVoxelMap::tile_voxel_count(const TileKey& key) const {
  const Tile* t = find_tile(key);
  return t == nullptr ? 0 : t->count;
}

uint64_t ThermalVoxelMap::tile_revision(const TileKey& key) const {
  const Tile* t = find_tile(key);
  return t == nullptr ? 0 : t->revision;
}

int64_t ThermalVoxelMap::tile_stamp_ns(const TileKey& key) const {
  const Tile* t = find_tile(key);
  return t == nullptr ? 0 : t->stamp_ns;
}

void ThermalVoxelMap::for_each_voxel(const std::function<void(const VoxelRecord&)>& visit) const {
  for (const TileKey& key : tiles()) {
    const Tile& t = *find_tile(key);
    for (const uint32_t index : t.table) {
      if (index != kEmptySlot) visit(record_of(t, voxel(index)));
    }
  }
}

std::vector<VoxelRecord> ThermalVoxelMap::all_voxels() const {
  std::vector<VoxelRecord> out;
  out.reserve(voxel_count_);
  for_each_voxel([&](const VoxelRecord& r) { out.push_back(r); });
  return out;
}

void ThermalVoxelMap::clear() {
  last_voxel_ = kEmptySlot;
  blocks_.clear();
  blocks_.shrink_to_fit();
  voxel_count_ = 0;
  tiles_.for_each([&](uint32_t index, const geometry::VoxelKey&, Tile& t) {
    if (t.count == 0) return;
    t.table = {};
    t.count = 0;
    mark_changed(index);
  });
}

void ThermalVoxelMap::visit_stored(
    const std::function<void(const StoredTile&, std::span<const StoredVoxel* const>)>& visit) const {
  std::vector<const StoredVoxel*> voxels;
  for (const TileKey& key : tiles()) {
    const Tile& t = *find_tile(key);
    voxels.clear();
    for (const uint32_t index : t.table) {
      if (index != kEmptySlot) voxels.push_back(&voxel(index));
    }
    std::sort(voxels.begin(), voxels.end(),
              [](const StoredVoxel* a, const StoredVoxel* b) { return a->key < b->key; });
    visit(StoredTile{t.key, t.revision, t.stamp_ns}, voxels);
  }
}

void ThermalVoxelMap::restore_sessions(std::vector<std::string> sessions, uint32_t current_session) {
  if (sessions.empty()) throw std::invalid_argument("session table is empty");
  if (current_session >= sessions.size()) {
    throw std::invalid_argument("current session " + std::to_string(current_session) + " of " +
                                std::to_string(sessions.size()) + " sessions");
  }
  sessions_ = std::move(sessions);
  current_session_ = current_session;
}

void ThermalVoxelMap::restore_counters(uint64_t refused, uint64_t invalid) {
  refused_ = refused;
  invalid_ = invalid;
}

void ThermalVoxelMap::restore_tile(const StoredTile& stored, std::span<const StoredVoxel> voxels) {
  if (find_tile(stored.key) != nullptr) {
    throw std::invalid_argument("tile (" + std::to_string(stored.key.ix) + ", " +
                                std::to_string(stored.key.iy) + ", " + std::to_string(stored.key.iz) +
                                ") appears twice");
  }
  if (voxels.size() > max_voxels_ - voxel_count_) {
    throw std::invalid_argument("more voxels than max_voxels = " + std::to_string(max_voxels_));
  }
  const double tile_m = config_.tile_size_m;
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const StoredVoxel& v = voxels[i];
    const std::string which = "voxel " + std::to_string(i) + " of the tile";
    const bool fine = (v.key & kFineBit) != 0;
    const uint64_t n = fine ? cells_fine_ : cells_coarse_;
    if ((v.key & ~kFineBit) >= n * n * n)
      throw std::invalid_argument(which + ": key beyond the tile's cells");
    const float slack = 1e-3f * static_cast<float>(tile_m);
    const bool offset_ok = v.offset_m.allFinite() && (v.offset_m.array() >= -slack).all() &&
                           (v.offset_m.array() <= static_cast<float>(tile_m) + slack).all();
    if (!offset_ok) throw std::invalid_argument(which + ": position outside its tile");
    if (!(std::isfinite(v.weight_sum) && v.weight_sum > 0.0f && std::isfinite(v.mean_c) &&
          std::isfinite(v.m2) && v.m2 >= 0.0f && std::isfinite(v.min_c) && std::isfinite(v.max_c) &&
          v.min_c <= v.max_c && v.observations >= 1 && v.first_ns <= v.last_ns)) {
      throw std::invalid_argument(which + ": statistics that no observations give");
    }
    if (v.session_index >= sessions_.size()) {
      throw std::invalid_argument(which + ": session " + std::to_string(v.session_index) + " of " +
                                  std::to_string(sessions_.size()));
    }
  }
  // Keys unique, checked before anything changes so a caller that catches keeps a consistent map.
  std::vector<uint64_t> keys(voxels.size());
  for (std::size_t i = 0; i < voxels.size(); ++i) keys[i] = voxels[i].key;
  std::sort(keys.begin(), keys.end());
  if (std::adjacent_find(keys.begin(), keys.end()) != keys.end()) {
    throw std::invalid_argument("two voxels of the tile have the same key");
  }
  const uint32_t tile_index = tile_for(stored.key);
  Tile& tile = tiles_[tile_index];
  tile.revision = stored.revision;
  tile.stamp_ns = stored.stamp_ns;
  std::size_t size = kInitialTableSize;
  while (voxels.size() * kMaxLoadDenominator > size * kMaxLoadNumerator) size *= 2;
  if (!voxels.empty()) tile.table.assign(size, kEmptySlot);
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const std::size_t slot = find_slot(tile, voxels[i].key).second;
    const uint32_t index = allocate_voxel();
    voxel(index) = voxels[i];
    tile.table[slot] = index;
    ++tile.count;
  }
  mark_changed(tile_index);
}

}  // namespace thermolio::fusion
