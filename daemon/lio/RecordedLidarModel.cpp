#include "daemon/lio/RecordedLidarModel.hpp"

#include <set>

#include "common/dds/Cdr.hpp"
#include "common/dds/Message.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/mcap/McapReader.hpp"
#include "common/recording/RawTopics.hpp"

namespace thermolio::daemon {

std::optional<std::string> recorded_lidar_model(const std::filesystem::path& mcap_file, const std::string& device_id) {
  try {
    const mcap::McapReader reader(mcap_file);
    const std::set<uint16_t> lidar_channels = recording::topic_channels(reader, dds::TopicId::RawLidar, device_id);
    if (lidar_channels.empty()) return std::nullopt;
    auto cursor = reader.messages();
    while (const mcap::MessageView* m = cursor.next()) {
      if (!lidar_channels.count(m->channel_id)) continue;
      const auto s = dds::decode_cdr<thermolio_msg_RawLidarPacket>(recording::message_bytes(*m), mcap_file.string());
      return std::string(dds::view(s->sensor_model));
    }
  } catch (const std::exception&) {
    // The replay source reports an unreadable file with its own message; here it only means "unknown".
  }
  return std::nullopt;
}

}  // namespace thermolio::daemon
