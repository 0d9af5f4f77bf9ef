// Writes the small seed corpus of fuzz_mcap_reader (committed in corpus/): tiny files for each
// compression, with and without summary, cut off mid-chunk, and an empty one.
// Usage: fuzz_mcap_make_seeds OUT_DIR
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "common/mcap/McapWriter.hpp"
#include "tests/fuzz/SeedCorpus.hpp"

using namespace thermolio::mcap;

namespace {

void write_seed(const std::filesystem::path& path, Compression compression, int messages) {
  WriterOptions options;
  options.compression = compression;
  options.fsync_on_chunk_close = false;
  McapWriter writer;
  writer.open(path, options);
  const std::string schema = "{}";
  const auto sid =
      writer.add_schema("s", "jsonschema", std::as_bytes(std::span(schema.data(), schema.size())));
  const auto a = writer.add_channel(sid, "/a", "json", {{"k", "v"}});
  const auto b = writer.add_channel(0, "/b", "x-raw");
  for (int i = 0; i < messages; ++i) {
    const std::string payload = "{\"i\":" + std::to_string(i) + "}";
    writer.write_message(i % 2 ? a : b, static_cast<std::uint32_t>(i), 100 + i, 100 + i,
                         std::as_bytes(std::span(payload.data(), payload.size())));
    if (i % 3 == 2) writer.flush();
  }
  writer.close();
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<std::filesystem::path> corpus = thermolio::fuzz::seed_corpus_dir(argc, argv);
  if (!corpus) return 2;
  const std::filesystem::path& dir = *corpus;
  write_seed(dir / "none.mcap", Compression::None, 7);
  write_seed(dir / "zstd.mcap", Compression::Zstd, 7);
  write_seed(dir / "lz4.mcap", Compression::Lz4, 7);
  write_seed(dir / "empty.mcap", Compression::Zstd, 0);
  // Cut a copy of the zstd seed in its last chunk: exercises the linear scan.
  std::ifstream in(dir / "zstd.mcap", std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.resize(bytes.size() * 2 / 3);
  thermolio::fuzz::write_seed_file(dir / "zstd-truncated.mcap", bytes);
  return 0;
}
