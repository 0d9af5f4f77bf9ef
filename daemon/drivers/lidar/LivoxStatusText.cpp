#include "daemon/drivers/lidar/LivoxStatusText.hpp"

#include <vector>

namespace thermolio::drivers {

std::string describe_abnormal(const livox::LidarStatus& s) {
  std::vector<std::string> parts;
  if (s.temperature == 1) parts.emplace_back("temperature high or low");
  if (s.temperature >= 2) parts.emplace_back("temperature extremely high or low");
  if (s.voltage == 1) parts.emplace_back("supply voltage high");
  if (s.voltage >= 2) parts.emplace_back("supply voltage extremely high");
  if (s.motor == 1) parts.emplace_back("motor warning");
  if (s.motor >= 2) parts.emplace_back("motor error (unable to work)");
  if (s.dirty_blocked) parts.emplace_back("window dirty or blocked");
  if (s.firmware_abnormal) parts.emplace_back("firmware abnormal, upgrade needed");
  if (s.end_of_service_life) parts.emplace_back("approaching end of service life");
  if (s.fan_warning) parts.emplace_back("fan warning");
  if (s.time_sync == 4) parts.emplace_back("time sync abnormal");
  if (s.system == 1) parts.emplace_back("system warning");
  if (s.system >= 2) parts.emplace_back("system error");
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

bool is_fatal(const livox::LidarStatus& s) { return s.motor >= 2 || s.system >= 2; }

const char* work_state_name(std::uint8_t work_state) {
  switch (work_state) {
    case 0: return "initialising";
    case 1: return "normal";
    case 2: return "power-saving";
    case 3: return "standby";
    case 4: return "error";
    default: return "unknown";
  }
}

}  // namespace thermolio::drivers
