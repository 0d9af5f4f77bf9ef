#include "daemon/drivers/lidar/LivoxDriverConfig.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace thermolio::drivers {

bool is_livox_broadcast_code(const std::string& text) {
  // The broadcast carries the code in a 16-byte field, NUL-terminated: 15 characters at most.
  return !text.empty() && text.size() <= 15 &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return c < 0x80 && std::isalnum(c); });
}

void validate(const LivoxDriverConfig& c, const std::string& where) {
  config::validate_keys(c, where);
  using config::refuse;
  for (std::size_t i = 0; i < c.devices.size(); ++i) {
    const auto& d = c.devices[i];
    const std::string field = "devices[" + std::to_string(i) + "]";
    if (d.broadcast_code.empty() && d.ip.empty()) {
      throw config::KeyRefused(where + "." + field, "give a broadcast_code, an ip or both");
    }
    if (d.broadcast_code.size() > 15)
      refuse(where, field + ".broadcast_code", d.broadcast_code, "has more than 15 characters");
    if (!d.ip.empty() && !config::is_ipv4_address(d.ip))
      refuse(where, field + ".ip", d.ip, "is not an IPv4 address");
  }
  // The host's sockets must not share a port (0 = each gets its own ephemeral one).
  const std::pair<const char*, std::uint16_t> ports[] = {{"broadcast_port", c.broadcast_port},
                                                         {"data_port", c.data_port},
                                                         {"cmd_port", c.cmd_port},
                                                         {"imu_port", c.separate_imu_port ? c.imu_port : std::uint16_t{0}}};
  for (std::size_t i = 0; i < std::size(ports); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (ports[i].second != 0 && ports[i].second == ports[j].second) {
        refuse(where, ports[i].first, ports[i].second,
               "is already " + where + "." + ports[j].first + "; each socket needs its own port (or 0)");
      }
    }
  }
  timesync::validate(c.clock_sync, where + ".clock_sync");
}

}  // namespace thermolio::drivers
