// ThermalVoxelMap: statistics against a two-pass computation over the same observations, tiles and voxel
// keys at boundaries (negative coordinates included), fine vs coarse, bounded memory, changed tiles.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include "common/fusion/ThermalVoxelMap.hpp"

namespace thermolio::fusion {
namespace {

struct Obs {
  Eigen::Vector3f p;
  float t, w;
  int64_t ns;
};

FusionConfig small_config() {
  FusionConfig c;
  c.max_voxels = 1000;
  return c;
}

TEST(ThermalVoxelMap, StatisticsMatchTwoPassComputation) {
  ThermalVoxelMap map(FusionConfig{}, "s0");
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> in_voxel(0.0005f, 0.0195f), temp(18.0f, 42.0f), weight(0.05f, 1.0f);
  // One voxel [2.00, 2.02) x [-1.00, -0.98) x [0.50, 0.52), 400 observations.
  std::vector<Obs> obs;
  for (int i = 0; i < 400; ++i) {
    obs.push_back({{2.0f + in_voxel(rng), -1.0f + in_voxel(rng), 0.5f + in_voxel(rng)},
                   temp(rng),
                   weight(rng),
                   1'000'000'000'000LL + (i * 7919 % 400) * 1'000'000LL});
  }
  for (const Obs& o : obs) ASSERT_TRUE(map.add(o.p, o.t, o.w, o.ns, false));
  ASSERT_EQ(map.voxel_count(), 1u);

  // Two passes in double.
  double W = 0, mean = 0;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  for (const Obs& o : obs) {
    W += o.w;
    mean += double(o.w) * o.t;
    pos += o.p.cast<double>();
  }
  mean /= W;
  pos /= double(obs.size());
  double var = 0, lo = 1e9, hi = -1e9;
  int64_t first = std::numeric_limits<int64_t>::max(), last = std::numeric_limits<int64_t>::min();
  for (const Obs& o : obs) {
    var += o.w * (o.t - mean) * (o.t - mean);
    lo = std::min(lo, double(o.t));
    hi = std::max(hi, double(o.t));
    first = std::min(first, o.ns);
    last = std::max(last, o.ns);
  }
  var /= W;

  const VoxelRecord r = map.all_voxels().at(0);
  EXPECT_NEAR(r.temperature_c, mean, 1e-4);
  EXPECT_NEAR(r.temperature_std_c, std::sqrt(var), 1e-4);
  EXPECT_NEAR(r.weight_sum, W, 1e-3);
  EXPECT_FLOAT_EQ(r.temperature_min_c, float(lo));
  EXPECT_FLOAT_EQ(r.temperature_max_c, float(hi));
  EXPECT_EQ(r.observations, 400u);
  EXPECT_EQ(r.first_ns, first);
  EXPECT_EQ(r.last_ns, last);
  EXPECT_LT((r.position_m.cast<double>() - pos).norm(), 1e-5);
  EXPECT_FLOAT_EQ(r.voxel_size_m, 0.02f);
  EXPECT_EQ(r.session_index, 0u);
  EXPECT_EQ(map.sessions().at(0), "s0");
}

TEST(ThermalVoxelMap, OneObservationHasZeroSpreadAndItsOwnValues) {
  ThermalVoxelMap map(FusionConfig{});
  ASSERT_TRUE(map.add({0.011f, 0.011f, 0.011f}, 25.5f, 0.3f, 77, false));
  const VoxelRecord r = map.all_voxels().at(0);
  EXPECT_EQ(r.temperature_std_c, 0.0f);
  EXPECT_EQ(r.temperature_c, 25.5f);
  EXPECT_EQ(r.temperature_min_c, 25.5f);
  EXPECT_EQ(r.temperature_max_c, 25.5f);
  EXPECT_EQ(r.first_ns, 77);
  EXPECT_EQ(r.last_ns, 77);
}

TEST(ThermalVoxelMap, VoxelAndTileBoundariesIncludingNegativeCoordinates) {
  ThermalVoxelMap map(FusionConfig{});
  // Either side of x = 0: different voxels and different tiles (floor, not truncation).
  ASSERT_TRUE(map.add({0.001f, 1.0f, 1.0f}, 20, 1, 1, false));
  ASSERT_TRUE(map.add({-0.001f, 1.0f, 1.0f}, 30, 1, 1, false));
  EXPECT_EQ(map.voxel_count(), 2u);
  EXPECT_EQ(map.tile_of({-0.001f, 1.0f, 1.0f}), (TileKey{-1, 0, 0}));
  EXPECT_EQ(map.tile_of({0.001f, 1.0f, 1.0f}), (TileKey{0, 0, 0}));
  EXPECT_EQ(map.tile_of({-4.0f, -4.001f, 7.999f}), (TileKey{-1, -2, 1}));
  EXPECT_EQ(map.tile_count(), 2u);
  EXPECT_EQ(map.tile_voxel_count({-1, 0, 0}), 1u);
  EXPECT_EQ(map.tile_voxels({-1, 0, 0}).at(0).temperature_c, 30.0f);
  // -0.019 and -0.001 share the voxel [-0.02, 0); -0.021 does not.
  ASSERT_TRUE(map.add({-0.019f, 1.0f, 1.0f}, 40, 1, 1, false));
  EXPECT_EQ(map.voxel_count(), 2u);
  ASSERT_TRUE(map.add({-0.021f, 1.0f, 1.0f}, 40, 1, 1, false));
  EXPECT_EQ(map.voxel_count(), 3u);
  // Across a tile face at -4 m, and the last voxel of a tile (3.99 m) vs the first of the next (4.0 m).
  ASSERT_TRUE(map.add({-3.999f, -5.0f, 2.0f}, 20, 1, 1, false));
  ASSERT_TRUE(map.add({-4.001f, -5.0f, 2.0f}, 20, 1, 1, false));
  ASSERT_TRUE(map.add({3.999f, 2.0f, 2.0f}, 20, 1, 1, false));
  ASSERT_TRUE(map.add({4.001f, 2.0f, 2.0f}, 20, 1, 1, false));
  EXPECT_EQ(map.voxel_count(), 7u);
  EXPECT_EQ(map.tile_voxel_count({-1, -2, 0}), 1u);
  EXPECT_EQ(map.tile_voxel_count({-2, -2, 0}), 1u);
  EXPECT_EQ(map.tile_voxel_count({1, 0, 0}), 1u);
  // Every voxel's mean lies in its tile.
  for (const TileKey& k : map.tiles()) {
    for (const VoxelRecord& r : map.tile_voxels(k)) EXPECT_EQ(map.tile_of(r.position_m), k);
  }
}

TEST(ThermalVoxelMap, VoxelGridMatchesAnIndependentFloor) {
  // Random points: the number of distinct voxels equals the number of distinct floor(p / 2 cm) cells.
  ThermalVoxelMap map(FusionConfig{});
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-6.0f, 6.0f);
  std::map<std::array<int64_t, 3>, int> cells;
  for (int i = 0; i < 20000; ++i) {
    // Round to a grid of 1 mm offset by 0.5 mm so no point sits on a voxel face within float rounding.
    const Eigen::Vector3f p(std::round(u(rng) * 1000.0f) / 1000.0f + 0.0005f,
                            std::round(u(rng) * 1000.0f) / 1000.0f + 0.0005f,
                            std::round(u(rng) * 100.0f) / 1000.0f + 0.0005f);
    ASSERT_TRUE(map.add(p, 20, 1, i, false));
    cells[{static_cast<int64_t>(std::floor(double(p.x()) / 0.02)),
           static_cast<int64_t>(std::floor(double(p.y()) / 0.02)),
           static_cast<int64_t>(std::floor(double(p.z()) / 0.02))}]++;
  }
  EXPECT_EQ(map.voxel_count(), cells.size());
  std::size_t observations = 0;
  map.for_each_voxel([&](const VoxelRecord& r) { observations += r.observations; });
  EXPECT_EQ(observations, 20000u);
}

TEST(ThermalVoxelMap, SameCellInAnotherTileIsAnotherVoxel) {
  // The same cell of two tiles 4 m apart, alternating: the previous-voxel shortcut must not merge them.
  ThermalVoxelMap map(FusionConfig{});
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(map.add({1.005f + 4.0f * (i % 2), 1.005f, 1.005f}, 20.0f + 10.0f * (i % 2), 1, i, false));
  }
  ASSERT_EQ(map.voxel_count(), 2u);
  for (const VoxelRecord& r : map.all_voxels()) {
    EXPECT_EQ(r.observations, 5u);
    EXPECT_EQ(r.temperature_c, r.position_m.x() > 4.0f ? 30.0f : 20.0f);
  }
}

