// Writes the files that mcap_independent_reader checks with @mcap/core, and expected.json describing them:
//   none.mcap zstd.mcap lz4.mcap     complete files, N messages on two channels, flushed every 25 messages
//   crashed.mcap                     zstd.mcap cut off in the middle of a chunk, as after a crash
//   recovered.mcap                   crashed.mcap through recover()
// Usage: mcap_write_fixture OUT_DIR [N]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "common/mcap/McapReader.hpp"
#include "common/mcap/McapWriter.hpp"
#include "common/mcap/Recovery.hpp"

namespace {

using namespace thermolio::mcap;

struct Expected {
  bool complete = true;
  std::map<std::string, std::uint64_t> topics;
};

ByteSpan text_bytes(const std::string& s) { return std::as_bytes(std::span(s.data(), s.size())); }

Expected write_file(const std::filesystem::path& path, Compression compression, std::uint32_t n) {
  WriterOptions options;
  options.compression = compression;
  options.fsync_on_chunk_close = false;
  McapWriter writer;
  writer.open(path, options);
  const auto thermal_schema = writer.add_schema("thermolio.ThermalFrame", "jsonschema",
                                                text_bytes(R"({"type":"object","properties":{"t_mk":{}}})"));
  const auto cloud_schema =
      writer.add_schema("thermolio.PointCloud", "jsonschema", text_bytes(R"({"type":"object"})"));
  const auto thermal = writer.add_channel(thermal_schema, "/thermal/frame", "json", {{"sensor", "boson640"}});
  const auto cloud = writer.add_channel(cloud_schema, "/lidar/points", "json");
  Expected e;
  for (std::uint32_t i = 0; i < n; ++i) {
    const bool is_thermal = i % 4 != 0;
    std::string json =
        R"({"seq":)" + std::to_string(i) + R"(,"pad":")" + std::string(100 + i % 200, 'x') + "\"}";
    const std::uint64_t t = 1'700'000'000'000'000'000ull + i * 10'000'000ull;
    writer.write_message(is_thermal ? thermal : cloud, i, t, t, text_bytes(json));
    ++e.topics[is_thermal ? "/thermal/frame" : "/lidar/points"];
    if (i % 25 == 24) writer.flush();
  }
  writer.close();
  return e;
}

void write_json(const std::filesystem::path& path, const std::map<std::string, Expected>& files) {
  std::ofstream out(path);
  out << "{\n";
  bool first_file = true;
  for (const auto& [name, e] : files) {
    out << (first_file ? "" : ",\n") << "  \"" << name
        << "\": {\"complete\": " << (e.complete ? "true" : "false") << ", \"topics\": {";
    bool first_topic = true;
    for (const auto& [topic, count] : e.topics) {
      out << (first_topic ? "" : ", ") << "\"" << topic << "\": " << count;
      first_topic = false;
    }
    out << "}}";
    first_file = false;
  }
  out << "\n}\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR [N]\n", argv[0]);
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    const std::uint32_t n = argc > 2 ? static_cast<std::uint32_t>(std::strtoul(argv[2], nullptr, 10)) : 300;
    std::filesystem::create_directories(dir);
    std::map<std::string, Expected> files;
    files["none.mcap"] = write_file(dir / "none.mcap", Compression::None, n);
    files["lz4.mcap"] = write_file(dir / "lz4.mcap", Compression::Lz4, n);
    files["zstd.mcap"] = write_file(dir / "zstd.mcap", Compression::Zstd, n);

    // Crash in the middle of writing the second-to-last chunk: keep what precedes it plus half of it.
    const McapReader zstd(dir / "zstd.mcap");
    const auto& chunks = zstd.chunk_indexes();
    if (chunks.size() < 3) throw std::runtime_error("need at least 3 chunks; raise N");
    const ChunkIndex& cut_chunk = chunks[chunks.size() - 2];
    std::ifstream in(dir / "zstd.mcap", std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes.resize(cut_chunk.chunk_start_offset + cut_chunk.chunk_length / 2);
    std::ofstream(dir / "crashed.mcap", std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));

    Expected crashed;
    crashed.complete = false;
    MessageCursor cursor = zstd.messages();
    while (const MessageView* m = cursor.next()) {
      // Messages of the whole chunks before the cut: the writer's chunks are in log-time order.
      if (m->log_time_ns >= cut_chunk.message_start_time_ns) break;
      ++crashed.topics[zstd.channels().at(m->channel_id).topic];
    }
    files["crashed.mcap"] = crashed;
    recover(dir / "crashed.mcap", dir / "recovered.mcap");
    Expected recovered = crashed;
    recovered.complete = true;
    files["recovered.mcap"] = recovered;
    write_json(dir / "expected.json", files);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mcap_write_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
