#pragma once
// The MAVLink messages a companion computer reads for an IMU and its clock, and writes to ask for the
// flight controller's time, with the ids, CRC_EXTRA bytes and field layouts of MAVLink's common.xml /
// minimal.xml (fields ordered by size on the wire, extensions last). Units as the messages define them;
// the conversion to SI is the reader's (daemon/drivers/imu).
//
//   HEARTBEAT (0)      who is there: vehicle type, autopilot, state
//   SYSTEM_TIME (2)    the FC's Unix time (if it has one) and its time since boot
//   SCALED_IMU (26)    mG, mrad/s, time since boot in ms (ArduPilot streams it)
//   RAW_IMU (27)       raw sensor counts (not calibrated: read, but not used as an IMU)
//   HIGHRES_IMU (105)  m/s^2, rad/s as floats, time since boot in us (PX4 streams it)
//   TIMESYNC (111)     tc1/ts1 in ns: a request has tc1 = 0 and the asker's time in ts1; the answer
//                      carries the answerer's time in tc1 and the request's ts1 echoed
//
// decode() takes a payload as received (a MAVLink 2 payload may be cut short of its trailing zeros: the rest
// reads as zero) and throws MessageError for one longer than the message; encode() writes the full payload.
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/mavlink/MavlinkFrame.hpp"

namespace thermolio::mavlink {

class MessageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Heartbeat {
  static constexpr std::uint32_t kId = 0;
  static constexpr std::uint8_t kCrcExtra = 50;
  static constexpr std::size_t kPayloadBytes = 9;
  std::uint32_t custom_mode = 0;
  std::uint8_t type = 0;            // MAV_TYPE (2 quadrotor, 18 onboard controller, ...)
  std::uint8_t autopilot = 0;       // MAV_AUTOPILOT (3 ArduPilot, 12 PX4, 8 invalid: not an autopilot)
  std::uint8_t base_mode = 0;
  std::uint8_t system_status = 0;   // MAV_STATE
  std::uint8_t mavlink_version = 3;
};

struct SystemTime {
  static constexpr std::uint32_t kId = 2;
  static constexpr std::uint8_t kCrcExtra = 137;
  static constexpr std::size_t kPayloadBytes = 12;
  std::uint64_t time_unix_usec = 0;  // 0: the FC does not know the time of day
  std::uint32_t time_boot_ms = 0;
};

struct ScaledImu {
  static constexpr std::uint32_t kId = 26;
  static constexpr std::uint8_t kCrcExtra = 170;
  static constexpr std::size_t kPayloadBytes = 24;
  std::uint32_t time_boot_ms = 0;
  std::array<std::int16_t, 3> acc_mg{};       // milli-g
  std::array<std::int16_t, 3> gyro_mrad_s{};  // mrad/s
  std::array<std::int16_t, 3> mag_mgauss{};
  std::int16_t temperature_cdeg_c = 0;  // extension; 0 = not given
};

struct RawImu {
  static constexpr std::uint32_t kId = 27;
  static constexpr std::uint8_t kCrcExtra = 144;
  static constexpr std::size_t kPayloadBytes = 29;
  std::uint64_t time_usec = 0;
  std::array<std::int16_t, 3> acc_raw{};
  std::array<std::int16_t, 3> gyro_raw{};
  std::array<std::int16_t, 3> mag_raw{};
  std::uint8_t id = 0;                  // extension
  std::int16_t temperature_cdeg_c = 0;  // extension
};

struct HighresImu {
  static constexpr std::uint32_t kId = 105;
  static constexpr std::uint8_t kCrcExtra = 93;
  static constexpr std::size_t kPayloadBytes = 63;
  // fields_updated bits: 0-2 acc x/y/z, 3-5 gyro x/y/z, 6-8 mag, 9 abs pressure, 10 diff pressure,
  // 11 pressure altitude, 12 temperature.
  static constexpr std::uint16_t kAccAndGyro = 0x003F;
  std::uint64_t time_usec = 0;  // since boot (or Unix time if the FC syncs it)
  std::array<float, 3> acc_m_s2{};
  std::array<float, 3> gyro_rad_s{};
  std::array<float, 3> mag_gauss{};
  float abs_pressure_hpa = 0;
  float diff_pressure_hpa = 0;
  float pressure_alt_m = 0;
  float temperature_c = 0;
  std::uint16_t fields_updated = 0;
  std::uint8_t id = 0;  // extension: which IMU
};

struct Timesync {
  static constexpr std::uint32_t kId = 111;
  static constexpr std::uint8_t kCrcExtra = 34;
  static constexpr std::size_t kPayloadBytes = 18;
  std::int64_t tc1_ns = 0;
  std::int64_t ts1_ns = 0;
  std::uint8_t target_system = 0;     // extension
  std::uint8_t target_component = 0;  // extension
  bool is_request() const { return tc1_ns == 0; }
};

template <typename Message>
Bytes encode(const Message& message);
template <typename Message>
Message decode(ByteSpan payload);  // throws MessageError naming the message

template <>
Bytes encode(const Heartbeat&);
template <>
Bytes encode(const SystemTime&);
template <>
Bytes encode(const ScaledImu&);
template <>
Bytes encode(const RawImu&);
template <>
Bytes encode(const HighresImu&);
template <>
Bytes encode(const Timesync&);
template <>
Heartbeat decode(ByteSpan);
template <>
SystemTime decode(ByteSpan);
template <>
ScaledImu decode(ByteSpan);
template <>
RawImu decode(ByteSpan);
template <>
HighresImu decode(ByteSpan);
template <>
Timesync decode(ByteSpan);

// A message in a v2 frame.
template <typename Message>
Bytes frame_v2(const Message& message, std::uint8_t sequence, std::uint8_t system_id, std::uint8_t component_id) {
  const Bytes payload = encode(message);
  return encode_v2(Message::kId, payload, sequence, system_id, component_id);
}

}  // namespace thermolio::mavlink
