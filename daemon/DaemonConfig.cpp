#include "daemon/DaemonConfig.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>

#include "common/util/Logging.hpp"

namespace thermolio::daemon {

bool is_valid_device_id(const std::string& id) {
  return !id.empty() && id.size() <= 64 && std::all_of(id.begin(), id.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
}

config::ConfigSchema DaemonConfig::schema() {
  config::ConfigSchema s;
  s.add_string_checked("device_id", &device_id, "Rig name used as the DDS key of every sample; empty: host name",
                       "empty or 1..64 of A-Z a-z 0-9 _ . -",
                       [](const std::string& v) { return v.empty() || is_valid_device_id(v); });
  s.add_string_checked("site", &site, "DDS partition of the site this rig works on", "1..64 of A-Z a-z 0-9 _ . -",
                       is_valid_device_id);
  s.add_int("dds.domain_id", &dds_domain_id, -1, 232, "DDS domain id; -1: the domain of CYCLONEDDS_URI");
  s.add_string("dds.profile", &dds_profile, "Cyclone DDS XML profile (deploy/cyclonedds/*.xml); empty: CYCLONEDDS_URI");
  s.add_double("health.period_s", &health_period_s, 0.1, 60.0, "Period of the Health topic in seconds", true);
  s.add_string_checked("output.directory", &output_directory, "Folder for saved trajectories, maps and reports",
                       "a non-empty path", [](const std::string& v) { return !v.empty(); });
  s.add_string("log.level", &log_level, "Log level", true, {"trace", "debug", "info", "warn", "error"});
  s.add_string("sensors.lidar.driver", &lidar_driver, "LiDAR driver (none until a driver is configured)", false,
               {"none"});
  s.add_string("sensors.camera.driver", &camera_driver, "Thermal camera driver (none until one is configured)",
               false, {"none"});
  s.add_bool("pipeline.start_on_launch", &start_on_launch, "Start acquisition at launch instead of on `start`");
  s.add_bool("raw.publish", &raw_publish, "Publish the sensor streams on raw/lidar, raw/imu, raw/thermal (lossless)");
  s.add_string("replay.file", &replay_file,
               "MCAP recording with raw topics to use as the sensor source instead of the drivers (--replay)");
  s.add_string_checked("replay.device_id", &replay_device_id, "Replay only this device's streams; empty: all",
                       "empty or 1..64 of A-Z a-z 0-9 _ . -",
                       [](const std::string& v) { return v.empty() || is_valid_device_id(v); });
  s.add_double("replay.rate", &replay_rate, 0.0, 1000.0, "Replay speed: 1 = as recorded, 0 = as fast as possible");
  s.add_bool("replay.exit_when_done", &replay_exit_when_done, "Shut down when the replay has been delivered");
  return s;
}

dds::ParticipantConfig DaemonConfig::participant_config() const {
  dds::ParticipantConfig pc;
  if (dds_domain_id >= 0) pc.domain_id = static_cast<uint32_t>(dds_domain_id);
  pc.profile_path = dds_profile;
  pc.partitions = {site};
  return pc;
}

std::string DaemonConfig::resolved_device_id() const {
  if (!device_id.empty()) return device_id;
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) return "thermolio";
  std::string id(host);
  std::replace_if(id.begin(), id.end(), [](unsigned char c) { return !(std::isalnum(c) || c == '-' || c == '_'); }, '-');
  return is_valid_device_id(id) ? id : "thermolio";
}

}  // namespace thermolio::daemon
