#include "daemon/calib/RecordedCamera.hpp"

#include "common/dds/TopicCatalogue.hpp"
#include "common/mcap/McapReader.hpp"
#include "common/recording/RawTopics.hpp"

namespace thermolio::daemon {

bool recording_has_thermal(const std::filesystem::path& mcap_file, const std::string& device_id) {
  try {
    const mcap::McapReader reader(mcap_file);
    return !recording::topic_channels(reader, dds::TopicId::RawThermal, device_id).empty();
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace thermolio::daemon
