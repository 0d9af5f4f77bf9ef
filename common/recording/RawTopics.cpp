#include "common/recording/RawTopics.hpp"

#include <stdexcept>

namespace thermolio::recording {

bool device_matches(const mcap::Channel& channel, const std::string& device_id) {
  if (device_id.empty()) return true;
  const auto it = channel.metadata.find("device_id");
  return it != channel.metadata.end() && it->second == device_id;
}

std::set<std::uint16_t> topic_channels(const mcap::McapReader& reader, dds::TopicId topic,
                                       const std::string& device_id) {
  const std::string_view name = dds::topic_spec(topic).name;
  std::set<std::uint16_t> ids;
  for (const auto& [id, channel] : reader.channels()) {
    if (channel.topic == name && device_matches(channel, device_id)) ids.insert(id);
  }
  return ids;
}

std::optional<std::string> several_devices(const mcap::McapReader& reader,
                                           const std::set<std::uint16_t>& channels,
                                           const std::string& device_id) {
  if (!device_id.empty()) return std::nullopt;
  std::set<std::string> devices;
  for (const auto& [id, channel] : reader.channels()) {
    if (!channels.count(id)) continue;
    const auto it = channel.metadata.find("device_id");
    devices.insert(it == channel.metadata.end() || it->second.empty() ? "(no device_id)" : it->second);
  }
  if (devices.size() < 2) return std::nullopt;
  std::string out = std::to_string(devices.size()) + " devices:";
  for (const auto& d : devices) out += (out.back() == ':' ? " " : ", ") + d;
  return out;
}

std::span<const std::uint8_t> message_bytes(const mcap::MessageView& message) {
  return {reinterpret_cast<const std::uint8_t*>(message.data.data()), message.data.size()};
}

RawThermalView decode_raw_thermal(std::span<const std::uint8_t> cdr, const std::string& what) {
  RawThermalView v{dds::decode_cdr<thermolio_msg_RawThermalFrame>(cdr, what), {}, 0, 0};
  v.pixels = dds::elements(v.sample->pixels);
  v.width = v.sample->width;
  v.height = v.sample->height;
  if (v.width == 0 || v.height == 0 || v.width > kMaxRecordedImageSidePx ||
      v.height > kMaxRecordedImageSidePx || std::uint64_t(v.width) * v.height != v.pixels.size()) {
    throw std::invalid_argument(what + ": " + std::to_string(v.width) + "x" + std::to_string(v.height) +
                                " frame with " + std::to_string(v.pixels.size()) + " pixels");
  }
  return v;
}

}  // namespace thermolio::recording
