#pragma once
// The thermal voxel map (paper §3.4, §4.6): every temperature observation of a surface point lands in a
// voxel, which keeps the running statistics of what it saw — mean position, weighted mean temperature and
// weighted variance (West 1979, incremental), min, max, weight sum, count, first/last time, session.
//
//   ThermalVoxelMap map(config, "site-A-2026-12-14");
//   map.add(p_world, 31.2f, 0.8f, stamp_ns, /*fine=*/false);     // per fused observation
//   for (TileKey k : map.take_changed_tiles()) publish(k, map.tile_voxels(k), map.tile_revision(k));
//
// Layout. Space is cut into tiles (tile_size_m cubes, TileKey = floor(p / tile_size_m)); a voxel belongs to
// one tile and is keyed there by its cell and level (coarse voxel_size_m, or fine stationary_voxel_size_m:
// a fine voxel is its own entry, coarse and fine voxels of one place coexist). The tiles are the cells of a
// common/geometry VoxelGrid (tiles are voxels of tile_size_m). Voxels live in a pool of fixed blocks (no
// reallocation, no growth slack beyond one block) and each tile has an open-addressing table of 32-bit pool
// indices (the key is in the pool voxel: 4 bytes a slot where the generic grid's entry, key inline, takes
// 16), so a voxel costs its 64 bytes plus ~7-13 bytes of table (bench_thermal_map measures it). Positions are
// kept relative to the tile origin, so float32 resolves them to < 1 um anywhere in the world.
//
// Bounded memory: at most max_voxels voxels; an observation that would create one more is refused (add()
// returns false, refused() counts it); observations of existing voxels are always accepted. Observations
// with a non-finite or impossible value are refused too and counted apart (invalid()).
//
// Not thread-safe: one writer (the fusion stage), readers under the same lock.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/fusion/FusionConfig.hpp"
#include "common/fusion/VoxelRecord.hpp"
#include "common/geometry/VoxelGrid.hpp"

namespace thermolio::fusion {

class ThermalVoxelMap {
 public:
  // Throws std::invalid_argument when config does not validate (FusionConfig::validate()).
  explicit ThermalVoxelMap(const FusionConfig& config, std::string session_id = "");

  // One observation (world frame). fine = stationary dense mode. Returns false when refused: max_voxels
  // reached (refused()), or a non-finite position/temperature, a temperature below absolute zero, a
  // weight not > 0, a position beyond kMaxCoordinateM (invalid()).
  bool add(const Eigen::Vector3f& position_m, float temperature_c, float weight, int64_t stamp_ns, bool fine);

  // Starts a new session (e.g. a loaded map continued on another day); later observations carry its index.
  uint32_t begin_session(std::string session_id);
  uint32_t current_session() const { return current_session_; }
  const std::vector<std::string>& sessions() const { return sessions_; }

  std::size_t voxel_count() const { return voxel_count_; }
  std::size_t tile_count() const;    // tiles holding at least one voxel
  std::size_t memory_bytes() const;  // pool blocks, tables, tile bookkeeping (allocated, not just used)
  uint64_t refused() const { return refused_; }
  uint64_t invalid() const { return invalid_; }

  // Tiles changed since the last call, sorted; each one's revision is incremented. A tile emptied by
  // clear() is reported once more (with no voxels) so a viewer drops what it had.
  std::vector<TileKey> take_changed_tiles();
  std::vector<TileKey> tiles() const;  // every tile known (incl. emptied ones), sorted
  std::vector<VoxelRecord> tile_voxels(const TileKey& key) const;  // empty for an unknown tile
  std::size_t tile_voxel_count(const TileKey& key) const;
  uint64_t tile_revision(const TileKey& key) const;  // 0 for an unknown tile / before the first take
  int64_t tile_stamp_ns(const TileKey& key) const;   // latest observation stamp in the tile; 0 if unknown
  TileKey tile_of(const Eigen::Vector3f& position_m) const;

  void for_each_voxel(const std::function<void(const VoxelRecord&)>& visit) const;  // tile by tile, sorted
  std::vector<VoxelRecord> all_voxels() const;

  // Removes every voxel (LIO re-initialised: a new world frame). Sessions, counters and tile revisions
  // stay; the emptied tiles are reported by the next take_changed_tiles().
  void clear();