TEST(ThermalVoxelMap, FineVoxelsAreSeparateEntries) {
  ThermalVoxelMap map(FusionConfig{});
  const Eigen::Vector3f p(1.001f, 1.001f, 1.001f);
  ASSERT_TRUE(map.add(p, 20, 1, 1, false));
  ASSERT_TRUE(map.add(p, 30, 1, 2, true));
  ASSERT_TRUE(map.add({1.004f, 1.004f, 1.004f}, 32, 1, 3, true));  // same 5 mm cell [1.000, 1.005)
  ASSERT_TRUE(map.add({1.006f, 1.001f, 1.001f}, 34, 1, 4, true));  // next 5 mm cell, same 2 cm voxel
  ASSERT_TRUE(map.add({1.006f, 1.001f, 1.001f}, 22, 1, 5, false));
  EXPECT_EQ(map.voxel_count(), 3u);
  int coarse = 0, fine = 0;
  for (const VoxelRecord& r : map.all_voxels()) {
    if (r.voxel_size_m == 0.02f) {
      ++coarse;
      EXPECT_EQ(r.observations, 2u);
      EXPECT_FLOAT_EQ(r.temperature_c, 21.0f);
    } else {
      EXPECT_FLOAT_EQ(r.voxel_size_m, 0.005f);
      ++fine;
    }
  }
  EXPECT_EQ(coarse, 1);
  EXPECT_EQ(fine, 2);
}

