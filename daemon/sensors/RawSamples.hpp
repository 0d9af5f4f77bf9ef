#pragma once
// Owned copies of what the drivers deliver, for the queues between the drivers and the stages that use
// them (raw publishing now, LIO and fusion later). Stamps as in idl/thermolio.idl's raw topics.
#include <cstdint>
#include <string>
#include <vector>

#include "common/livox/DataPacket.hpp"
#include "daemon/drivers/SensorDriver.hpp"

namespace thermolio::daemon {

struct RawLidarSample {
  int64_t stamp_ns = 0;  // first point on the host clock
  int64_t device_stamp_ns = 0;
  int64_t receive_ns = 0;
  std::string sensor_model;
  std::vector<uint8_t> packet;  // the datagram
};

struct RawImuSample {
  int64_t stamp_ns = 0;
  int64_t device_stamp_ns = 0;
  int64_t receive_ns = 0;
  livox::ImuSample sample;
};

using RawThermalSample = drivers::ThermalFrame;

inline RawLidarSample copy_of(const drivers::LidarPacket& p) {
  return {p.host_stamp_ns, p.device_stamp_ns, p.host_receive_ns, std::string(p.sensor_model),
          std::vector<uint8_t>(p.bytes.begin(), p.bytes.end())};
}
inline RawImuSample copy_of(const drivers::ImuReading& r) {
  return {r.host_stamp_ns, r.device_stamp_ns, r.host_receive_ns, r.sample};
}

}  // namespace thermolio::daemon
