// Writes the seed corpus for fuzz_cloud_decoder: small valid messages (both methods, several attribute
// sets, a map tile with the voxel statistics) and the same Draco streams in the target's wrapped form
// ([selector byte][Draco stream]).
//   make_codec_seed_corpus tests/fuzz/codec/corpus
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/codec/CloudAttributes.hpp"
#include "common/codec/CloudContainer.hpp"
#include "common/codec/ThermalCloudCodec.hpp"
#include "tests/fuzz/SeedCorpus.hpp"
#include "tests/unit/common/codec/TestClouds.hpp"

int main(int argc, char** argv) {
  using namespace thermolio::codec;
  const std::optional<std::filesystem::path> corpus = thermolio::fuzz::seed_corpus_dir(argc, argv);
  if (!corpus) return 2;
  const std::string dir = corpus->string();
  int written = 0;
  auto write = [&](const std::string& name, const std::vector<std::uint8_t>& bytes) {
    thermolio::fuzz::write_seed_file(*corpus / name, bytes);
    ++written;
  };
  for (const bool keep_order : {false, true}) {
    for (const int mask : {0, 1, 7}) {
      const testing::WhichAttributes which{(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
      EncodeOptions o;
      o.keep_order = keep_order;
      const std::string name = std::string(keep_order ? "seq" : "kd") + "_attrs" + std::to_string(mask);
      const EncodedCloud e =
          encode(testing::random_cloud(24, 1000u + static_cast<unsigned>(mask), 3.0, which), o);
      write(name + ".tlcd", e.bytes);
      std::vector<std::uint8_t> wrapped{static_cast<std::uint8_t>(mask | (keep_order ? 0 : 0x08))};
      wrapped.insert(wrapped.end(), e.bytes.begin() + kContainerHeaderSize, e.bytes.end());
      write(name + ".wrapped", wrapped);
    }
  }
  // Two larger clouds, so that Draco's entropy coders run long enough to have state worth corrupting.
  for (const bool keep_order : {false, true}) {
    EncodeOptions o;
    o.keep_order = keep_order;
    write(std::string(keep_order ? "seq" : "kd") + "_structured.tlcd",
          encode(testing::structured_cloud(12), o).bytes);
  }
  write("empty.tlcd", encode(ThermalCloud{}).bytes);
  // A map tile: position, temperature and every voxel statistic (selector bit 4 in the wrapped form).
  for (const bool keep_order : {false, true}) {
    ThermalCloud tile = testing::random_cloud(24, 3000u, 3.0, {true, false, false});
    for (std::size_t i = 0; i < tile.size(); ++i) {
      const float t = tile.temperature_c[i];
      tile.temperature_std_c.push_back(0.1f * static_cast<float>(i % 5));
      tile.temperature_min_c.push_back(t - 0.5f);
      tile.temperature_max_c.push_back(t + 0.5f);
      tile.observations.push_back(static_cast<float>(1 + i * 7));
      tile.first_time_s.push_back(-60.0f + static_cast<float>(i));
      tile.last_time_s.push_back(-static_cast<float>(i % 4));
      tile.voxel_size_m.push_back(i % 4 == 0 ? 0.005f : 0.02f);
    }
    EncodeOptions o;
    o.keep_order = keep_order;
    const std::string name = std::string(keep_order ? "seq" : "kd") + "_voxels";
    const EncodedCloud e = encode(tile, o);
    write(name + ".tlcd", e.bytes);
    std::vector<std::uint8_t> wrapped{static_cast<std::uint8_t>(0x01 | 0x10 | (keep_order ? 0 : 0x08))};
    wrapped.insert(wrapped.end(), e.bytes.begin() + kContainerHeaderSize, e.bytes.end());
    write(name + ".wrapped", wrapped);
  }
  std::printf("wrote %d seeds to %s\n", written, dir.c_str());
  return 0;
}
