#include "daemon/drivers/lidar/LivoxDriverConfig.hpp"

#include <arpa/inet.h>

#include <cmath>
#include <stdexcept>

namespace thermolio::drivers {
namespace {

[[noreturn]] void refuse(const std::string& field, const std::string& value, const std::string& why) {
  throw std::invalid_argument("LivoxDriverConfig." + field + " = " + value + ": " + why);
}

void require_ipv4(const std::string& value, const std::string& field) {
  in_addr a{};
  if (inet_pton(AF_INET, value.c_str(), &a) != 1) refuse(field, "\"" + value + "\"", "not an IPv4 address");
}

void require_positive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) refuse(field, std::to_string(value), "must be positive and finite");
}

}  // namespace

void validate(const LivoxDriverConfig& c) {
  for (std::size_t i = 0; i < c.devices.size(); ++i) {
    const auto& d = c.devices[i];
    const std::string field = "devices[" + std::to_string(i) + "]";
    if (d.broadcast_code.empty() && d.ip.empty()) refuse(field, "{}", "give a broadcast_code, an ip or both");
    if (d.broadcast_code.size() > 15) refuse(field + ".broadcast_code", d.broadcast_code, "at most 15 characters");
    if (!d.ip.empty()) require_ipv4(d.ip, field + ".ip");
  }
  require_ipv4(c.host_address, "host_address");
  require_ipv4(c.listen_address, "listen_address");
  if (!std::isfinite(c.heartbeat_period_s) || c.heartbeat_period_s < 0.0) {
    refuse("heartbeat_period_s", std::to_string(c.heartbeat_period_s), "must be >= 0 (0 = no heartbeat)");
  }
  require_positive(c.ack_timeout_s, "ack_timeout_s");
  if (c.command_retries < 0 || c.command_retries > 100) {
    refuse("command_retries", std::to_string(c.command_retries), "must be in [0, 100]");
  }
  require_positive(c.reconnect_after_s, "reconnect_after_s");
  require_positive(c.stall_timeout_s, "stall_timeout_s");
  if (c.expected_data_type && *c.expected_data_type > 5) {
    refuse("expected_data_type", std::to_string(*c.expected_data_type), "point data types are 0..5");
  }
  if (!std::isfinite(c.point_interval_ns) || c.point_interval_ns < 0.0 || c.point_interval_ns > 1e9) {
    refuse("point_interval_ns", std::to_string(c.point_interval_ns), "must be 0 (the model's) or in (0, 1e9]");
  }
  require_positive(c.imu_rate_hz, "imu_rate_hz");
  require_positive(c.max_gap_s, "max_gap_s");
  if (c.receive_buffer_bytes < 0) refuse("receive_buffer_bytes", std::to_string(c.receive_buffer_bytes), "must be >= 0");
  timesync::validate(c.clock_sync);
}

}  // namespace thermolio::drivers
