#include "common/recording/TopicChannels.hpp"

#include <algorithm>

#include "common/dds/Qos.hpp"
#include "idl/IdlText.hpp"

namespace thermolio::recording {
namespace {
mcap::ByteSpan as_bytes(std::string_view s) { return {reinterpret_cast<const std::byte*>(s.data()), s.size()}; }
}  // namespace

uint16_t TopicChannels::channel(const dds::TopicSpec& topic, const std::string& device_id) {
  const auto key = std::make_pair(std::string(topic.name), device_id);
  if (auto it = channels_.find(key); it != channels_.end()) return it->second;
  const std::string type(topic.type_name);
  auto schema = schemas_.find(type);
  if (schema == schemas_.end()) {
    // Foxglove and @mcap/core decode "cdr" messages with an "omgidl" schema: the IDL text plus the name
    // of the type within it.
    schema = schemas_.emplace(type, writer_->add_schema(type, "omgidl", as_bytes(idl::idl_text()))).first;
  }
  const uint16_t id = writer_->add_channel(schema->second, topic.name, "cdr",
                                           {{"device_id", device_id},
                                            {"dds_topic", std::string(topic.name)},
                                            {"qos", dds::describe(topic.qos)}});
  channels_.emplace(key, id);
  return id;
}

void TopicChannels::write(const dds::TopicSpec& topic, const std::string& device_id, int64_t log_time_ns,
                          int64_t publish_time_ns, std::span<const uint8_t> cdr) {
  const uint16_t id = channel(topic, device_id);
  writer_->write_message(id, sequence_[id]++, static_cast<uint64_t>(std::max<int64_t>(log_time_ns, 0)),
                         static_cast<uint64_t>(std::max<int64_t>(publish_time_ns, 0)),
                         {reinterpret_cast<const std::byte*>(cdr.data()), cdr.size()});
}

void TopicChannels::reset() {
  schemas_.clear();
  channels_.clear();
  sequence_.clear();
}

}  // namespace thermolio::recording
