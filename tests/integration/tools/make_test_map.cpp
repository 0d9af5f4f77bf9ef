// thermolio-test-make-map: a small thermal map of known content for the export/render integration test:
// a 3 x 2 m wall at y = 2 (15 degC) with a 0.4 m hot patch (35 degC) centred at x 1.5, z 1.0, 2 cm voxels.
// Writes it as a saved map (.tlmap) and as a recording of thermolio/map_tile messages in which every tile
// first appears at revision 1 with wrong temperatures (0 degC) and then at revision 2 with the right
// ones, so a reader must keep the newest revision; optionally also a recording with no map tiles.
//   thermolio-test-make-map --map MAP.tlmap --recording TILES.mcap [--no-tiles-recording OTHER.mcap]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <vector>

#include "common/dds/Cdr.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/fusion/FusionConfig.hpp"
#include "common/fusion/ThermalMapFile.hpp"
#include "common/fusion/ThermalVoxelMap.hpp"
#include "common/fusion/TileCodec.hpp"
#include "common/mcap/McapWriter.hpp"

using namespace thermolio;

namespace {

void write_tile(mcap::McapWriter& w, uint16_t channel, uint32_t seq, const fusion::TileKey& key,
                const std::vector<fusion::VoxelRecord>& voxels, uint64_t revision, int64_t stamp_ns) {
  const std::vector<uint8_t> draco = fusion::encode_tile(voxels, stamp_ns);
  const std::string device = "itest-rig", session = "itest";
  thermolio_msg_MapTile m{};
  m.device_id = dds::borrow(device);
  m.session_id = dds::borrow(session);
  m.tile_ix = key.ix;
  m.tile_iy = key.iy;
  m.tile_iz = key.iz;
  m.stamp_ns = stamp_ns;
  m.revision = revision;
  m.tile_size_m = 4.0f;
  m.voxel_size_m = 0.02f;
  m.voxel_count = static_cast<uint32_t>(voxels.size());
  m.draco = dds::borrow_sequence<dds_sequence_octet>(std::span(draco));
  const std::vector<uint8_t> cdr = dds::encode_cdr(m);
  w.write_message(channel, seq, static_cast<uint64_t>(stamp_ns), static_cast<uint64_t>(stamp_ns),
                  std::as_bytes(std::span(cdr)));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write a small thermal map of known content (integration tests)"};
  std::string map_path, recording_path, other_path;
  app.add_option("--map", map_path)->required();
  app.add_option("--recording", recording_path)->required();
  app.add_option("--no-tiles-recording", other_path);
  CLI11_PARSE(app, argc, argv);

  fusion::FusionConfig config;
  fusion::ThermalVoxelMap map(config, "itest");
  const int64_t t0 = 1'765'000'000'000'000'000;
  for (int i = 0; i < 150; ++i) {
    for (int k = 0; k < 100; ++k) {
      const float x = 0.01f + 0.02f * i, z = 0.01f + 0.02f * k;
      const bool hot = std::abs(x - 1.5f) < 0.2f && std::abs(z - 1.0f) < 0.2f;
      map.add({x, 2.0f, z}, hot ? 35.0f : 15.0f, 1.0f, t0 + (i * 100 + k) * 1000, false);
    }
  }
  fusion::save_map(map, map_path);

  mcap::McapWriter w;
  w.open(recording_path);
  const uint16_t channel =
      w.add_channel(0, dds::topic_spec(dds::TopicId::MapTile).name, "cdr", {{"device_id", "itest-rig"}});
  uint32_t seq = 0;
  const std::vector<fusion::TileKey> keys = map.take_changed_tiles();
  for (const auto& key : keys) {
    std::vector<fusion::VoxelRecord> wrong = map.tile_voxels(key);
    for (auto& v : wrong) v.temperature_c = v.temperature_min_c = v.temperature_max_c = 0.0f;
    write_tile(w, channel, ++seq, key, wrong, 1, t0 + 1'000'000'000);
  }
  for (const auto& key : keys)
    write_tile(w, channel, ++seq, key, map.tile_voxels(key), 2, t0 + 2'000'000'000);
  w.close();

  if (!other_path.empty()) {
    mcap::McapWriter o;
    o.open(other_path);
    const uint16_t c = o.add_channel(0, dds::topic_spec(dds::TopicId::Health).name, "cdr");
    const std::vector<std::byte> junk(16);
    o.write_message(c, 1, static_cast<uint64_t>(t0), static_cast<uint64_t>(t0), junk);
    o.close();
  }
  std::printf("%zu voxels in %zu tiles\n", map.voxel_count(), keys.size());
  return 0;
}
