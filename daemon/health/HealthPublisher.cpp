#include "daemon/health/HealthPublisher.hpp"

#include <vector>

namespace thermolio::daemon {

void HealthPublisher::publish(const status::HealthSnapshot& h) {
  std::vector<thermolio_msg_SensorHealth> sensors;
  sensors.reserve(h.sensors.size());
  for (const auto& s : h.sensors) {
    sensors.push_back({dds::borrow(s.name), s.state, dds::borrow(s.detail), s.rate_hz, s.received, s.dropped,
                       s.malformed, s.reconnects, s.sync_offset_s, s.sync_drift_ppm, s.sync_residual_s});
  }
  std::vector<thermolio_msg_QueueHealth> queues;
  queues.reserve(h.queues.size());
  for (const auto& q : h.queues) queues.push_back({dds::borrow(q.name), q.depth, q.capacity, q.dropped});

  thermolio_msg_Health msg{};
  msg.device_id = dds::borrow(h.device_id);
  msg.stamp_ns = h.stamp_ns;
  msg.site = dds::borrow(h.site);
  msg.software_version = dds::borrow(h.software_version);
  msg.config_hash = dds::borrow(h.config_hash);
  msg.state = dds::borrow(h.state);
  msg.uptime_s = h.uptime_s;
  msg.cpu_percent = h.cpu_percent;
  msg.rss_bytes = h.rss_bytes;
  msg.disk_free_bytes = h.disk_free_bytes;
  msg.sensors = dds::borrow_sequence<dds_sequence_thermolio_msg_SensorHealth>(std::span(sensors));
  msg.queues = dds::borrow_sequence<dds_sequence_thermolio_msg_QueueHealth>(std::span(queues));
  msg.lio_status = h.lio_status;
  writer_.write(msg, h.stamp_ns);
}

}  // namespace thermolio::daemon
