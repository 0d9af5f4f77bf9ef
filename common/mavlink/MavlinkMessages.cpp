#include "common/mavlink/MavlinkMessages.hpp"

#include <cstring>

#include "common/util/LittleEndian.hpp"

namespace thermolio::mavlink {
namespace {

// A payload zero-extended to the message's length (MAVLink 2 cuts trailing zeros); longer is an error.
template <typename Message>
Bytes full_payload(ByteSpan payload, const char* name) {
  if (payload.size() > Message::kPayloadBytes) {
    throw MessageError(std::string(name) + ": payload of " + std::to_string(payload.size()) +
                       " bytes, the message has " + std::to_string(Message::kPayloadBytes));
  }
  Bytes full(payload.begin(), payload.end());
  full.resize(Message::kPayloadBytes, std::byte{0});
  return full;
}

struct Reader {
  const Bytes& b;
  std::size_t at = 0;
  std::uint8_t u8() { return util::load_u8(b.data() + at++); }
  std::uint16_t u16() { const auto v = util::load_u16_le(b.data() + at); at += 2; return v; }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  std::uint32_t u32() { const auto v = util::load_u32_le(b.data() + at); at += 4; return v; }
  std::uint64_t u64() { const auto v = util::load_u64_le(b.data() + at); at += 8; return v; }
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  float f32() { const auto v = util::load_f32_le(b.data() + at); at += 4; return v; }
};

void put_i16(Bytes& out, std::int16_t v) { util::append_u16_le(out, static_cast<std::uint16_t>(v)); }
void put_i64(Bytes& out, std::int64_t v) { util::append_u64_le(out, static_cast<std::uint64_t>(v)); }

}  // namespace

template <>
Bytes encode(const Heartbeat& m) {
  Bytes out;
  util::append_u32_le(out, m.custom_mode);
  for (std::uint8_t v : {m.type, m.autopilot, m.base_mode, m.system_status, m.mavlink_version}) util::append_u8(out, v);
  return out;
}
template <>
Heartbeat decode(ByteSpan payload) {
  const Bytes b = full_payload<Heartbeat>(payload, "HEARTBEAT");
  Reader r{b};
  Heartbeat m;
  m.custom_mode = r.u32();
  m.type = r.u8();
  m.autopilot = r.u8();
  m.base_mode = r.u8();
  m.system_status = r.u8();
  m.mavlink_version = r.u8();
  return m;
}

template <>
Bytes encode(const SystemTime& m) {
  Bytes out;
  util::append_u64_le(out, m.time_unix_usec);
  util::append_u32_le(out, m.time_boot_ms);
  return out;
}
template <>
SystemTime decode(ByteSpan payload) {
  const Bytes b = full_payload<SystemTime>(payload, "SYSTEM_TIME");
  Reader r{b};
  SystemTime m;
  m.time_unix_usec = r.u64();
  m.time_boot_ms = r.u32();
  return m;
}

template <>
Bytes encode(const ScaledImu& m) {
  Bytes out;
  util::append_u32_le(out, m.time_boot_ms);
  for (auto v : m.acc_mg) put_i16(out, v);
  for (auto v : m.gyro_mrad_s) put_i16(out, v);
  for (auto v : m.mag_mgauss) put_i16(out, v);
  put_i16(out, m.temperature_cdeg_c);
  return out;
}
template <>
ScaledImu decode(ByteSpan payload) {
  const Bytes b = full_payload<ScaledImu>(payload, "SCALED_IMU");
  Reader r{b};
  ScaledImu m;
  m.time_boot_ms = r.u32();
  for (auto& v : m.acc_mg) v = r.i16();
  for (auto& v : m.gyro_mrad_s) v = r.i16();
  for (auto& v : m.mag_mgauss) v = r.i16();
  m.temperature_cdeg_c = r.i16();
  return m;
}

template <>
Bytes encode(const RawImu& m) {
  Bytes out;
  util::append_u64_le(out, m.time_usec);
  for (auto v : m.acc_raw) put_i16(out, v);
  for (auto v : m.gyro_raw) put_i16(out, v);
  for (auto v : m.mag_raw) put_i16(out, v);
  util::append_u8(out, m.id);
  put_i16(out, m.temperature_cdeg_c);
  return out;
}
template <>
RawImu decode(ByteSpan payload) {
  const Bytes b = full_payload<RawImu>(payload, "RAW_IMU");
  Reader r{b};
  RawImu m;
  m.time_usec = r.u64();
  for (auto& v : m.acc_raw) v = r.i16();
  for (auto& v : m.gyro_raw) v = r.i16();
  for (auto& v : m.mag_raw) v = r.i16();
  m.id = r.u8();
  m.temperature_cdeg_c = r.i16();
  return m;
}

template <>
Bytes encode(const HighresImu& m) {
  Bytes out;
  util::append_u64_le(out, m.time_usec);
  for (float v : m.acc_m_s2) util::append_f32_le(out, v);
  for (float v : m.gyro_rad_s) util::append_f32_le(out, v);
  for (float v : m.mag_gauss) util::append_f32_le(out, v);
  for (float v : {m.abs_pressure_hpa, m.diff_pressure_hpa, m.pressure_alt_m, m.temperature_c}) {
    util::append_f32_le(out, v);
  }
  util::append_u16_le(out, m.fields_updated);
  util::append_u8(out, m.id);
  return out;
}
template <>
HighresImu decode(ByteSpan payload) {
  const Bytes b = full_payload<HighresImu>(payload, "HIGHRES_IMU");
  Reader r{b};
  HighresImu m;
  m.time_usec = r.u64();
  for (auto& v : m.acc_m_s2) v = r.f32();
  for (auto& v : m.gyro_rad_s) v = r.f32();
  for (auto& v : m.mag_gauss) v = r.f32();
  m.abs_pressure_hpa = r.f32();
  m.diff_pressure_hpa = r.f32();
  m.pressure_alt_m = r.f32();
  m.temperature_c = r.f32();
  m.fields_updated = r.u16();
  m.id = r.u8();
  return m;
}

template <>
Bytes encode(const Timesync& m) {
  Bytes out;
  put_i64(out, m.tc1_ns);
  put_i64(out, m.ts1_ns);
  util::append_u8(out, m.target_system);
  util::append_u8(out, m.target_component);
  return out;
}
template <>
Timesync decode(ByteSpan payload) {
  const Bytes b = full_payload<Timesync>(payload, "TIMESYNC");
  Reader r{b};
  Timesync m;
  m.tc1_ns = r.i64();
  m.ts1_ns = r.i64();
  m.target_system = r.u8();
  m.target_component = r.u8();
  return m;
}

}  // namespace thermolio::mavlink
