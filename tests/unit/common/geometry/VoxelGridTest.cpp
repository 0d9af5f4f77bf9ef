// VoxelGrid against std::map: random inserts, lookups and erases (backward-shift deletion, table growth),
// stable indices, reuse of erased indices, iteration in index order, clear and release.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <tuple>

#include "common/geometry/VoxelGrid.hpp"

namespace thermolio::geometry {
namespace {

using Ref = std::map<std::tuple<int32_t, int32_t, int32_t>, int>;

std::tuple<int32_t, int32_t, int32_t> tuple_of(const VoxelKey& k) { return {k.x, k.y, k.z}; }

TEST(VoxelGrid, MatchesAMapUnderRandomInsertsAndErases) {
  std::mt19937 rng(7);
  // A small key range so that inserts hit existing voxels and erases hit live ones often.
  std::uniform_int_distribution<int32_t> coord(-12, 12);
  std::uniform_int_distribution<int> op(0, 9);
  VoxelGrid<int> grid;
  Ref ref;
  std::map<std::tuple<int32_t, int32_t, int32_t>, uint32_t> index_of;
  for (int step = 0; step < 60000; ++step) {
    const VoxelKey k{coord(rng), coord(rng), coord(rng)};
    if (op(rng) < 6) {
      const auto [index, created] = grid.insert(k);
      ASSERT_EQ(created, ref.count(tuple_of(k)) == 0);
      if (created) {
        EXPECT_EQ(grid[index], 0) << "new contents are value-initialised";
        grid[index] = step;
        ref[tuple_of(k)] = step;
        index_of[tuple_of(k)] = index;
      } else {
        EXPECT_EQ(index, index_of[tuple_of(k)]) << "an index is stable while its voxel lives";
      }
    } else {
      const uint32_t index = grid.find(k);
      if (ref.count(tuple_of(k)) == 0) {
        ASSERT_EQ(index, VoxelGrid<int>::kNone);
        continue;
      }
      ASSERT_NE(index, VoxelGrid<int>::kNone);
      EXPECT_EQ(grid[index], ref[tuple_of(k)]);
      EXPECT_EQ(grid.key(index), k);
      grid.erase(index);
      ref.erase(tuple_of(k));
      index_of.erase(tuple_of(k));
      EXPECT_EQ(grid.find(k), VoxelGrid<int>::kNone);
    }
    ASSERT_EQ(grid.size(), ref.size());
  }
  // Every live voxel is found with its contents; nothing else is iterated.
  std::size_t visited = 0;
  grid.for_each([&](uint32_t index, const VoxelKey& key, const int& value) {
    ++visited;
    ASSERT_EQ(ref.count(tuple_of(key)), 1u);
    EXPECT_EQ(value, ref[tuple_of(key)]);
    EXPECT_EQ(grid.find(key), index);
  });
  EXPECT_EQ(visited, ref.size());
  for (const auto& [t, value] : ref) {
    const uint32_t index = grid.find({std::get<0>(t), std::get<1>(t), std::get<2>(t)});
    ASSERT_NE(index, VoxelGrid<int>::kNone);
    EXPECT_EQ(grid[index], value);
  }
}

TEST(VoxelGrid, GrowsPastItsInitialTableAndKeepsEveryVoxel) {
  VoxelGrid<uint32_t> grid;
  const std::size_t initial = grid.memory_bytes();
  uint32_t n = 0;
  for (int32_t x = -30; x < 30; ++x)
    for (int32_t y = -30; y < 30; ++y) {
      const auto [index, created] = grid.insert({x, y, x ^ y});
      ASSERT_TRUE(created);
      EXPECT_EQ(index, n) << "indices are dense in creation order when nothing was erased";
      grid[index] = n++;
    }
  EXPECT_EQ(grid.size(), 3600u);
  EXPECT_GT(grid.memory_bytes(), initial);
  n = 0;
  for (int32_t x = -30; x < 30; ++x)
    for (int32_t y = -30; y < 30; ++y) {
      const uint32_t index = grid.find({x, y, x ^ y});
      ASSERT_NE(index, VoxelGrid<uint32_t>::kNone);
      EXPECT_EQ(grid[index], n++);
    }
  EXPECT_EQ(grid.find({1000, 0, 0}), VoxelGrid<uint32_t>::kNone);
}

TEST(VoxelGrid, ErasedIndicesAreReusedLastFirstAndIterationIsInIndexOrder) {
  VoxelGrid<int> grid;
  for (int32_t i = 0; i < 5; ++i) grid[grid.insert({i, 0, 0}).first] = i;
  grid.erase(grid.find({1, 0, 0}));
  grid.erase(grid.find({3, 0, 0}));
  EXPECT_FALSE(grid.alive(1));
  EXPECT_FALSE(grid.alive(3));
  EXPECT_EQ(grid.index_bound(), 5u);
  const auto a = grid.insert({10, 0, 0});
  const auto b = grid.insert({11, 0, 0});
  EXPECT_EQ(a.first, 3u);
  EXPECT_EQ(b.first, 1u);
  EXPECT_EQ(grid[a.first], 0) << "a reused index starts with fresh contents";
  std::vector<int32_t> order;
  grid.for_each([&](uint32_t, const VoxelKey& key, int&) { order.push_back(key.x); });
  EXPECT_EQ(order, (std::vector<int32_t>{0, 11, 2, 10, 4}));
}

TEST(VoxelGrid, TwoStepLookupFindsWhatFindFinds) {
  VoxelGrid<int> grid;
  for (int32_t i = 0; i < 100; ++i) grid.insert({i, -i, 2 * i});
  for (int32_t i = -10; i < 110; ++i) {
    const VoxelKey k{i, -i, 2 * i};
    const std::size_t home = grid.home(k);
    grid.prefetch_home(home);
    EXPECT_EQ(grid.find_from(home, k), grid.find(k));
  }
}

TEST(VoxelGrid, ClearKeepsMemoryReleaseGivesItBack) {
  VoxelGrid<int> grid;
  for (int32_t i = 0; i < 5000; ++i) grid.insert({i, 0, 0});
  const std::size_t grown = grid.memory_bytes();
  grid.clear();
  EXPECT_TRUE(grid.empty());
  EXPECT_EQ(grid.index_bound(), 0u);
  EXPECT_EQ(grid.find({3, 0, 0}), VoxelGrid<int>::kNone);
  EXPECT_EQ(grid.memory_bytes(), grown);
  const auto [index, created] = grid.insert({3, 0, 0});
  EXPECT_TRUE(created);
  EXPECT_EQ(index, 0u);
  grid.release();
  EXPECT_TRUE(grid.empty());
  EXPECT_LT(grid.memory_bytes(), grown);
  EXPECT_EQ(grid.find({3, 0, 0}), VoxelGrid<int>::kNone);
}

TEST(VoxelGrid, ExtremeAndNegativeKeysAreDistinct) {
  VoxelGrid<int> grid;
  const int32_t m = (1 << 30) - 1;
  const std::vector<VoxelKey> keys{{0, 0, 0}, {-1, 0, 0},   {0, -1, 0}, {0, 0, -1},
                                   {m, m, m}, {-m, -m, -m}, {m, -m, 0}, {-1, -1, -1}};
  for (std::size_t i = 0; i < keys.size(); ++i) grid[grid.insert(keys[i]).first] = int(i);
  ASSERT_EQ(grid.size(), keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(grid[grid.find(keys[i])], int(i));
}

}  // namespace
}  // namespace thermolio::geometry
