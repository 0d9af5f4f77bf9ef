#pragma once
// A hash grid of voxels, generic over what a voxel holds (as small_gicp's incremental voxel map is): the LIO
// map keeps a block of points per voxel, the scan filter its best candidate, the normal estimator point
// moments, the thermal map a tile.
//
//   VoxelGrid<Moments> grid;
//   auto [index, inserted] = grid.insert(key);   // insert-or-get
//   grid[index].add(p);
//   grid.for_each([](uint32_t index, const VoxelKey& key, Moments& m) { ... });
//
// Layout: an open-addressing table (linear probing, 16-byte entries {key, index}, load <= 1/2, backward-shift
// deletion so lookups never slow down after many erases) maps a key to a dense, stable index; the index owns
// one record (key, contents) in a vector. An index stays valid until its voxel is erased; erased indices are
// reused, last erased first. Callers may keep their own per-voxel arrays by index (the LIO map's point
// blocks). The key is in the table entry, so a miss costs one cache line and a hit one more (the record).
// Iteration is in index order: the order voxels were created in when none was erased, so it depends on the
// input only, never on the hash.
//
// Not thread-safe: const members may run concurrently, not beside a non-const one.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "common/geometry/VoxelHash.hpp"
#include "common/geometry/VoxelKey.hpp"

namespace thermolio::geometry {

// Contents for a grid whose callers keep everything per index themselves.
struct NoContents {};

template <typename Contents>
class VoxelGrid {
 public:
  using Index = uint32_t;
  static constexpr Index kNone = 0xFFFFFFFFu;  // "no voxel" from find()

  VoxelGrid() { release(); }

  std::size_t size() const { return count_; }  // voxels held
  bool empty() const { return count_ == 0; }
  // Indices are below this (erased ones included; see alive()).
  Index index_bound() const { return static_cast<Index>(records_.size()); }
  bool alive(Index index) const { return records_[index].alive; }

  Index find(const VoxelKey& key) const { return find_from(home(key), key); }
  // A lookup in two steps, for callers that resolve several keys and want their table reads to overlap:
  // home() of each (and prefetch_home()), then find_from() of each.
  std::size_t home(const VoxelKey& key) const { return static_cast<std::size_t>(voxel_hash(key) >> shift_); }
  void prefetch_home(std::size_t home) const { __builtin_prefetch(&table_[home]); }
  Index find_from(std::size_t home, const VoxelKey& key) const {
    for (std::size_t i = home;; i = (i + 1) & mask_) {
      const Entry& e = table_[i];
      if (e.index == kNone) return kNone;
      if (e.key == key) return e.index;
    }
  }

  // The voxel of `key`, created (with value-initialised contents) when absent; second = created.
  std::pair<Index, bool> insert(const VoxelKey& key) {
    if ((count_ + 1) * 2 > table_.size()) grow();
    std::size_t i = home(key);
    while (true) {
      const Entry& e = table_[i];
      if (e.index == kNone) break;
      if (e.key == key) return {e.index, false};
      i = (i + 1) & mask_;
    }
    Index index;
    if (!free_.empty()) {
      index = free_.back();
      free_.pop_back();
      records_[index] = Record{key, true, Contents{}};
    } else {
      index = static_cast<Index>(records_.size());
      records_.push_back(Record{key, true, Contents{}});
    }
    table_[i] = Entry{key, index};
    ++count_;
    return {index, true};
  }

  // Removes the voxel `index` (alive); its contents stay in place until the index is reused.
  void erase(Index index) {
    Record& r = records_[index];
    std::size_t i = home(r.key);
    while (table_[i].index != index) i = (i + 1) & mask_;
    erase_entry(i);
    r.alive = false;
    free_.push_back(index);
    --count_;
  }

  Contents& operator[](Index index) { return records_[index].contents; }
  const Contents& operator[](Index index) const { return records_[index].contents; }
  const VoxelKey& key(Index index) const { return records_[index].key; }

  // f(Index, const VoxelKey&, Contents&) for every voxel, in index order.
  template <typename F>
  void for_each(F&& f) {
    for (Index i = 0; i < records_.size(); ++i)
      if (records_[i].alive) f(i, records_[i].key, records_[i].contents);
  }
  template <typename F>
  void for_each(F&& f) const {
    for (Index i = 0; i < records_.size(); ++i)
      if (records_[i].alive) f(i, records_[i].key, records_[i].contents);
  }

  // Removes every voxel, keeping the memory (a grid refilled per scan allocates nothing once warm).
  void clear() {
    for (Entry& e : table_) e.index = kNone;
    records_.clear();
    free_.clear();
    count_ = 0;
  }
  // Removes every voxel and gives the memory back (down to the initial 1024-entry table).
  void release() {
    table_.assign(kInitialTableSize, Entry{});
    table_.shrink_to_fit();
    mask_ = table_.size() - 1;
    shift_ = 64 - kInitialTableBits;
    records_.clear();
    records_.shrink_to_fit();
    free_.clear();
    free_.shrink_to_fit();
    count_ = 0;
  }

  // Bytes held by the table, the records and the free list (allocated, not just used).
  std::size_t memory_bytes() const {
    return table_.capacity() * sizeof(Entry) + records_.capacity() * sizeof(Record) +
           free_.capacity() * sizeof(Index);
  }

 private:
  struct Entry {
    VoxelKey key;
    Index index = kNone;
  };
  struct Record {
    VoxelKey key;
    bool alive = false;
    [[no_unique_address]] Contents contents;
  };
  static constexpr int kInitialTableBits = 10;
  static constexpr std::size_t kInitialTableSize = std::size_t{1} << kInitialTableBits;

  void grow() {
    std::vector<Entry> old;
    old.swap(table_);
    table_.assign(old.size() * 2, Entry{});
    mask_ = table_.size() - 1;
    shift_ -= 1;
    for (const Entry& e : old) {
      if (e.index == kNone) continue;
      std::size_t i = home(e.key);
      while (table_[i].index != kNone) i = (i + 1) & mask_;
      table_[i] = e;
    }
  }

  void erase_entry(std::size_t hole) {
    // Backward-shift deletion: every remaining key stays reachable from its home without tombstones.
    table_[hole].index = kNone;
    std::size_t j = hole;
    while (true) {
      j = (j + 1) & mask_;
      const Entry e = table_[j];
      if (e.index == kNone) return;
      const std::size_t h = home(e.key);
      // e stays if its home lies cyclically in (hole, j]; otherwise it moves into the hole.
      if (((j - h) & mask_) < ((j - hole) & mask_)) continue;
      table_[hole] = e;
      table_[j].index = kNone;
      hole = j;
    }
  }

  std::vector<Entry> table_;  // size a power of two
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::vector<Record> records_;
  std::vector<Index> free_;
  std::size_t count_ = 0;
};

}  // namespace thermolio::geometry