  const FusionConfig& config() const { return config_; }
  double tile_size_m() const { return config_.tile_size_m; }
  // Coordinates beyond this are refused: far outside any site, and float offsets stay meaningful.
  static constexpr double kMaxCoordinateM = 1.0e7;

  // ---- exact internal state, for persistence (ThermalMapFile) -------------------------------------
  struct StoredVoxel {
    uint64_t key = 0;  // bit 63: fine level; below: (cx * n + cy) * n + cz, n cells per axis
    Eigen::Vector3f offset_m = Eigen::Vector3f::Zero();  // mean position - tile origin
    float weight_sum = 0;
    float mean_c = 0;
    float m2 = 0;  // West's sum of w * (x - mean_old) * (x - mean_new), degC^2
    float min_c = 0, max_c = 0;
    uint32_t observations = 0;
    uint32_t session_index = 0;
    int64_t first_ns = 0, last_ns = 0;
  };
  struct StoredTile {
    TileKey key;
    uint64_t revision = 0;
    int64_t stamp_ns = 0;
  };
  // Tiles in sorted order, each with its voxels in key order (so a saved file depends on the content only).
  void visit_stored(
      const std::function<void(const StoredTile&, std::span<const StoredVoxel* const>)>& visit) const;
  // Rebuild: sessions first, then each tile once. Throw std::invalid_argument naming what is inconsistent
  // (unknown session, key out of range, duplicate key or tile, statistics that cannot be, max_voxels).
  // Restored tiles are marked changed (a viewer must receive them).
  void restore_sessions(std::vector<std::string> sessions, uint32_t current_session);
  void restore_counters(uint64_t refused, uint64_t invalid);
  void restore_tile(const StoredTile& tile, std::span<const StoredVoxel> voxels);
  // Cells per axis of a tile at one level (fine = stationary voxels).
  uint64_t cells_per_axis(bool fine) const { return fine ? cells_fine_ : cells_coarse_; }

 private:
  static constexpr uint64_t kFineBit = uint64_t{1} << 63;
  static constexpr uint32_t kEmptySlot = 0xFFFFFFFFu;
  static constexpr std::size_t kBlockVoxels = 4096;

  struct Tile {
    TileKey key;
    std::vector<uint32_t> table;  // pool indices, kEmptySlot when free; power-of-two size
    uint32_t count = 0;
    uint64_t revision = 0;
    int64_t stamp_ns = std::numeric_limits<int64_t>::min();  // until the first observation
    bool changed = false;
  };

  StoredVoxel& voxel(uint32_t index) { return blocks_[index / kBlockVoxels][index % kBlockVoxels]; }
  const StoredVoxel& voxel(uint32_t index) const {
    return blocks_[index / kBlockVoxels][index % kBlockVoxels];
  }
  uint32_t tile_for(const TileKey& key);  // index in tiles_, created when absent
  const Tile* find_tile(const TileKey& key) const;
  // Index of the voxel with `key` in `tile`, or kEmptySlot, plus the slot where it is or would go.
  std::pair<uint32_t, std::size_t> find_slot(const Tile& tile, uint64_t key) const;
  void grow_table(Tile& tile);
  uint32_t allocate_voxel();
  void mark_changed(uint32_t tile_index);
  VoxelRecord record_of(const Tile& tile, const StoredVoxel& v) const;
  Eigen::Vector3d tile_origin(const TileKey& key) const;

  FusionConfig config_;
  uint64_t cells_coarse_ = 0, cells_fine_ = 0;
  std::size_t max_voxels_ = 0;
  std::vector<std::string> sessions_;
  uint32_t current_session_ = 0;

  std::vector<std::unique_ptr<StoredVoxel[]>> blocks_;
  std::size_t voxel_count_ = 0;
  geometry::VoxelGrid<Tile> tiles_;  // never erased from: indices are stable and in creation order
  std::vector<uint32_t> changed_;    // tiles_ indices with changed == true
  uint32_t last_tile_ = kEmptySlot;  // most observations land in the tile of the previous one
  uint32_t last_voxel_ =
      kEmptySlot;  // and many in its voxel (pool index, valid while last_tile_ is its tile)
  uint32_t last_voxel_tile_ = kEmptySlot;
  uint64_t refused_ = 0, invalid_ = 0;
};

}  // namespace thermolio::fusion
