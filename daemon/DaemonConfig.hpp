#pragma once
// Everything tunable in thermolio-daemon, with defaults. Loaded from --config YAML through the schema in
// DaemonConfig.cpp; units are in the key names.
#include <cstdint>
#include <string>

#include "common/config/ConfigSchema.hpp"
#include "common/dds/Participant.hpp"

namespace thermolio::daemon {

struct DaemonConfig {
  std::string device_id;             // empty: the host name
  std::string site = "default";      // DDS partition this rig publishes in
  int64_t dds_domain_id = -1;        // -1: the domain of CYCLONEDDS_URI
  std::string dds_profile;           // empty: CYCLONEDDS_URI
  double health_period_s = 1.0;
  std::string output_directory = "out";
  std::string log_level = "info";
  std::string lidar_driver = "none";
  std::string camera_driver = "none";
  bool start_on_launch = false;      // start acquisition right away instead of waiting for `start`
  bool raw_publish = false;          // publish thermolio/raw/{lidar,imu,thermal}
  std::string replay_file;           // non-empty: replay this recording instead of the live sensors
  std::string replay_device_id;      // replay only this device's streams; empty: all
  double replay_rate = 1.0;          // 1: recorded speed; 0: as fast as possible
  bool replay_exit_when_done = false;  // shut down once the replay is delivered (batch reprocessing)

  // The schema binds the keys to the fields of *this: keep the config at a fixed address while it lives.
  config::ConfigSchema schema();
  dds::ParticipantConfig participant_config() const;
  // The effective device id (device_id, or the host name when empty).
  std::string resolved_device_id() const;
};

// A device id is what other programs type after --device: 1..64 of [A-Za-z0-9_.-].
bool is_valid_device_id(const std::string& id);

}  // namespace thermolio::daemon
