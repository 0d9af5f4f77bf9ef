#pragma once
// SDK1 sample data packets (device -> host data port; one UDP datagram each): an 18-byte header
//   u8 version | u8 slot | u8 id | u8 rsvd | u32 status code | u8 timestamp_type | u8 data_type | u8[8]
//   timestamp
// followed by a fixed number of samples of the data type. parse_data_packet converts to SI (metres, rad/s);
// encode_data_packet writes the wire samples for the simulator's device emulator.
//
// Timestamps: the header timestamp is that of the first point; point i is at timestamp + i * interval, where
// the interval is the model's (Mid-70 10 µs, Avia/Horizon 4.167 µs) and is not in the packet, so the caller
// passes it. In the dual-return types both returns of a pair come from one firing and share a timestamp.
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "common/livox/ByteOrder.hpp"
#include "common/livox/ProtocolError.hpp"
#include "common/livox/StatusCode.hpp"

namespace thermolio::livox {

inline constexpr std::size_t kDataHeaderBytes = 18;
inline constexpr std::uint8_t kDataPacketVersion = 5;  // the version SDK1 devices send

inline constexpr double kMid70PointIntervalNs = 10'000.0;        // 100 000 pts/s
inline constexpr double kAviaPointIntervalNs = 1e9 / 240'000.0;  // 4166.67 ns, Avia and Horizon

// The point interval of a model named as a recording's raw/lidar samples name it (sensor_model): "mid70" and
// "mid40" the Mid-70's, anything else ("avia", "horizon") the Avia's.
constexpr double point_interval_ns_of_model(std::string_view sensor_model) {
  return sensor_model == "mid70" || sensor_model == "mid40" ? kMid70PointIntervalNs : kAviaPointIntervalNs;
}

enum class DataType : std::uint8_t {
  kCartesian = 0,              // i32 x,y,z mm + u8 reflectivity
  kSpherical = 1,              // u32 depth mm, u16 zenith, u16 azimuth (0.01°) + u8 reflectivity
  kExtendedCartesian = 2,      // as 0 + u8 tag
  kExtendedSpherical = 3,      // as 1 + u8 tag
  kDualExtendedCartesian = 4,  // two extended cartesian returns per firing
  kDualExtendedSpherical = 5,  // u16 zenith, u16 azimuth, then (u32 depth, u8 refl, u8 tag) twice
  kImu = 6,                    // f32 gyro xyz rad/s, f32 acc xyz g
};

struct DataTypeLayout {
  std::size_t firings = 0;       // sample records per packet
  std::size_t record_bytes = 0;  // bytes per record
  std::size_t returns = 1;       // points per record (2 for the dual types, 0 for IMU)
  std::size_t packet_bytes() const noexcept { return kDataHeaderBytes + firings * record_bytes; }
};

// nullopt for a data type SDK1 does not define.
std::optional<DataTypeLayout> layout_of(std::uint8_t data_type) noexcept;
std::string_view data_type_name(std::uint8_t data_type) noexcept;

enum class TimestampType : std::uint8_t { kDeviceClock = 0, kPtp = 1, kReserved = 2, kGpsUtc = 3, kPps = 4 };

struct DataPacketHeader {
  std::uint8_t version = kDataPacketVersion;
  std::uint8_t slot = 0;
  std::uint8_t lidar_id = 0;
  std::uint8_t reserved = 0;
  std::uint32_t status_code = 0;
  std::uint8_t timestamp_type = 0;  // TimestampType
  std::uint8_t data_type = 0;       // DataType
  // The 8 timestamp bytes as a little-endian u64: nanoseconds for types 0, 1, 4; for type 3 (GPS) the
  // bytes are UTC fields (year-2000, month, day, hour, u32 µs in the hour), see packet_timestamp_ns.
  std::uint64_t timestamp_raw = 0;

  bool operator==(const DataPacketHeader&) const = default;
};

// The header timestamp in ns: device clock / PTP / PPS as stored, GPS UTC fields as ns since the Unix epoch.
// Throws ProtocolError (kBadTimestamp) for GPS fields out of range.
std::int64_t packet_timestamp_ns(const DataPacketHeader& header);

struct LidarPoint {
  float x_m = 0, y_m = 0, z_m = 0;
  std::uint8_t reflectivity = 0;
  std::uint8_t tag = 0;           // 0 for types 0 and 1, which carry none
  std::uint8_t return_index = 0;  // 0, or 1 for the second return of a dual-return firing
  std::int64_t timestamp_ns = 0;
};

struct ImuSample {
  float gyro_x_rad_s = 0, gyro_y_rad_s = 0, gyro_z_rad_s = 0;
  float acc_x_g = 0, acc_y_g = 0, acc_z_g = 0;  // in g, as the device sends it (not m/s²)
  bool operator==(const ImuSample&) const = default;
};

struct DataPacket {
  DataPacketHeader header;
  LidarStatus status;
  std::int64_t timestamp_ns = 0;   // packet_timestamp_ns(header): the first point's time
  std::vector<LidarPoint> points;  // empty for IMU packets
  std::optional<ImuSample> imu;    // set for IMU packets only
};

// Throws ProtocolError naming the data type and size: kTruncated (shorter than a header), kUnknownDataType,
// kWrongPacketSize, kBadTimestamp. std::invalid_argument for a point interval outside [0, 1 s].
DataPacket parse_data_packet(ByteSpan bytes, double point_interval_ns);
// The same, reusing out's point storage (for receive loops: no allocation per packet).
void parse_data_packet(ByteSpan bytes, double point_interval_ns, DataPacket& out);

// Wire samples for the encoder, in the device's units.
struct CartesianSample {
  std::int32_t x_mm = 0, y_mm = 0, z_mm = 0;
  std::uint8_t reflectivity = 0;
  std::uint8_t tag = 0;  // not carried by type 0
  bool operator==(const CartesianSample&) const = default;
};
struct SphericalSample {
  std::uint32_t depth_mm = 0;
  std::uint16_t zenith_cdeg = 0;   // 0.01° from +z
  std::uint16_t azimuth_cdeg = 0;  // 0.01° from +x towards +y
  std::uint8_t reflectivity = 0;
  std::uint8_t tag = 0;  // not carried by type 1
  bool operator==(const SphericalSample&) const = default;
};

// header.data_type selects the layout and must match the sample kind; samples.size() must be the number of
// points the type carries (100, 96, or 2 × 48 as first/second return pairs). Dual spherical pairs share one
// direction on the wire, so a pair with different angles is refused. Throws ProtocolError (kBadPayload).
Bytes encode_data_packet(const DataPacketHeader& header, std::span<const CartesianSample> samples);
Bytes encode_data_packet(const DataPacketHeader& header, std::span<const SphericalSample> samples);
Bytes encode_data_packet(const DataPacketHeader& header, const ImuSample& imu);

// Spherical (depth, zenith, azimuth) to the device's cartesian frame, metres:
// x = r sinθ cosφ, y = r sinθ sinφ, z = r cosθ.
void spherical_to_cartesian_m(std::uint32_t depth_mm, std::uint16_t zenith_cdeg, std::uint16_t azimuth_cdeg,
                              float& x_m, float& y_m, float& z_m) noexcept;

}  // namespace thermolio::livox
