#include "common/livox/DataPacket.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace thermolio::livox {
namespace {

// Indexed by data type. Type 5 is 48 × 16 = 768 bytes of samples (786 in all): the pair shares its angles.
constexpr std::array<DataTypeLayout, 7> kLayouts{{
    {100, 13, 1},
    {100, 9, 1},
    {96, 14, 1},
    {96, 10, 1},
    {48, 28, 2},
    {48, 16, 2},
    {1, 24, 0},
}};

constexpr std::array<std::string_view, 7> kNames{"cartesian",
                                                 "spherical",
                                                 "extended cartesian",
                                                 "extended spherical",
                                                 "dual extended cartesian",
                                                 "dual extended spherical",
                                                 "IMU"};

std::string describe_type(std::uint8_t data_type) {
  return "data type " + std::to_string(data_type) + " (" + std::string(data_type_name(data_type)) + ")";
}

[[noreturn]] void fail_packet(ProtocolErrorKind kind, std::size_t size, const std::string& what) {
  throw ProtocolError(kind, "data packet of " + std::to_string(size) + " bytes: " + what);
}

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
std::int64_t days_from_civil(std::int64_t y, unsigned m, unsigned d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

DataPacketHeader read_header(ByteSpan b) {
  DataPacketHeader h;
  const std::byte* p = b.data();
  h.version = load_u8(p);
  h.slot = load_u8(p + 1);
  h.lidar_id = load_u8(p + 2);
  h.reserved = load_u8(p + 3);
  h.status_code = load_u32_le(p + 4);
  h.timestamp_type = load_u8(p + 8);
  h.data_type = load_u8(p + 9);
  h.timestamp_raw = load_u64_le(p + 10);
  return h;
}

Bytes start_packet(const DataPacketHeader& h, const DataTypeLayout& layout) {
  Bytes out;
  out.reserve(layout.packet_bytes());
  append_u8(out, h.version);
  append_u8(out, h.slot);
  append_u8(out, h.lidar_id);
  append_u8(out, h.reserved);
  append_u32_le(out, h.status_code);
  append_u8(out, h.timestamp_type);
  append_u8(out, h.data_type);
  append_u64_le(out, h.timestamp_raw);
  return out;
}

const DataTypeLayout& layout_for_encode(const DataPacketHeader& h, std::initializer_list<DataType> allowed,
                                        std::string_view sample_kind) {
  for (DataType t : allowed) {
    if (static_cast<std::uint8_t>(t) == h.data_type) return kLayouts[h.data_type];
  }
  throw ProtocolError(ProtocolErrorKind::kBadPayload, "encode_data_packet: " + describe_type(h.data_type) +
                                                          " does not take " + std::string(sample_kind) +
                                                          " samples");
}

void check_count(const DataPacketHeader& h, const DataTypeLayout& layout, std::size_t count) {
  const std::size_t needed = layout.firings * layout.returns;
  if (count != needed) {
    throw ProtocolError(ProtocolErrorKind::kBadPayload, "encode_data_packet: " + describe_type(h.data_type) +
                                                            " carries " + std::to_string(needed) +
                                                            " points, got " + std::to_string(count));
  }
}

constexpr double kMaxPointIntervalNs = 1e9;
constexpr double kRadPerCdeg = std::numbers::pi / 18000.0;

}  // namespace

std::optional<DataTypeLayout> layout_of(std::uint8_t data_type) noexcept {
  if (data_type >= kLayouts.size()) return std::nullopt;
  return kLayouts[data_type];
}

std::string_view data_type_name(std::uint8_t data_type) noexcept {
  return data_type < kNames.size() ? kNames[data_type] : std::string_view("unknown");
}

std::int64_t packet_timestamp_ns(const DataPacketHeader& h) {
  if (h.timestamp_type != static_cast<std::uint8_t>(TimestampType::kGpsUtc)) {
    // Nanoseconds as a u64; past 2^63 (year 2262) it cannot be an int64 time and is refused.
    if (h.timestamp_raw > static_cast<std::uint64_t>(INT64_MAX)) {
      throw ProtocolError(
          ProtocolErrorKind::kBadTimestamp,
          "data packet timestamp " + std::to_string(h.timestamp_raw) + " ns does not fit int64");
    }
    return static_cast<std::int64_t>(h.timestamp_raw);
  }
  const unsigned year = 2000 + static_cast<unsigned>(h.timestamp_raw & 0xFF);
  const unsigned month = (h.timestamp_raw >> 8) & 0xFF;
  const unsigned day = (h.timestamp_raw >> 16) & 0xFF;
  const unsigned hour = (h.timestamp_raw >> 24) & 0xFF;
  const std::uint64_t us_in_hour = h.timestamp_raw >> 32;
  if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || us_in_hour >= 3'600'000'000ull) {
    throw ProtocolError(ProtocolErrorKind::kBadTimestamp,
                        "data packet GPS UTC timestamp out of range: " + std::to_string(year) + "-" +
                            std::to_string(month) + "-" + std::to_string(day) + " hour " +
                            std::to_string(hour) + " + " + std::to_string(us_in_hour) + " µs");
  }
  const std::int64_t hours = days_from_civil(year, month, day) * 24 + hour;
  return hours * 3'600'000'000'000ll + static_cast<std::int64_t>(us_in_hour) * 1000;
}

