#include "clients/record/McapSink.hpp"

#include <spdlog/spdlog.h>

#include "common/mcap/McapError.hpp"
#include "common/util/Time.hpp"

namespace thermolio::record {
McapSink::McapSink(std::filesystem::path stem, mcap::WriterOptions options, SinkLimits limits)
    : stem_(std::move(stem)), options_(std::move(options)), limits_(limits) {
  open_next();
}

McapSink::~McapSink() { close(); }

void McapSink::open_next() {
  if (writer_.is_open()) {
    writer_.close();
    closed_bytes_ += writer_.bytes_written();  // after close: the part's summary and footer count too
  }
  char part[16];
  std::snprintf(part, sizeof(part), "-%03d.mcap", part_++);
  const std::filesystem::path path = stem_.string() + part;
  writer_ = mcap::McapWriter();
  writer_.open(path, options_);
  files_.push_back(path);
  channels_.reset();
  opened_ns_ = util::monotonic_ns();
  spdlog::info("recording to {}", path.string());
}

void McapSink::write(const dds::TopicSpec& topic, const std::string& device_id, int64_t log_time_ns,
                     int64_t publish_time_ns, std::span<const uint8_t> cdr) {
  const bool size_reached = limits_.split_size_bytes > 0 &&
                            writer_.bytes_written() + writer_.pending_bytes() + cdr.size() > limits_.split_size_bytes &&
                            writer_.statistics().message_count > 0;
  const bool time_reached =
      limits_.split_duration_ns > 0 && util::monotonic_ns() - opened_ns_ >= limits_.split_duration_ns;
  if (size_reached || time_reached) open_next();
  channels_.write(topic, device_id, log_time_ns, publish_time_ns, cdr);
  ++messages_;
}

void McapSink::flush() {
  if (writer_.is_open()) writer_.flush();
}

void McapSink::close() {
  if (!writer_.is_open()) return;
  try {
    writer_.close();
  } catch (const mcap::McapError& e) {
    spdlog::error("closing {}: {}", writer_.path().string(), e.what());
  }
  closed_bytes_ += writer_.bytes_written();  // what reached the file, summary and footer included
}

}  // namespace thermolio::record
