#pragma once
// The LiDAR status code and heartbeat work state in words, for the Health detail field, and whether they
// mean the device cannot work (SENSOR_ERROR).
#include <cstdint>
#include <string>

#include "common/livox/StatusCode.hpp"

namespace thermolio::drivers {

// "" when everything is normal; otherwise e.g. "temperature high or low; motor warning".
std::string describe_abnormal(const livox::LidarStatus& status);
// Motor or system error: the device reports it is unable to work.
bool is_fatal(const livox::LidarStatus& status);
// Heartbeat work state: 0 initialising, 1 normal, 2 power-saving, 3 standby, 4 error.
const char* work_state_name(std::uint8_t work_state);

}  // namespace thermolio::drivers
