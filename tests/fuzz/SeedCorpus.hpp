#pragma once
// What the seed-corpus writers (make_seed_corpus.cpp beside each fuzz target) share: the corpus folder
// named on their command line, and writing one seed file.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

namespace thermolio::fuzz {

// The program's one argument, the corpus folder, created if missing; nullopt (the usage printed) otherwise.
inline std::optional<std::filesystem::path> seed_corpus_dir(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return std::nullopt;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes `bytes` (a contiguous container of a one-byte type: std::byte, uint8_t, char) as the file `path`.
template <typename Bytes>
void write_seed_file(const std::filesystem::path& path, const Bytes& bytes) {
  static_assert(sizeof(*bytes.data()) == 1);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace thermolio::fuzz
