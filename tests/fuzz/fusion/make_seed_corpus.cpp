// Writes the seed corpus for fuzz_map_file: small valid map files (empty, coarse and fine voxels across
// tiles with negative indices, two sessions).
//   fuzz_map_file_make_seeds tests/fuzz/fusion/corpus
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "common/fusion/ThermalMapFile.hpp"
#include "tests/fuzz/SeedCorpus.hpp"

int main(int argc, char** argv) {
  using namespace thermolio::fusion;
  const std::optional<std::filesystem::path> corpus = thermolio::fuzz::seed_corpus_dir(argc, argv);
  if (!corpus) return 2;
  const std::string dir = corpus->string();
  FusionConfig config;
  config.max_voxels = 10000;
  save_map(ThermalVoxelMap(config, ""), dir + "/empty.tlmap");

  ThermalVoxelMap small(config, "seed");
  for (int i = 0; i < 6; ++i) small.add({-0.03f * i, 0.01f, 4.01f}, 20.0f + i, 0.5f, 1000 + i, i % 2 == 0);
  small.add({-0.03f, 0.01f, 4.01f}, 25.0f, 1.0f, 2000, false);
  save_map(small, dir + "/small.tlmap");

  ThermalVoxelMap sessions(config, "monday");
  for (int i = 0; i < 12; ++i) sessions.add({1.0f * i - 6.0f, -2.0f, 0.5f}, 30.0f, 1.0f, i, false);
  sessions.take_changed_tiles();
  sessions.begin_session("tuesday");
  for (int i = 0; i < 12; ++i) sessions.add({1.0f * i - 6.0f, -2.0f, 0.5f}, 31.0f, 0.5f, 100 + i, true);
  save_map(sessions, dir + "/sessions.tlmap");
  std::printf("wrote 3 seeds to %s\n", dir.c_str());
  return 0;
}