void spherical_to_cartesian_m(std::uint32_t depth_mm, std::uint16_t zenith_cdeg, std::uint16_t azimuth_cdeg,
                              float& x_m, float& y_m, float& z_m) noexcept {
  const double r_m = depth_mm * 1e-3;
  const double zenith = zenith_cdeg * kRadPerCdeg;
  const double azimuth = azimuth_cdeg * kRadPerCdeg;
  const double horizontal_m = r_m * std::sin(zenith);
  x_m = static_cast<float>(horizontal_m * std::cos(azimuth));
  y_m = static_cast<float>(horizontal_m * std::sin(azimuth));
  z_m = static_cast<float>(r_m * std::cos(zenith));
}

DataPacket parse_data_packet(ByteSpan bytes, double point_interval_ns) {
  DataPacket packet;
  parse_data_packet(bytes, point_interval_ns, packet);
  return packet;
}

void parse_data_packet(ByteSpan bytes, double point_interval_ns, DataPacket& out) {
  const std::size_t size = bytes.size();
  if (size < kDataHeaderBytes) {
    fail_packet(ProtocolErrorKind::kTruncated, size,
                "truncated, the header needs " + std::to_string(kDataHeaderBytes));
  }
  const DataPacketHeader header = read_header(bytes);
  const std::optional<DataTypeLayout> layout = layout_of(header.data_type);
  if (!layout)
    fail_packet(ProtocolErrorKind::kUnknownDataType, size,
                "unknown data type " + std::to_string(header.data_type));
  if (size != layout->packet_bytes()) {
    fail_packet(ProtocolErrorKind::kWrongPacketSize, size,
                describe_type(header.data_type) + " needs exactly " + std::to_string(layout->packet_bytes()) +
                    " bytes");
  }
  if (!(point_interval_ns >= 0.0 && point_interval_ns <= kMaxPointIntervalNs)) {
    throw std::invalid_argument("parse_data_packet: point interval " + std::to_string(point_interval_ns) +
                                " ns is outside [0, 1e9]");
  }
  out.header = header;
  out.status = decode_lidar_status(header.status_code);
  out.timestamp_ns = packet_timestamp_ns(header);
  out.points.clear();
  out.imu.reset();
  // The last point's time must stay an int64 (a hostile timestamp near 2^63 would overflow).
  const auto span_ns =
      static_cast<std::int64_t>(static_cast<double>(layout->firings) * point_interval_ns) + 1;
  if (out.timestamp_ns > INT64_MAX - span_ns) {
    fail_packet(
        ProtocolErrorKind::kBadTimestamp, size,
        "timestamp " + std::to_string(out.timestamp_ns) + " ns leaves no room for the packet's point times");
  }

  const std::byte* p = bytes.data() + kDataHeaderBytes;
  const auto type = static_cast<DataType>(header.data_type);
  if (type == DataType::kImu) {
    out.imu = ImuSample{load_f32_le(p),      load_f32_le(p + 4),  load_f32_le(p + 8),
                        load_f32_le(p + 12), load_f32_le(p + 16), load_f32_le(p + 20)};
    return;
  }

  out.points.resize(layout->firings * layout->returns);
  LidarPoint* point = out.points.data();
  for (std::size_t i = 0; i < layout->firings; ++i, p += layout->record_bytes) {
    const std::int64_t t_ns = out.timestamp_ns + std::llround(static_cast<double>(i) * point_interval_ns);
    auto cartesian = [&](const std::byte* q, bool has_tag, std::uint8_t return_index) {
      point->x_m = static_cast<float>(load_i32_le(q) * 1e-3);
      point->y_m = static_cast<float>(load_i32_le(q + 4) * 1e-3);
      point->z_m = static_cast<float>(load_i32_le(q + 8) * 1e-3);
      point->reflectivity = load_u8(q + 12);
      point->tag = has_tag ? load_u8(q + 13) : 0;
      point->return_index = return_index;
      point->timestamp_ns = t_ns;
      ++point;
    };
    auto spherical = [&](std::uint32_t depth_mm, std::uint16_t zenith, std::uint16_t azimuth,
                         std::uint8_t reflectivity, std::uint8_t tag, std::uint8_t return_index) {
      spherical_to_cartesian_m(depth_mm, zenith, azimuth, point->x_m, point->y_m, point->z_m);
      point->reflectivity = reflectivity;
      point->tag = tag;
      point->return_index = return_index;
      point->timestamp_ns = t_ns;
      ++point;
    };
    switch (type) {
      case DataType::kCartesian:
        cartesian(p, false, 0);
        break;
      case DataType::kExtendedCartesian:
        cartesian(p, true, 0);
        break;
      case DataType::kDualExtendedCartesian:
        cartesian(p, true, 0);
        cartesian(p + 14, true, 1);
        break;
      case DataType::kSpherical:
        spherical(load_u32_le(p), load_u16_le(p + 4), load_u16_le(p + 6), load_u8(p + 8), 0, 0);
        break;
      case DataType::kExtendedSpherical:
        spherical(load_u32_le(p), load_u16_le(p + 4), load_u16_le(p + 6), load_u8(p + 8), load_u8(p + 9), 0);
        break;
      case DataType::kDualExtendedSpherical: {
        const std::uint16_t zenith = load_u16_le(p);
        const std::uint16_t azimuth = load_u16_le(p + 2);
        spherical(load_u32_le(p + 4), zenith, azimuth, load_u8(p + 8), load_u8(p + 9), 0);
        spherical(load_u32_le(p + 10), zenith, azimuth, load_u8(p + 14), load_u8(p + 15), 1);
        break;
      }
      case DataType::kImu:
        break;  // handled above
    }
  }
}

