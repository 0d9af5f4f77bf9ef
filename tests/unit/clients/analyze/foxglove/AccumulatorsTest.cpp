#include <gtest/gtest.h>

#include "clients/analyze/foxglove/MapAccumulator.hpp"
#include "clients/analyze/foxglove/TrajectoryAccumulator.hpp"

namespace thermolio::analyze::foxglove {
namespace {

codec::ThermalCloud tile_voxels(float x, float temperature, std::size_t n) {
  codec::ThermalCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.position_m.push_back({x, float(i), 0});
    c.temperature_c.push_back(temperature);
    c.first_time_s.push_back(0.5f);
  }
  return c;
}

TEST(FoxgloveMapAccumulator, KeepsTheNewestRevisionOfEveryTileOfTheNewestSession) {
  MapAccumulator map;
  using U = MapAccumulator::Update;
  EXPECT_EQ(map.update("s1", 0, 0, 0, 1, tile_voxels(0, 0.0f, 3)), U::Applied);
  EXPECT_EQ(map.update("s1", 1, 0, 0, 1, tile_voxels(4, 20.0f, 2)), U::Applied);
  EXPECT_EQ(map.update("s1", 0, 0, 0, 2, tile_voxels(0, 15.0f, 4)), U::Applied);
  EXPECT_EQ(map.update("s1", 0, 0, 0, 2, tile_voxels(0, 99.0f, 4)), U::Stale);
  EXPECT_EQ(map.update("s1", 0, 0, 0, 1, tile_voxels(0, 99.0f, 4)), U::Stale);
  codec::ThermalCloud whole = map.whole_map();
  ASSERT_EQ(whole.size(), 6u);
  ASSERT_EQ(whole.temperature_c.size(), 6u);
  EXPECT_TRUE(whole.first_time_s.empty()) << "per-tile relative times do not survive merging";
  int at15 = 0, at20 = 0;
  for (float t : whole.temperature_c) at15 += t == 15.0f, at20 += t == 20.0f;
  EXPECT_EQ(at15, 4);
  EXPECT_EQ(at20, 2);

  EXPECT_EQ(map.update("s2", 5, 5, 5, 1, tile_voxels(9, 30.0f, 1)), U::NewSession);
  EXPECT_EQ(map.tile_count(), 1u);
  EXPECT_EQ(map.session_id(), "s2");
  EXPECT_EQ(map.whole_map().size(), 1u);
}

TEST(FoxgloveMapAccumulator, AColumnOnlyWhenEveryTileHasIt) {
  MapAccumulator map;
  codec::ThermalCloud a = tile_voxels(0, 10.0f, 2), b = tile_voxels(1, 12.0f, 3);
  a.observations = {1, 2};
  map.update("s", 0, 0, 0, 1, a);
  map.update("s", 1, 0, 0, 1, b);
  const codec::ThermalCloud whole = map.whole_map();
  EXPECT_EQ(whole.size(), 5u);
  EXPECT_EQ(whole.temperature_c.size(), 5u);
  EXPECT_TRUE(whole.observations.empty());
}

Pose at(double x, double y) { return {{x, y, 0.0}, {0, 0, 0, 1}}; }

TEST(FoxgloveTrajectoryAccumulator, KeepsOnePosePerStep) {
  TrajectoryAccumulator path(0.05);
  EXPECT_TRUE(path.add(at(0, 0)));
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(path.add(at(0.001 * (i % 3), 0))) << "standing still";
  EXPECT_TRUE(path.add(at(0.03, 0.04)));  // 5 cm
  EXPECT_FALSE(path.add(at(0.05, 0.06)));
  EXPECT_TRUE(path.add(at(0.1, 0.04)));
  EXPECT_EQ(path.poses().size(), 3u);
}

}  // namespace
}  // namespace thermolio::analyze::foxglove