TEST(ThermalVoxelMap, MaxVoxelsRefusesNewVoxelsOnlyAndCounts) {
  ThermalVoxelMap map(small_config());
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(map.add({0.03f * i, 0.0f, 0.0f}, 20, 1, i, false));
  EXPECT_EQ(map.voxel_count(), 1000u);
  EXPECT_FALSE(map.add({0.0f, 5.0f, 0.0f}, 20, 1, 0, false));
  EXPECT_FALSE(map.add({0.0f, 5.0f, 0.0f}, 20, 1, 0, true));
  EXPECT_EQ(map.refused(), 2u);
  EXPECT_TRUE(map.add({0.001f, 0.0f, 0.0f}, 30, 1, 5, false));  // an existing voxel still accepts
  EXPECT_EQ(map.voxel_count(), 1000u);
  EXPECT_EQ(map.tile_voxel_count(map.tile_of({0.0f, 5.0f, 0.0f})), 0u);  // a refused voxel leaves no tile
  EXPECT_EQ(map.tiles().size(), 8u);                                     // 0..29.97 m: tiles 0..7
  EXPECT_EQ(map.invalid(), 0u);
}

TEST(ThermalVoxelMap, NonFiniteAndImpossibleInputsAreRefused) {
  ThermalVoxelMap map(FusionConfig{});
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(map.add({nan, 0, 0}, 20, 1, 0, false));
  EXPECT_FALSE(map.add({0, inf, 0}, 20, 1, 0, false));
  EXPECT_FALSE(map.add({0, 0, 1e30f}, 20, 1, 0, false));
  EXPECT_FALSE(map.add({0, 0, 0}, nan, 1, 0, false));
  EXPECT_FALSE(map.add({0, 0, 0}, -300.0f, 1, 0, false));
  EXPECT_FALSE(map.add({0, 0, 0}, 20, 0.0f, 0, false));
  EXPECT_FALSE(map.add({0, 0, 0}, 20, -1.0f, 0, false));
  EXPECT_FALSE(map.add({0, 0, 0}, 20, nan, 0, false));
  EXPECT_EQ(map.invalid(), 8u);
  EXPECT_EQ(map.refused(), 0u);
  EXPECT_EQ(map.voxel_count(), 0u);
  EXPECT_TRUE(map.tiles().empty());
}