Bytes encode_data_packet(const DataPacketHeader& header, std::span<const CartesianSample> samples) {
  const DataTypeLayout& layout = layout_for_encode(
      header, {DataType::kCartesian, DataType::kExtendedCartesian, DataType::kDualExtendedCartesian},
      "cartesian");
  check_count(header, layout, samples.size());
  const bool has_tag = header.data_type != static_cast<std::uint8_t>(DataType::kCartesian);
  Bytes out = start_packet(header, layout);
  for (const CartesianSample& s : samples) {
    append_i32_le(out, s.x_mm);
    append_i32_le(out, s.y_mm);
    append_i32_le(out, s.z_mm);
    append_u8(out, s.reflectivity);
    if (has_tag) append_u8(out, s.tag);
  }
  return out;
}

Bytes encode_data_packet(const DataPacketHeader& header, std::span<const SphericalSample> samples) {
  const DataTypeLayout& layout = layout_for_encode(
      header, {DataType::kSpherical, DataType::kExtendedSpherical, DataType::kDualExtendedSpherical},
      "spherical");
  check_count(header, layout, samples.size());
  Bytes out = start_packet(header, layout);
  if (header.data_type == static_cast<std::uint8_t>(DataType::kDualExtendedSpherical)) {
    for (std::size_t i = 0; i < samples.size(); i += 2) {
      const SphericalSample& first = samples[i];
      const SphericalSample& second = samples[i + 1];
      if (first.zenith_cdeg != second.zenith_cdeg || first.azimuth_cdeg != second.azimuth_cdeg) {
        throw ProtocolError(ProtocolErrorKind::kBadPayload,
                            "encode_data_packet: dual extended spherical pair " + std::to_string(i / 2) +
                                " has two directions; both returns of a firing share one");
      }
      append_u16_le(out, first.zenith_cdeg);
      append_u16_le(out, first.azimuth_cdeg);
      for (const SphericalSample* s : {&first, &second}) {
        append_u32_le(out, s->depth_mm);
        append_u8(out, s->reflectivity);
        append_u8(out, s->tag);
      }
    }
    return out;
  }
  const bool has_tag = header.data_type == static_cast<std::uint8_t>(DataType::kExtendedSpherical);
  for (const SphericalSample& s : samples) {
    append_u32_le(out, s.depth_mm);
    append_u16_le(out, s.zenith_cdeg);
    append_u16_le(out, s.azimuth_cdeg);
    append_u8(out, s.reflectivity);
    if (has_tag) append_u8(out, s.tag);
  }
  return out;
}

Bytes encode_data_packet(const DataPacketHeader& header, const ImuSample& imu) {
  const DataTypeLayout& layout = layout_for_encode(header, {DataType::kImu}, "IMU");
  Bytes out = start_packet(header, layout);
  for (float v :
       {imu.gyro_x_rad_s, imu.gyro_y_rad_s, imu.gyro_z_rad_s, imu.acc_x_g, imu.acc_y_g, imu.acc_z_g}) {
    append_f32_le(out, v);
  }
  return out;
}

}  // namespace thermolio::livox
