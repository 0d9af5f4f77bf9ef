// TileCodec: a tile's voxels come back within the stated precisions (matched by position, since the kd-tree
// reorders them), hostile bytes throw CodecError.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "common/codec/CodecError.hpp"
#include "common/codec/ThermalCloudCodec.hpp"
#include "common/fusion/ThermalVoxelMap.hpp"
#include "common/fusion/TileCodec.hpp"

namespace thermolio::fusion {
namespace {

// A map with one tile: a noisy wall of 2 cm voxels and a patch of fine ones, several observations each.
ThermalVoxelMap wall_map() {
  ThermalVoxelMap map(FusionConfig{});
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.004f), tn(0.0f, 0.3f);
  const int64_t t0 = 1'765'000'000'000'000'000LL;
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 60; ++i) {
      for (int j = 0; j < 60; ++j) {
        const Eigen::Vector3f p(4.0f + 0.02f * i + 0.01f, 9.0f + noise(rng), 0.02f * j + 0.01f);
        map.add(p, 25.0f + 0.05f * i + tn(rng), 0.5f, t0 + k * 40'000'000LL + i * 1000, false);
      }
    }
    for (int i = 0; i < 20; ++i) {
      for (int j = 0; j < 20; ++j) {
        const Eigen::Vector3f p(6.0f + 0.005f * i + 0.0025f, 9.2f, 1.5f + 0.005f * j + 0.0025f);
        map.add(p, 40.0f + tn(rng), 1.0f, t0 + 5'000'000'000LL + k, true);
      }
    }
  }
  return map;
}

TEST(TileCodec, RoundTripWithinThePrecisions) {
  const ThermalVoxelMap map = wall_map();
  ASSERT_EQ(map.tile_count(), 1u);
  const TileKey key = map.tiles().front();
  const std::vector<VoxelRecord> in = map.tile_voxels(key);
  const int64_t stamp = map.tile_stamp_ns(key);
  codec::EncodeReport report;
  const std::vector<uint8_t> bytes = encode_tile(in, stamp, {}, &report);
  EXPECT_TRUE(report.all_precisions_met());
  const std::vector<VoxelRecord> out = decode_tile(bytes, stamp);
  ASSERT_EQ(out.size(), in.size());

  // Match by position: fine voxels are 5 mm apart, the precision 0.5 mm, so the nearest is unambiguous.
  std::vector<bool> used(in.size(), false);
  for (const VoxelRecord& d : out) {
    std::size_t best = 0;
    float best_d = 1e9f;
    for (std::size_t i = 0; i < in.size(); ++i) {
      const float dist = (in[i].position_m - d.position_m).cwiseAbs().maxCoeff();
      if (dist < best_d) best_d = dist, best = i;
    }
    ASSERT_FALSE(used[best]);
    used[best] = true;
    const VoxelRecord& o = in[best];
    EXPECT_LE(best_d, 0.0005f);  // the tile has fine voxels: 0.5 mm per axis
    EXPECT_NEAR(d.temperature_c, o.temperature_c, 0.01);
    EXPECT_NEAR(d.temperature_std_c, o.temperature_std_c, 0.01);
    EXPECT_NEAR(d.temperature_min_c, o.temperature_min_c, 0.01);
    EXPECT_NEAR(d.temperature_max_c, o.temperature_max_c, 0.01);
    EXPECT_EQ(d.observations, o.observations);
    EXPECT_LE(std::llabs(d.first_ns - o.first_ns), 10'000'000LL);
    EXPECT_LE(std::llabs(d.last_ns - o.last_ns), 10'000'000LL);
    EXPECT_NEAR(d.voxel_size_m, o.voxel_size_m, 1e-5);
  }
}

