#include "daemon/lio/RecordedLidarModel.hpp"

#include <set>

#include "common/dds/Cdr.hpp"
#include "common/dds/Message.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/mcap/McapReader.hpp"

namespace thermolio::daemon {

std::optional<std::string> recorded_lidar_model(const std::filesystem::path& mcap_file, const std::string& device_id) {
  try {
    const mcap::McapReader reader(mcap_file);
    std::set<uint16_t> lidar_channels;
    for (const auto& [id, channel] : reader.channels()) {
      if (channel.topic != dds::topic_spec(dds::TopicId::RawLidar).name) continue;
      const auto it = channel.metadata.find("device_id");
      if (!device_id.empty() && (it == channel.metadata.end() || it->second != device_id)) continue;
      lidar_channels.insert(id);
    }
    if (lidar_channels.empty()) return std::nullopt;
    auto cursor = reader.messages();
    while (const mcap::MessageView* m = cursor.next()) {
      if (!lidar_channels.count(m->channel_id)) continue;
      const std::span<const uint8_t> cdr(reinterpret_cast<const uint8_t*>(m->data.data()), m->data.size());
      const auto s = dds::decode_cdr<thermolio_msg_RawLidarPacket>(cdr, mcap_file.string());
      return std::string(dds::view(s->sensor_model));
    }
  } catch (const std::exception&) {
    // The replay source reports an unreadable file with its own message; here it only means "unknown".
  }
  return std::nullopt;
}

}  // namespace thermolio::daemon
