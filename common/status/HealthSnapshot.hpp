#pragma once
// What the daemon reports about itself, once per health period: published on thermolio/health and
// returned (as JSON) by the `status` command.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "idl/thermolio.h"

namespace thermolio::status {

struct SensorStatus {
  std::string name;
  thermolio_msg_SensorState state = thermolio_msg_SENSOR_NOT_CONFIGURED;
  std::string detail;
  double rate_hz = 0;
  uint64_t received = 0;
  uint64_t dropped = 0;
  uint64_t malformed = 0;
  uint32_t reconnects = 0;
  double sync_offset_s = 0;
  double sync_drift_ppm = 0;
  double sync_residual_s = 0;
};

struct QueueStatus {
  std::string name;
  uint32_t depth = 0;
  uint32_t capacity = 0;
  uint64_t dropped = 0;

  // A source that can wait (a replay) should: more than half of this queue is waiting.
  bool more_than_half_full() const { return std::size_t(depth) * 2 > capacity; }
};

struct HealthSnapshot {
  std::string device_id;
  int64_t stamp_ns = 0;
  std::string site;
  std::string software_version;
  std::string config_hash;
  std::string state;  // idle, running, stopping
  double uptime_s = 0;
  double cpu_percent = 0;
  uint64_t rss_bytes = 0;
  uint64_t disk_free_bytes = 0;
  std::vector<SensorStatus> sensors;
  std::vector<QueueStatus> queues;
  thermolio_msg_LioStatus lio_status = thermolio_msg_LIO_NOT_STARTED;
};

std::string_view to_string(thermolio_msg_SensorState state);
std::string_view to_string(thermolio_msg_LioStatus status);

nlohmann::json to_json(const HealthSnapshot& health);
// Reads a received Health sample.
HealthSnapshot from_message(const thermolio_msg_Health& msg);

}  // namespace thermolio::status
