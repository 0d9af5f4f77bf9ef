#pragma once
// Shared helpers of the MCAP unit tests: a scratch directory, a deterministic recording, file bytes.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "common/mcap/McapError.hpp"
#include "common/mcap/McapReader.hpp"
#include "common/mcap/McapWriter.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::mcap::test {

using thermolio::test::ScratchDir;

inline ByteVector read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> chars((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ByteVector out(chars.size());
  std::memcpy(out.data(), chars.data(), chars.size());
  return out;
}

inline void write_file(const std::filesystem::path& path, ByteSpan bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// Payload of message i on channel c: deterministic, partly compressible, size varying with i.
inline ByteVector payload(std::uint16_t channel, std::uint32_t i, std::size_t base_size = 200) {
  ByteVector data(base_size + (i * 37) % 300);
  std::mt19937 rng(channel * 100003u + i);
  for (std::size_t k = 0; k < data.size(); ++k) {
    data[k] = std::byte(static_cast<std::uint8_t>(k % 7 == 0 ? rng() : k));
  }
  return data;
}

struct Recorded {
  std::uint16_t channel_id;
  std::uint32_t sequence;
  std::uint64_t log_time_ns;
  ByteVector data;
};

// A recording like the daemon's: two channels, messages interleaved, flush() every flush_every messages
// (so every chunk holds exactly flush_every messages).
struct Recording {
  std::vector<Recorded> messages;
  std::uint32_t flush_every = 0;
};

inline Recording write_recording(const std::filesystem::path& path, Compression compression,
                                 std::uint32_t message_count, std::uint32_t flush_every) {
  WriterOptions options;
  options.compression = compression;
  options.fsync_on_chunk_close = false;  // tests need no durability; keeps them fast
  McapWriter writer;
  writer.open(path, options);
  const std::string schema_text = R"({"type":"object"})";
  const auto schema = writer.add_schema("thermolio.ThermalFrame", "jsonschema",
                                        std::as_bytes(std::span(schema_text.data(), schema_text.size())));
  const auto thermal = writer.add_channel(schema, "/thermal/frame", "json", {{"sensor", "boson640"}});
  const auto imu = writer.add_channel(0, "/imu", "x-thermolio-raw");
  Recording rec;
  rec.flush_every = flush_every;
  for (std::uint32_t i = 0; i < message_count; ++i) {
    const std::uint16_t channel = (i % 3 == 0) ? thermal : imu;
    Recorded m{channel, i, 1'700'000'000'000'000'000ull + i * 1'000'000ull, payload(channel, i)};
    writer.write_message(m.channel_id, m.sequence, m.log_time_ns, m.log_time_ns - 500, m.data);
    rec.messages.push_back(std::move(m));
    if (flush_every != 0 && (i + 1) % flush_every == 0) writer.flush();
  }
  writer.close();
  return rec;
}

inline std::vector<Recorded> read_all(const McapReader& reader, std::string* error = nullptr) {
  std::vector<Recorded> out;
  MessageCursor cursor = reader.messages();
  while (const MessageView* m = cursor.next()) {
    out.push_back({m->channel_id, m->sequence, m->log_time_ns, ByteVector(m->data.begin(), m->data.end())});
  }
  if (error != nullptr) *error = cursor.error();
  return out;
}

inline const char* name_of(Compression c) {
  switch (c) {
    case Compression::None:
      return "None";
    case Compression::Zstd:
      return "Zstd";
    case Compression::Lz4:
      return "Lz4";
  }
  return "?";
}

}  // namespace thermolio::mcap::test
