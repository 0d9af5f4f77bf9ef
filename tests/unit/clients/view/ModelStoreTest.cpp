#include <gtest/gtest.h>

#include "clients/view/ModelStore.hpp"

namespace thermolio::view {
namespace {

StoredTile tile(TileIndex key, std::uint64_t revision, std::int64_t stamp_ns, std::uint32_t voxels = 10) {
  StoredTile t;
  t.key = key;
  t.revision = revision;
  t.stamp_ns = stamp_ns;
  t.tile_size_m = 4.0f;
  t.voxel_count = voxels;
  return t;
}

TEST(ModelStore, KeepsTheNewestRevisionOfEachTile) {
  ModelStore m;
  EXPECT_EQ(m.update("s1", tile({0, 0, 0}, 2, 10)), ModelStore::Update::kNewSession);
  EXPECT_EQ(m.update("s1", tile({0, 0, 0}, 1, 11)), ModelStore::Update::kIgnored);
  EXPECT_EQ(m.update("s1", tile({0, 0, 0}, 2, 11)), ModelStore::Update::kIgnored);
  EXPECT_EQ(m.update("s1", tile({0, 0, 0}, 3, 12, 20)), ModelStore::Update::kStored);
  EXPECT_EQ(m.update("s1", tile({1, 0, 0}, 1, 12, 5)), ModelStore::Update::kStored);
  EXPECT_EQ(m.tile_count(), 2u);
  EXPECT_EQ(m.voxel_count(), 25u);
}

TEST(ModelStore, FollowsTheSessionWithTheNewestTiles) {
  ModelStore m;
  m.update("new", tile({0, 0, 0}, 1, 100));
  // A tile of an older session, received late (transient local): not the model.
  EXPECT_EQ(m.update("old", tile({5, 0, 0}, 9, 50)), ModelStore::Update::kIgnored);
  EXPECT_EQ(m.session_id(), "new");
  // A newer session replaces the model.
  EXPECT_EQ(m.update("newer", tile({7, 0, 0}, 1, 200)), ModelStore::Update::kNewSession);
  EXPECT_EQ(m.session_id(), "newer");
  EXPECT_EQ(m.tile_count(), 1u);
}

TEST(ModelStore, OrdersTilesNearestTheRigFirst) {
  ModelStore m;
  for (int x : {-3, 0, 5, 1, -1}) m.update("s", tile({x, 0, 0}, 1, 10));
  // Rig at x = 6.5 m: tile centres at (x + 0.5) * 4 m.
  std::vector<int> order;
  for (const StoredTile* t : m.nearest_first({6.5, 2.0, 2.0})) order.push_back(t->key[0]);
  EXPECT_EQ(order, (std::vector<int>{1, 0, -1, 5, -3}));
}

}  // namespace
}  // namespace thermolio::view
