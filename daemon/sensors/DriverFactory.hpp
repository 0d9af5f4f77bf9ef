#pragma once
// Builds the sensor drivers the configuration asks for (or the replay source) and adds them to the hub.
#include "daemon/DaemonConfig.hpp"

namespace thermolio::daemon {

class SensorHub;
class ReplaySource;

// Returns the replay source when replay.file is set (owned by the hub), otherwise nullptr. Throws
// std::runtime_error naming the key or the file when a driver cannot be built.
ReplaySource* add_sensor_drivers(const DaemonConfig& config, SensorHub& hub);

}  // namespace thermolio::daemon
