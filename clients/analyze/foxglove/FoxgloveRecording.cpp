#include "clients/analyze/foxglove/FoxgloveRecording.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "clients/analyze/foxglove/FoxgloveCdr.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/mcap/McapError.hpp"
#include "common/mcap/McapReader.hpp"
#include "common/mcap/McapWriter.hpp"

namespace thermolio::analyze::foxglove {

namespace {

mcap::ByteSpan bytes_of(std::string_view s) {
  return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

void require_input_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw BadInput(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw BadInput(path + ": is a folder, not a file");
}

// The rigs whose channels we convert, from the channels' device_id metadata (our recorders set it).
std::set<std::string> devices_of(const mcap::McapReader& reader) {
  std::set<std::string> devices;
  for (const auto& [id, channel] : reader.channels()) {
    const dds::TopicSpec* spec = dds::find_topic(channel.topic);
    if (spec == nullptr || spec->raw) continue;
    if (auto it = channel.metadata.find("device_id"); it != channel.metadata.end())
      devices.insert(it->second);
  }
  return devices;
}

// The output: the input's schemas and channels first, the Foxglove ones as they appear.
class OutputRecording {
 public:
  OutputRecording(const std::string& path, const mcap::McapReader& reader) {
    mcap::WriterOptions options;
    options.profile = reader.header().profile;
    options.library = "thermolio-analyze foxglove";
    options.fsync_on_chunk_close = false;  // a file made offline: one sync when it is closed is enough
    writer_.open(path, options);
    std::map<uint16_t, uint16_t> schema_ids;
    for (const auto& [id, schema] : reader.schemas()) {
      schema_ids[id] = writer_.add_schema(schema.name, schema.encoding, schema.data);
    }
    for (const auto& [id, channel] : reader.channels()) {
      const uint16_t schema = channel.schema_id == 0 ? 0 : schema_ids.at(channel.schema_id);
      channel_ids_[id] =
          writer_.add_channel(schema, channel.topic, channel.message_encoding, channel.metadata);
    }
  }

  void copy(const mcap::MessageView& m) {
    writer_.write_message(channel_ids_.at(m.channel_id), m.sequence, m.log_time_ns, m.publish_time_ns,
                          m.data);
  }

  void add(const FoxgloveOutput& out) {
    auto schema = foxglove_schemas_.find(out.schema_name);
    if (schema == foxglove_schemas_.end()) {
      schema = foxglove_schemas_
                   .emplace(out.schema_name,
                            writer_.add_schema(out.schema_name, kSchemaEncoding, bytes_of(schema_text())))
                   .first;
    }
    auto channel = foxglove_channels_.find(out.topic);
    if (channel == foxglove_channels_.end()) {
      mcap::StringMap metadata;
      // Not "device_id": on our channels that key promises a device_id member in every message.
      if (!out.device_id.empty()) metadata["device"] = out.device_id;
      channel =
          foxglove_channels_
              .emplace(out.topic, Channel{writer_.add_channel(schema->second, out.topic, "cdr", metadata), 0})
              .first;
    }
    writer_.write_message(channel->second.id, channel->second.sequence++, out.log_time_ns,
                          out.publish_time_ns,
                          {reinterpret_cast<const std::byte*>(out.cdr.data()), out.cdr.size()});
  }

  void close() { writer_.close(); }

 private:
  struct Channel {
    uint16_t id;
    uint32_t sequence;
  };
  mcap::McapWriter writer_;
  std::map<uint16_t, uint16_t> channel_ids_;  // input id -> output id
  std::map<std::string_view, uint16_t> foxglove_schemas_;
  std::map<std::string, Channel> foxglove_channels_;
};

RecordingConversion convert(const std::string& input_path, const std::string& output_path,
                            const FoxgloveConfig& config,
                            const std::function<void(const std::string&)>& progress, bool& output_created) {
  require_input_file(input_path);
  std::error_code ec;
  if (std::filesystem::exists(output_path, ec) && std::filesystem::equivalent(input_path, output_path, ec)) {
    throw BadInput(output_path + ": is the input itself; write the converted recording to another file");
  }
  std::optional<mcap::McapReader> reader;
  try {
    reader.emplace(input_path);
  } catch (const mcap::McapError& e) {
    throw BadInput(e.what());  // names the file and the offset
  }
  for (const auto& [id, schema] : reader->schemas()) {
    if (schema.name.starts_with("foxglove::")) {
      throw BadInput(input_path + ": already holds Foxglove channels (schema " + schema.name +
                     "); convert the original recording");
    }
  }
  RecordingConversion result;
  const std::set<std::string> devices = devices_of(*reader);
  result.devices.assign(devices.begin(), devices.end());
  result.device_prefix = devices.size() > 1;
  if (!reader->status().complete() && !reader->status().summary_error.empty()) {
    result.notes.push_back("no usable summary (" + reader->status().summary_error + "): read from the start");
  }

  output_created = true;
  OutputRecording output(output_path, *reader);
  FoxgloveConverter converter(config, Naming(result.device_prefix), [&](FoxgloveOutput&& out) {
    output.add(out);
    ++result.foxglove_messages;
  });
  const uint64_t total = reader->statistics().message_count;
  auto cursor = reader->messages();
  auto last_report = std::chrono::steady_clock::now();
  while (const mcap::MessageView* m = cursor.next()) {
    ++result.input_messages;
    output.copy(*m);
    const std::string& topic = reader->channels().at(m->channel_id).topic;
    converter.add(topic, {reinterpret_cast<const uint8_t*>(m->data.data()), m->data.size()}, m->log_time_ns,
                  m->publish_time_ns, input_path + " message " + std::to_string(result.input_messages));
    if (progress && std::chrono::steady_clock::now() - last_report > std::chrono::seconds(2)) {
      last_report = std::chrono::steady_clock::now();
      char line[200];
      if (total > 0) {
        std::snprintf(line, sizeof(line),
                      "converting %s: %.0f %% of %llu messages, %llu Foxglove messages added",
                      input_path.c_str(), 100.0 * double(result.input_messages) / double(total),
                      static_cast<unsigned long long>(total),
                      static_cast<unsigned long long>(result.foxglove_messages));
      } else {
        std::snprintf(line, sizeof(line), "converting %s: %llu messages, %llu Foxglove messages added",
                      input_path.c_str(), static_cast<unsigned long long>(result.input_messages),
                      static_cast<unsigned long long>(result.foxglove_messages));
      }
      progress(line);
    }
  }
  if (!cursor.error().empty()) {
    result.notes.push_back("the input stops early (" + cursor.error() +
                           "); converted the messages before that");
  }
  converter.finish();
  output.close();
  result.counts = converter.counts();
  return result;
}

}  // namespace

RecordingConversion convert_recording(const std::string& input_path, const std::string& output_path,
                                      const FoxgloveConfig& config,
                                      const std::function<void(const std::string&)>& progress) {
  bool output_created = false;
  try {
    return convert(input_path, output_path, config, progress, output_created);
  } catch (...) {
    // Half a conversion would look like a whole one (the writer closes it properly): no output at all.
    std::error_code ec;
    if (output_created) std::filesystem::remove(output_path, ec);
    throw;
  }
}

}  // namespace thermolio::analyze::foxglove
