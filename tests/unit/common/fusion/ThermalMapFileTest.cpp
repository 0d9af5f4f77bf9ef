// ThermalMapFile: a saved map loads back bit for bit; truncated, corrupted and foreign files are refused
// with a message naming the file and an offset.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <vector>

#include "common/fusion/ThermalMapFile.hpp"

namespace thermolio::fusion {
namespace {

namespace fs = std::filesystem;

fs::path temp_path(const std::string& name) {
  return fs::temp_directory_path() / ("thermolio-mapfile-" + std::to_string(::getpid()) + "-" + name);
}

std::vector<uint8_t> read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

ThermalVoxelMap sample_map() {
  FusionConfig c;
  c.max_voxels = 50000;
  ThermalVoxelMap map(c, "first");
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(-5.0f, 5.0f), t(15.0f, 45.0f), w(0.1f, 1.0f);
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3f p(u(rng), u(rng), 0.3f * u(rng));
    map.add(p, t(rng), w(rng), 1'700'000'000'000'000'000LL + i * 1000, i % 5 == 0);
    map.add(p + Eigen::Vector3f(0.001f, 0, 0), t(rng), w(rng), 1'700'000'000'000'000'000LL + i * 1000 + 7,
            i % 5 == 0);
  }
  map.take_changed_tiles();
  map.begin_session("second, with a comma and ünïcode");
  for (int i = 0; i < 500; ++i)
    map.add({u(rng), u(rng), 0.0f}, t(rng), w(rng), 1'800'000'000'000'000'000LL + i, false);
  map.add({0, 0, 0}, std::numeric_limits<float>::quiet_NaN(), 1, 0, false);  // counted as invalid
  return map;
}

void expect_same_state(const ThermalVoxelMap& a, const ThermalVoxelMap& b) {
  EXPECT_EQ(a.sessions(), b.sessions());
  EXPECT_EQ(a.current_session(), b.current_session());
  EXPECT_EQ(a.voxel_count(), b.voxel_count());
  EXPECT_EQ(a.refused(), b.refused());
  EXPECT_EQ(a.invalid(), b.invalid());
  ASSERT_EQ(a.tiles(), b.tiles());
  for (const TileKey& k : a.tiles()) {
    EXPECT_EQ(a.tile_revision(k), b.tile_revision(k));
    EXPECT_EQ(a.tile_stamp_ns(k), b.tile_stamp_ns(k));
  }
  // Exact: every stored field of every voxel, bit for bit (order within a tile may differ).
  auto collect = [](const ThermalVoxelMap& m) {
    std::map<std::pair<TileKey, uint64_t>, ThermalVoxelMap::StoredVoxel> out;
    m.visit_stored(
        [&](const ThermalVoxelMap::StoredTile& t, std::span<const ThermalVoxelMap::StoredVoxel* const> v) {
          for (const auto* p : v) out[{t.key, p->key}] = *p;
        });
    return out;
  };
  const auto va = collect(a), vb = collect(b);
  ASSERT_EQ(va.size(), vb.size());
  for (const auto& [key, x] : va) {
    const auto it = vb.find(key);
    ASSERT_NE(it, vb.end());
    EXPECT_EQ(std::memcmp(&x.offset_m, &it->second.offset_m, sizeof(x.offset_m)), 0);
    EXPECT_EQ(std::bit_cast<uint32_t>(x.weight_sum), std::bit_cast<uint32_t>(it->second.weight_sum));
    EXPECT_EQ(std::bit_cast<uint32_t>(x.mean_c), std::bit_cast<uint32_t>(it->second.mean_c));
    EXPECT_EQ(std::bit_cast<uint32_t>(x.m2), std::bit_cast<uint32_t>(it->second.m2));
    EXPECT_EQ(x.min_c, it->second.min_c);
    EXPECT_EQ(x.max_c, it->second.max_c);
    EXPECT_EQ(x.observations, it->second.observations);
    EXPECT_EQ(x.session_index, it->second.session_index);
    EXPECT_EQ(x.first_ns, it->second.first_ns);
    EXPECT_EQ(x.last_ns, it->second.last_ns);
  }
}

TEST(ThermalMapFile, RoundTripIsExact) {
  const ThermalVoxelMap map = sample_map();
  const fs::path path = temp_path("roundtrip.tlmap");
  save_map(map, path.string());
  ThermalVoxelMap loaded = load_map(path.string());
  expect_same_state(map, loaded);
  EXPECT_DOUBLE_EQ(loaded.config().voxel_size_m, map.config().voxel_size_m);
  EXPECT_DOUBLE_EQ(loaded.config().tile_size_m, map.config().tile_size_m);
  EXPECT_EQ(loaded.config().max_voxels, map.config().max_voxels);
  // Every tile is reported changed, and revisions continue.
  const std::vector<TileKey> changed = loaded.take_changed_tiles();
  EXPECT_EQ(changed, map.tiles());
  EXPECT_EQ(loaded.tile_revision(changed.front()), map.tile_revision(changed.front()) + 1);
  // The loaded map keeps accumulating into the same voxels.
  const VoxelRecord r = map.all_voxels().front();
  const std::size_t before = loaded.voxel_count();
  ASSERT_TRUE(loaded.add(r.position_m, 20, 1, 0, r.voxel_size_m < 0.01f));
  EXPECT_EQ(loaded.voxel_count(), before);
  // Saving the loaded map gives the same bytes (no hidden state lost or invented).
  const fs::path again = temp_path("again.tlmap");
  save_map(load_map(path.string()), again.string());
  EXPECT_EQ(read_all(path), read_all(again));
  fs::remove(path);
  fs::remove(again);
}

TEST(ThermalMapFile, EmptyMapRoundTrips) {
  const ThermalVoxelMap map(FusionConfig{}, "");
  const fs::path path = temp_path("empty.tlmap");
  save_map(map, path.string());
  const ThermalVoxelMap loaded = load_map(path.string());
  EXPECT_EQ(loaded.voxel_count(), 0u);
  EXPECT_EQ(loaded.sessions(), std::vector<std::string>{""});
  fs::remove(path);
}

TEST(ThermalMapFile, SaveIsAtomicAndLeavesNoTemporary) {
  const fs::path dir = temp_path("dir");
  fs::create_directories(dir);
  const fs::path path = dir / "map.tlmap";
  save_map(sample_map(), path.string());
  save_map(ThermalVoxelMap(FusionConfig{}), path.string());  // replaces it
  EXPECT_EQ(load_map(path.string()).voxel_count(), 0u);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  // A folder that does not exist: an error naming the path, nothing written.
  EXPECT_THROW(save_map(ThermalVoxelMap(FusionConfig{}), (dir / "missing" / "map.tlmap").string()),
               std::runtime_error);
  fs::remove_all(dir);
}

std::string load_error(const std::vector<uint8_t>& bytes) {
  try {
    load_map_from_bytes(bytes, "test.tlmap");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ThermalMapFile, EveryTruncationIsRefusedWithFileAndOffset) {
  const fs::path path = temp_path("trunc.tlmap");
  FusionConfig c;
  ThermalVoxelMap map(c, "s");
  for (int i = 0; i < 20; ++i) map.add({0.05f * i, 0, 0}, 20, 1, i, false);
  save_map(map, path.string());
  const std::vector<uint8_t> good = read_all(path);
  for (std::size_t n = 0; n < good.size(); ++n) {
    const std::string e = load_error(std::vector<uint8_t>(good.begin(), good.begin() + static_cast<long>(n)));
    ASSERT_FALSE(e.empty()) << "truncated to " << n << " bytes was accepted";
    EXPECT_EQ(e.rfind("test.tlmap: offset ", 0), 0u) << e;
  }
  // Through load_map too, naming the path.
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(good.data()), 100);
  try {
    load_map(path.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ": offset"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  fs::remove(path);
  EXPECT_THROW(load_map(path.string()), std::runtime_error);  // missing file
}

TEST(ThermalMapFile, EveryFlippedByteIsRefused) {
  const fs::path path = temp_path("flip.tlmap");
  ThermalVoxelMap map(FusionConfig{}, "s");
  for (int i = 0; i < 10; ++i) map.add({0.05f * i, -3.0f, 0}, 20 + i, 1, i, i % 2 == 0);
  save_map(map, path.string());
  const std::vector<uint8_t> good = read_all(path);
  fs::remove(path);
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::vector<uint8_t> bad = good;
    bad[i] ^= 0x20;
    const std::string e = load_error(bad);
    ASSERT_FALSE(e.empty()) << "flipped byte " << i << " was accepted";
    EXPECT_EQ(e.rfind("test.tlmap: offset ", 0), 0u) << e;
  }
  // Trailing bytes, foreign files.
  std::vector<uint8_t> longer = good;
  longer.push_back(0);
  EXPECT_NE(load_error(longer).find("after the last section"), std::string::npos);
  EXPECT_NE(load_error({'P', 'K', 3, 4}).find("TLMAP"), std::string::npos);
  EXPECT_NE(load_error({}).find("offset 0"), std::string::npos);
}

}  // namespace
}  // namespace thermolio::fusion
