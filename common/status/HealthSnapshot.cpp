#include "common/status/HealthSnapshot.hpp"

#include <nlohmann/json.hpp>

#include "common/dds/Message.hpp"

namespace thermolio::status {

std::string_view to_string(thermolio_msg_SensorState state) {
  switch (state) {
    case thermolio_msg_SENSOR_NOT_CONFIGURED: return "not configured";
    case thermolio_msg_SENSOR_SEARCHING: return "searching";
    case thermolio_msg_SENSOR_CONNECTING: return "connecting";
    case thermolio_msg_SENSOR_CONNECTED: return "connected";
    case thermolio_msg_SENSOR_LOST: return "lost";
    case thermolio_msg_SENSOR_STREAMING: return "streaming";
    case thermolio_msg_SENSOR_STALLED: return "stalled";
    case thermolio_msg_SENSOR_ERROR: return "error";
  }
  return "invalid";
}

std::string_view to_string(thermolio_msg_LioStatus status) {
  switch (status) {
    case thermolio_msg_LIO_NOT_STARTED: return "not started";
    case thermolio_msg_LIO_INITIALISING: return "initialising";
    case thermolio_msg_LIO_TRACKING: return "tracking";
    case thermolio_msg_LIO_DEGENERATE: return "degenerate";
    case thermolio_msg_LIO_DIVERGED: return "diverged";
    case thermolio_msg_LIO_REPLAYING: return "replaying";
  }
  return "invalid";
}

nlohmann::json to_json(const HealthSnapshot& h) {
  nlohmann::json sensors = nlohmann::json::array();
  for (const auto& s : h.sensors) {
    sensors.push_back({{"name", s.name}, {"state", to_string(s.state)}, {"detail", s.detail}, {"rate_hz", s.rate_hz},
                       {"received", s.received}, {"dropped", s.dropped}, {"malformed", s.malformed},
                       {"reconnects", s.reconnects}, {"sync_offset_s", s.sync_offset_s},
                       {"sync_drift_ppm", s.sync_drift_ppm}, {"sync_residual_s", s.sync_residual_s}});
  }
  nlohmann::json queues = nlohmann::json::array();
  for (const auto& q : h.queues) {
    queues.push_back({{"name", q.name}, {"depth", q.depth}, {"capacity", q.capacity}, {"dropped", q.dropped}});
  }
  return {{"device_id", h.device_id},       {"stamp_ns", h.stamp_ns},
          {"site", h.site},                 {"software_version", h.software_version},
          {"config_hash", h.config_hash},   {"state", h.state},
          {"uptime_s", h.uptime_s},         {"cpu_percent", h.cpu_percent},
          {"rss_bytes", h.rss_bytes},       {"disk_free_bytes", h.disk_free_bytes},
          {"sensors", sensors},             {"queues", queues},
          {"lio_status", to_string(h.lio_status)}};
}

HealthSnapshot from_message(const thermolio_msg_Health& m) {
  HealthSnapshot h;
  h.device_id = dds::view(m.device_id);
  h.stamp_ns = m.stamp_ns;
  h.site = dds::view(m.site);
  h.software_version = dds::view(m.software_version);
  h.config_hash = dds::view(m.config_hash);
  h.state = dds::view(m.state);
  h.uptime_s = m.uptime_s;
  h.cpu_percent = m.cpu_percent;
  h.rss_bytes = m.rss_bytes;
  h.disk_free_bytes = m.disk_free_bytes;
  for (const auto& s : dds::elements(m.sensors)) {
    h.sensors.push_back({std::string(dds::view(s.name)), s.state, std::string(dds::view(s.detail)), s.rate_hz,
                         s.received, s.dropped, s.malformed, s.reconnects, s.sync_offset_s, s.sync_drift_ppm,
                         s.sync_residual_s});
  }
  for (const auto& q : dds::elements(m.queues)) {
    h.queues.push_back({std::string(dds::view(q.name)), q.depth, q.capacity, q.dropped});
  }
  h.lio_status = m.lio_status;
  return h;
}

}  // namespace thermolio::status
