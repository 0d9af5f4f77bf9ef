#pragma once
// One stream of recording files (all devices, or one device): registers a schema per IDL type and a
// channel per (topic, device), and starts a new file when the size or duration limit is reached.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/dds/TopicCatalogue.hpp"
#include "common/mcap/McapWriter.hpp"
#include "common/recording/TopicChannels.hpp"

namespace thermolio::record {

struct SinkLimits {
  uint64_t split_size_bytes = 0;    // 0: never split by size
  int64_t split_duration_ns = 0;    // 0: never split by time
};

class McapSink {
 public:
  // `stem` is the file name without the part number and extension, e.g. "out/thermolio-rigA-20261213T1200Z".
  McapSink(std::filesystem::path stem, mcap::WriterOptions options, SinkLimits limits);
  ~McapSink();

  // Writes one CDR sample. Throws mcap::McapError on an I/O error (the file keeps what was flushed).
  void write(const dds::TopicSpec& topic, const std::string& device_id, int64_t log_time_ns, int64_t publish_time_ns,
             std::span<const uint8_t> cdr);
  void flush();
  // Writes summary and footer of the current file. Safe to call after a failure (best effort).
  void close();

  const std::vector<std::filesystem::path>& files() const { return files_; }
  uint64_t messages() const { return messages_; }
  uint64_t bytes() const { return closed_bytes_ + (writer_.is_open() ? writer_.bytes_written() : 0); }

 private:
  void open_next();

  std::filesystem::path stem_;
  mcap::WriterOptions options_;
  SinkLimits limits_;
  mcap::McapWriter writer_;
  int part_ = 0;
  int64_t opened_ns_ = 0;
  recording::TopicChannels channels_{writer_};
  std::vector<std::filesystem::path> files_;
  uint64_t messages_ = 0;
  uint64_t closed_bytes_ = 0;
};

}  // namespace thermolio::record
