// bench_thermal_map: the thermal voxel map's figures on a realistic surface.
//   bench_thermal_map [observations=6000000] [save_path=/tmp/bench_thermal_map.tlmap]
// Scene: a 20 m x 4 m wall (y = 5 m, range noise sigma 4 mm as a LiDAR sees it), hit at random points; a
// smooth temperature field (gradient + a warm patch) plus 0.3 degC camera noise; weights 0.2-1. At 2 cm
// that is 200 k voxels, each observed ~30 times. Then a 1 m x 1 m patch in stationary-fine mode (5 mm).
// Prints: add() rate (observations/s) for updates of existing voxels and for new voxels, memory per voxel,
// map_tile bytes per voxel (Draco) and encode/decode ms per tile, file bytes per voxel and save/load time.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "common/codec/ThermalCloudCodec.hpp"
#include "common/fusion/ThermalMapFile.hpp"
#include "common/fusion/ThermalVoxelMap.hpp"
#include "common/fusion/TileCodec.hpp"

namespace {

using namespace thermolio::fusion;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Sample {
  Eigen::Vector3f p;
  float t, w;
};

// Observations of the wall, generated before timing so the rate is the map's alone.
std::vector<Sample> wall_samples(std::size_t n, float x0, float width_m, float height_m, float noise_m,
                                 std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> ux(0.0f, width_m), uz(0.0f, height_m), uw(0.2f, 1.0f);
  std::normal_distribution<float> range(0.0f, noise_m), camera(0.0f, 0.3f);
  std::vector<Sample> out(n);
  for (Sample& s : out) {
    const float x = ux(rng), z = uz(rng);
    const float patch = std::exp(-((x - 12.0f) * (x - 12.0f) + (z - 2.0f) * (z - 2.0f)) / 0.5f);
    s.p = {x0 + x, 5.0f + range(rng), z};
    s.t = 18.0f + 0.2f * x + 6.0f * patch + camera(rng);
    s.w = uw(rng);
  }
  return out;
}

struct TileFigures {
  std::size_t tiles = 0, voxels = 0, bytes = 0;
  double encode_s = 0, decode_s = 0, max_position_error_m = 0;
};

TileFigures encode_all_tiles(ThermalVoxelMap& map, bool only_fine, const TileCodecConfig& codec = {}) {
  TileFigures f;
  for (const TileKey& k : map.take_changed_tiles()) {
    std::vector<VoxelRecord> v = map.tile_voxels(k);
    if (only_fine) std::erase_if(v, [](const VoxelRecord& r) { return r.voxel_size_m > 0.01f; });
    if (v.empty()) continue;
    const int64_t stamp = map.tile_stamp_ns(k);
    auto t0 = Clock::now();
    const std::vector<uint8_t> bytes = encode_tile(v, stamp, codec);
    f.encode_s += seconds_since(t0);
    t0 = Clock::now();
    const std::vector<VoxelRecord> d = decode_tile(bytes, stamp);
    f.decode_s += seconds_since(t0);
    ++f.tiles;
    f.voxels += v.size();
    f.bytes += bytes.size();
  }
  return f;
}

void print_tiles(const char* what, const TileFigures& f) {
  std::printf(
      "%s: %zu tiles, %zu voxels, %.2f B/voxel Draco (%.1f kB per tile), encode %.2f ms/tile (%.2f "
      "us/voxel), "
      "decode %.2f ms/tile\n",
      what, f.tiles, f.voxels, double(f.bytes) / f.voxels, f.bytes / 1024.0 / f.tiles,
      1e3 * f.encode_s / f.tiles, 1e6 * f.encode_s / f.voxels, 1e3 * f.decode_s / f.tiles);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 6'000'000;
  const std::string save_path = argc > 2 ? argv[2] : "/tmp/bench_thermal_map.tlmap";
  FusionConfig config;
  ThermalVoxelMap map(config, "bench");

  const std::vector<Sample> wall = wall_samples(n, 0.0f, 20.0f, 4.0f, 0.004f, 1);
  const int64_t t0_ns = 1'765'000'000'000'000'000LL;
  auto t0 = Clock::now();
  for (std::size_t i = 0; i < wall.size(); ++i) {
    map.add(wall[i].p, wall[i].t, wall[i].w, t0_ns + static_cast<int64_t>(i) * 10'000, false);
  }
  const double add_s = seconds_since(t0);
  std::printf("wall 20 x 4 m, 2 cm voxels: %zu observations -> %zu voxels in %zu tiles (%.1f obs/voxel)\n", n,
              map.voxel_count(), map.tile_count(), double(n) / map.voxel_count());
  std::printf("add(): %.2f M observations/s (mostly updates, random order over the wall: cache-cold)\n",
              n / add_s / 1e6);
  {
    // The same observations in a spatially coherent order (0.5 m strips, as successive frames sweep a
    // surface): the rate a fusion stage sees when consecutive points are neighbours.
    std::vector<Sample> ordered = wall;
    std::sort(ordered.begin(), ordered.end(), [](const Sample& a, const Sample& b) {
      const int sa = static_cast<int>(a.p.x() / 0.5f), sb = static_cast<int>(b.p.x() / 0.5f);
      return sa != sb ? sa < sb : a.p.z() < b.p.z();
    });
    ThermalVoxelMap coherent(config);
    t0 = Clock::now();
    for (std::size_t i = 0; i < ordered.size(); ++i) {
      coherent.add(ordered[i].p, ordered[i].t, ordered[i].w, t0_ns + static_cast<int64_t>(i) * 10'000, false);
    }
    std::printf("add(): %.2f M observations/s (same, spatially coherent order)\n",
                n / seconds_since(t0) / 1e6);
  }
  std::printf("memory: %.1f MB, %.1f B/voxel (voxel record 64 B + tables + tiles)\n",
              map.memory_bytes() / 1e6, double(map.memory_bytes()) / map.voxel_count());

  // New voxels only: one observation per voxel on a second wall.
  {
    ThermalVoxelMap fresh(config);
    std::vector<Sample> grid;
    for (int i = 0; i < 1000; ++i) {
      for (int j = 0; j < 200; ++j)
        grid.push_back({{0.02f * i + 0.01f, 5.0f, 0.02f * j + 0.01f}, 20.0f, 1.0f});
    }
    t0 = Clock::now();
    for (const Sample& s : grid) fresh.add(s.p, s.t, s.w, t0_ns, false);
    const double s = seconds_since(t0);
    std::printf("add(): %.2f M observations/s (every one a new voxel, %zu voxels)\n", grid.size() / s / 1e6,
                fresh.voxel_count());
  }

  // What each group of attributes costs on the wire (same tiles, the codec directly, same precisions).
  {
    std::size_t voxels = 0;
    std::array<std::size_t, 5> bytes{};
    for (const TileKey& k : map.tiles()) {
      const std::vector<VoxelRecord> v = map.tile_voxels(k);
      const int64_t stamp = map.tile_stamp_ns(k);
      thermolio::codec::ThermalCloud c;
      for (const VoxelRecord& r : v) {
        c.position_m.push_back({r.position_m.x(), r.position_m.y(), r.position_m.z()});
        c.temperature_c.push_back(r.temperature_c);
      }
      thermolio::codec::EncodeOptions o;
      o.position_precision_m = 0.001;
      o.temperature_precision_c = o.temperature_statistics_precision_c = 0.01;
      bytes[0] += thermolio::codec::encode(c, o).bytes.size();
      for (const VoxelRecord& r : v) {
        c.temperature_std_c.push_back(r.temperature_std_c);
        c.temperature_min_c.push_back(r.temperature_min_c);
        c.temperature_max_c.push_back(r.temperature_max_c);
      }
      bytes[1] += thermolio::codec::encode(c, o).bytes.size();
      for (const VoxelRecord& r : v) c.observations.push_back(static_cast<float>(r.observations));
      bytes[2] += thermolio::codec::encode(c, o).bytes.size();
      for (const VoxelRecord& r : v) {
        c.first_time_s.push_back(static_cast<float>((r.first_ns - stamp) * 1e-9));
        c.last_time_s.push_back(static_cast<float>((r.last_ns - stamp) * 1e-9));
      }
      bytes[3] += thermolio::codec::encode(c, o).bytes.size();
      for (const VoxelRecord& r : v) c.voxel_size_m.push_back(r.voxel_size_m);
      bytes[4] += thermolio::codec::encode(c, o).bytes.size();
      voxels += v.size();
    }
    std::printf(
        "map_tile B/voxel by attributes: position+temperature %.2f, +std/min/max %.2f, +observations %.2f, "
        "+first/last time %.2f, +voxel size %.2f\n",
        double(bytes[0]) / voxels, double(bytes[1]) / voxels, double(bytes[2]) / voxels,
        double(bytes[3]) / voxels, double(bytes[4]) / voxels);
  }
  {
    TileCodecConfig light;
    light.include_statistics = light.include_times = false;
    print_tiles("map_tile light (no statistics, no times), 2 cm wall", encode_all_tiles(map, false, light));
    // encode_all_tiles took the changed tiles; touch every tile again for the full encoding below.
    for (const TileKey& k : map.tiles()) {
      const VoxelRecord r = map.tile_voxels(k).front();
      map.add(r.position_m, r.temperature_c, 1e-6f, r.last_ns, false);
    }
  }
  print_tiles("map_tile, 2 cm wall", encode_all_tiles(map, false));

  // Stationary-fine patch: 1 x 1 m at 5 mm, ~10 observations per voxel.
  const std::vector<Sample> patch = wall_samples(400'000, 11.5f, 1.0f, 1.0f, 0.001f, 2);
  t0 = Clock::now();
  for (std::size_t i = 0; i < patch.size(); ++i)
    map.add(patch[i].p, patch[i].t, patch[i].w, t0_ns + 1'000'000'000LL, true);
  const double fine_s = seconds_since(t0);
  std::printf(
      "fine 1 x 1 m, 5 mm voxels: %.2f M observations/s, map now %zu voxels, %.1f B/voxel in memory\n",
      patch.size() / fine_s / 1e6, map.voxel_count(), double(map.memory_bytes()) / map.voxel_count());
  print_tiles("map_tile, 5 mm voxels only", encode_all_tiles(map, true));

  t0 = Clock::now();
  save_map(map, save_path);
  const double save_s = seconds_since(t0);
  const auto file_bytes = std::filesystem::file_size(save_path);
  t0 = Clock::now();
  const ThermalVoxelMap loaded = load_map(save_path);
  const double load_s = seconds_since(t0);
  std::printf("file: %.1f MB, %.1f B/voxel, save %.0f ms, load %.0f ms (%zu voxels)\n", file_bytes / 1e6,
              double(file_bytes) / map.voxel_count(), 1e3 * save_s, 1e3 * load_s, loaded.voxel_count());
  std::filesystem::remove(save_path);
  return 0;
}