TEST(ThermalVoxelMap, ChangedTilesRevisionsAndStamps) {
  ThermalVoxelMap map(FusionConfig{});
  EXPECT_TRUE(map.take_changed_tiles().empty());
  ASSERT_TRUE(map.add({1, 1, 1}, 20, 1, 100, false));
  ASSERT_TRUE(map.add({-1, 1, 1}, 20, 1, 300, false));
  ASSERT_TRUE(map.add({1.5f, 1, 1}, 20, 1, 200, false));
  EXPECT_EQ(map.tile_revision({0, 0, 0}), 0u);
  const std::vector<TileKey> first = map.take_changed_tiles();
  ASSERT_EQ(first, (std::vector<TileKey>{{-1, 0, 0}, {0, 0, 0}}));  // sorted
  EXPECT_EQ(map.tile_revision({0, 0, 0}), 1u);
  EXPECT_EQ(map.tile_stamp_ns({0, 0, 0}), 200);
  EXPECT_EQ(map.tile_stamp_ns({-1, 0, 0}), 300);
  EXPECT_TRUE(map.take_changed_tiles().empty());
  // An older observation changes the tile but not its stamp (the latest change stays the latest).
  ASSERT_TRUE(map.add({1, 1, 1}, 21, 1, 50, false));
  EXPECT_EQ(map.take_changed_tiles(), (std::vector<TileKey>{{0, 0, 0}}));
  EXPECT_EQ(map.tile_revision({0, 0, 0}), 2u);
  EXPECT_EQ(map.tile_revision({-1, 0, 0}), 1u);
  EXPECT_EQ(map.tile_stamp_ns({0, 0, 0}), 200);
  EXPECT_EQ(map.tile_revision({9, 9, 9}), 0u);
  // Refused and invalid observations change nothing.
  EXPECT_FALSE(map.add({1, 1, 1}, 21, 0.0f, 900, false));
  EXPECT_TRUE(map.take_changed_tiles().empty());
  // clear(): both tiles reported once more, now empty; revisions continue.
  map.clear();
  EXPECT_EQ(map.voxel_count(), 0u);
  EXPECT_EQ(map.tile_count(), 0u);
  EXPECT_EQ(map.take_changed_tiles(), (std::vector<TileKey>{{-1, 0, 0}, {0, 0, 0}}));
  EXPECT_EQ(map.tile_revision({0, 0, 0}), 3u);
  EXPECT_TRUE(map.tile_voxels({0, 0, 0}).empty());
  ASSERT_TRUE(map.add({1, 1, 1}, 20, 1, 1000, false));
  EXPECT_EQ(map.voxel_count(), 1u);
  EXPECT_EQ(map.take_changed_tiles(), (std::vector<TileKey>{{0, 0, 0}}));
}

TEST(ThermalVoxelMap, SessionsTagTheLatestObservation) {
  ThermalVoxelMap map(FusionConfig{}, "monday");
  ASSERT_TRUE(map.add({1, 1, 1}, 20, 1, 1, false));
  ASSERT_TRUE(map.add({2, 2, 2}, 20, 1, 1, false));
  EXPECT_EQ(map.begin_session("tuesday"), 1u);
  ASSERT_TRUE(map.add({2, 2, 2}, 20, 1, 2, false));
  EXPECT_EQ(map.sessions(), (std::vector<std::string>{"monday", "tuesday"}));
  for (const VoxelRecord& r : map.all_voxels()) {
    EXPECT_EQ(r.session_index, r.position_m.x() < 1.5f ? 0u : 1u);
  }
}

TEST(ThermalVoxelMap, MemoryPerVoxelIsCompact) {
  // A 4 x 4 m wall sampled at 2 cm: 40 000 voxels. Bytes per voxel include the pool, tables and tiles.
  ThermalVoxelMap map(FusionConfig{});
  for (int i = 0; i < 200; ++i) {
    for (int j = 0; j < 200; ++j)
      ASSERT_TRUE(map.add({0.02f * i + 0.01f, 5.0f, 0.02f * j + 0.01f}, 20, 1, 0, false));
  }
  ASSERT_EQ(map.voxel_count(), 40000u);
  const double per_voxel = double(map.memory_bytes()) / map.voxel_count();
  EXPECT_LT(per_voxel, 100.0);
  EXPECT_GT(per_voxel, 64.0);  // the voxel itself is 64 B: an estimate below that would be wrong
}

TEST(ThermalVoxelMap, InvalidConfigThrows) {
  FusionConfig c;
  c.voxel_size_m = -1;
  EXPECT_THROW(ThermalVoxelMap{c}, std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::fusion