TEST(TileCodec, CoarseOnlyTileUsesMillimetrePrecision) {
  std::vector<VoxelRecord> in;
  for (int i = 0; i < 200; ++i) {
    VoxelRecord r;
    r.position_m = {0.02f * (i % 20) + 0.013f, -3.99f + 0.02f * static_cast<float>(i / 20), -0.5f};
    r.temperature_c = 21.0f + 0.001f * i;
    r.observations = 3;
    r.first_ns = r.last_ns = 1000;
    r.voxel_size_m = 0.02f;
    in.push_back(r);
  }
  codec::EncodeReport report;
  const auto bytes = encode_tile(in, 1000, {}, &report);
  EXPECT_DOUBLE_EQ(report.position_m.requested_precision, 0.001);
  EXPECT_EQ(report.voxel_size_m.max_error_bound, 0.0);  // one size: exact
  const auto out = decode_tile(bytes, 1000);
  ASSERT_EQ(out.size(), in.size());
  for (const VoxelRecord& d : out) {
    EXPECT_EQ(d.voxel_size_m, 0.02f);
    EXPECT_EQ(d.first_ns, 1000);
  }
}

TEST(TileCodec, LightTilesDecodeWithDefaults) {
  const ThermalVoxelMap map = wall_map();
  const TileKey key = map.tiles().front();
  const std::vector<VoxelRecord> in = map.tile_voxels(key);
  const int64_t stamp = map.tile_stamp_ns(key);
  TileCodecConfig light;
  light.include_statistics = false;
  light.include_times = false;
  const std::vector<uint8_t> small = encode_tile(in, stamp, light);
  EXPECT_LT(small.size(), encode_tile(in, stamp).size() / 2);
  const std::vector<VoxelRecord> out = decode_tile(small, stamp);
  ASSERT_EQ(out.size(), in.size());
  for (const VoxelRecord& d : out) {
    EXPECT_EQ(d.temperature_std_c, 0.0f);
    EXPECT_EQ(d.temperature_min_c, d.temperature_c);
    EXPECT_EQ(d.temperature_max_c, d.temperature_c);
    EXPECT_EQ(d.observations, 0u);
    EXPECT_EQ(d.first_ns, stamp);
    EXPECT_EQ(d.last_ns, stamp);
    EXPECT_TRUE(d.voxel_size_m == 0.02f || std::fabs(d.voxel_size_m - 0.005f) < 1e-5f);
  }
}

TEST(TileCodec, EmptyTileRoundTrips) { EXPECT_TRUE(decode_tile(encode_tile({}, 5), 5).empty()); }

TEST(TileCodec, HostileBytesThrowCodecError) {
  const ThermalVoxelMap map = wall_map();
  const TileKey key = map.tiles().front();
  std::vector<uint8_t> bytes = encode_tile(map.tile_voxels(key), map.tile_stamp_ns(key));
  std::mt19937 rng(1);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> bad = bytes;
    bad[rng() % bad.size()] ^= static_cast<uint8_t>(1u << (rng() % 8));
    EXPECT_THROW(decode_tile(bad, 0), codec::CodecError);
  }
  EXPECT_THROW(decode_tile(std::vector<uint8_t>(bytes.begin(), bytes.begin() + 30), 0), codec::CodecError);
  EXPECT_THROW(decode_tile(std::vector<uint8_t>{1, 2, 3}, 0), codec::CodecError);
  // A valid cloud without temperature is not a tile.
  codec::ThermalCloud c;
  c.position_m = {{1, 2, 3}};
  EXPECT_THROW(decode_tile(codec::encode(c).bytes, 0), codec::CodecError);
  // Time offsets that would overflow int64 nanoseconds relative to the stamp.
  c.temperature_c = {20};
  c.first_time_s = {1e10f};
  EXPECT_THROW(decode_tile(codec::encode(c).bytes, 0), codec::CodecError);
  c.first_time_s = {100.0f};
  EXPECT_THROW(decode_tile(codec::encode(c).bytes, std::numeric_limits<int64_t>::max() - 10),
               codec::CodecError);
  // Negative counts.
  c.first_time_s.clear();
  c.observations = {-5.0f};
  EXPECT_THROW(decode_tile(codec::encode(c).bytes, 0), codec::CodecError);
}

TEST(TileCodec, NonFiniteVoxelRefusedOnEncode) {
  VoxelRecord r;
  r.temperature_c = std::nanf("");
  r.voxel_size_m = 0.02f;
  EXPECT_THROW(encode_tile(std::vector<VoxelRecord>{r}, 0), codec::CodecError);
}

}  // namespace
}  // namespace thermolio::fusion
