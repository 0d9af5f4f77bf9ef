#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "common/livox/DataPacket.hpp"

namespace thermolio::livox {
namespace {

DataPacketHeader header_of(DataType type, std::uint64_t timestamp_ns = 1'000'000'000) {
  DataPacketHeader h;
  h.slot = 1;
  h.lidar_id = 2;
  h.status_code = 1u << 9;  // PPS ok
  h.timestamp_type = static_cast<std::uint8_t>(TimestampType::kPtp);
  h.data_type = static_cast<std::uint8_t>(type);
  h.timestamp_raw = timestamp_ns;
  return h;
}

std::vector<CartesianSample> cartesian_samples(std::size_t n) {
  std::vector<CartesianSample> samples(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::int32_t>(i);
    samples[i] = {1000 + k, -2000 - 3 * k, 500 * k - 20000, static_cast<std::uint8_t>(i),
                  static_cast<std::uint8_t>(i % 64)};
  }
  return samples;
}

std::vector<SphericalSample> spherical_samples(std::size_t n, bool dual) {
  std::vector<SphericalSample> samples(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t firing = dual ? i / 2 : i;
    samples[i] = {static_cast<std::uint32_t>(1000 + 37 * i), static_cast<std::uint16_t>(100 * firing % 18000),
                  static_cast<std::uint16_t>(377 * firing % 36000), static_cast<std::uint8_t>(i),
                  static_cast<std::uint8_t>(i % 64)};
  }
  return samples;
}

TEST(LivoxDataPacket, LayoutsHaveTheDocumentedSizes) {
  const std::size_t bytes[] = {1318, 918, 1362, 978, 1362, 786, 42};
  const std::size_t points[] = {100, 100, 96, 96, 96, 96, 0};
  for (std::uint8_t t = 0; t < 7; ++t) {
    ASSERT_TRUE(layout_of(t).has_value());
    EXPECT_EQ(layout_of(t)->packet_bytes(), bytes[t]) << "data type " << int(t);
    EXPECT_EQ(layout_of(t)->firings * layout_of(t)->returns, points[t]) << "data type " << int(t);
  }
  EXPECT_FALSE(layout_of(7).has_value());
}

TEST(LivoxDataPacket, CartesianTypesRoundTrip) {
  for (DataType type :
       {DataType::kCartesian, DataType::kExtendedCartesian, DataType::kDualExtendedCartesian}) {
    const DataTypeLayout layout = *layout_of(static_cast<std::uint8_t>(type));
    const auto samples = cartesian_samples(layout.firings * layout.returns);
    const DataPacketHeader header = header_of(type);
    const Bytes wire = encode_data_packet(header, samples);
    ASSERT_EQ(wire.size(), layout.packet_bytes());
    const DataPacket packet = parse_data_packet(wire, kAviaPointIntervalNs);
    EXPECT_EQ(packet.header, header);
    EXPECT_TRUE(packet.status.pps_ok);
    EXPECT_FALSE(packet.imu.has_value());
    ASSERT_EQ(packet.points.size(), samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const LidarPoint& p = packet.points[i];
      EXPECT_NEAR(p.x_m, samples[i].x_mm * 1e-3, 1e-6);
      EXPECT_NEAR(p.y_m, samples[i].y_mm * 1e-3, 1e-6);
      EXPECT_NEAR(p.z_m, samples[i].z_mm * 1e-3, 1e-5);
      EXPECT_EQ(p.reflectivity, samples[i].reflectivity);
      EXPECT_EQ(p.tag, type == DataType::kCartesian ? 0 : samples[i].tag);
      EXPECT_EQ(p.return_index, layout.returns == 2 ? i % 2 : 0);
    }
  }
}

TEST(LivoxDataPacket, SphericalTypesRoundTrip) {
  for (DataType type :
       {DataType::kSpherical, DataType::kExtendedSpherical, DataType::kDualExtendedSpherical}) {
    const DataTypeLayout layout = *layout_of(static_cast<std::uint8_t>(type));
    const auto samples = spherical_samples(layout.firings * layout.returns, layout.returns == 2);
    const Bytes wire = encode_data_packet(header_of(type), samples);
    ASSERT_EQ(wire.size(), layout.packet_bytes());
    const DataPacket packet = parse_data_packet(wire, kMid70PointIntervalNs);
    ASSERT_EQ(packet.points.size(), samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      float x = 0, y = 0, z = 0;
      spherical_to_cartesian_m(samples[i].depth_mm, samples[i].zenith_cdeg, samples[i].azimuth_cdeg, x, y, z);
      EXPECT_EQ(packet.points[i].x_m, x);
      EXPECT_EQ(packet.points[i].y_m, y);
      EXPECT_EQ(packet.points[i].z_m, z);
      EXPECT_EQ(packet.points[i].reflectivity, samples[i].reflectivity);
      EXPECT_EQ(packet.points[i].tag, type == DataType::kSpherical ? 0 : samples[i].tag);
    }
  }
}

// Expected values from the elevation form, computed in Python: el = radians(90 - zenith), az =
// radians(azimuth), (r cos(el) cos(az), r cos(el) sin(az), r sin(el)).
TEST(LivoxDataPacket, SphericalConversionMatchesTheElevationForm) {
  struct Case {
    std::uint32_t depth_mm;
    std::uint16_t zenith_cdeg, azimuth_cdeg;
    double x, y, z;
  };
  const Case cases[] = {
      {10000, 9000, 0, 10.0, 0.0, 0.0},
      {12345, 4500, 13500, -6.1725, 6.1725, 8.729233213747928},
      {1000, 17999, 27000, 0.0, -0.00017453292431316513, -0.9999999847691291},
      {54321, 3000, 35999, 27.160499586321937, -0.004740401490818742, 47.04336595897449},
  };
  for (const Case& c : cases) {
    float x = 0, y = 0, z = 0;
    spherical_to_cartesian_m(c.depth_mm, c.zenith_cdeg, c.azimuth_cdeg, x, y, z);
    EXPECT_NEAR(x, c.x, 1e-5);
    EXPECT_NEAR(y, c.y, 1e-5);
    EXPECT_NEAR(z, c.z, 1e-5);
  }
}

TEST(LivoxDataPacket, PointTimesStartAtThePacketTimeAndStepByTheInterval) {
  const auto samples = cartesian_samples(96);
  const DataPacket packet = parse_data_packet(
      encode_data_packet(header_of(DataType::kExtendedCartesian, 5'000'000), samples), 4166.7);
  EXPECT_EQ(packet.timestamp_ns, 5'000'000);
  EXPECT_EQ(packet.points.front().timestamp_ns, 5'000'000);
  EXPECT_EQ(packet.points[1].timestamp_ns, 5'004'167);
  EXPECT_EQ(packet.points[95].timestamp_ns, 5'000'000 + 395'837);  // round(95 × 4166.7)
}

TEST(LivoxDataPacket, DualReturnsShareTheirFiringsTime) {
  const auto samples = cartesian_samples(96);
  const DataPacket packet = parse_data_packet(
      encode_data_packet(header_of(DataType::kDualExtendedCartesian, 0), samples), 10'000.0);
  EXPECT_EQ(packet.points[0].timestamp_ns, packet.points[1].timestamp_ns);
  EXPECT_EQ(packet.points[2].timestamp_ns, 10'000);
  EXPECT_EQ(packet.points[95].timestamp_ns, 47 * 10'000);
}

TEST(LivoxDataPacket, ImuRoundTrips) {
  const ImuSample imu{0.01f, -0.02f, 0.5f, 0.0f, 0.01f, -1.0f};
  const Bytes wire = encode_data_packet(header_of(DataType::kImu), imu);
  ASSERT_EQ(wire.size(), 42u);
  const DataPacket packet = parse_data_packet(wire, kAviaPointIntervalNs);
  ASSERT_TRUE(packet.imu.has_value());
  EXPECT_EQ(*packet.imu, imu);
  EXPECT_TRUE(packet.points.empty());
}

TEST(LivoxDataPacket, GpsUtcTimestampBecomesUnixNanoseconds) {
  DataPacketHeader h = header_of(DataType::kImu);
  h.timestamp_type = static_cast<std::uint8_t>(TimestampType::kGpsUtc);
  // 2024-02-29 13:00 + 1 234 567 µs; expected from Python calendar.timegm.
  h.timestamp_raw = 24u | (2u << 8) | (29u << 16) | (13u << 24) | (std::uint64_t{1'234'567} << 32);
  EXPECT_EQ(packet_timestamp_ns(h), 1'709'211'601'234'567'000);
  h.timestamp_raw = 24u | (13u << 8) | (1u << 16);  // month 13
  EXPECT_THROW(packet_timestamp_ns(h), ProtocolError);
}

TEST(LivoxDataPacket, WrongSizeNamesTypeAndSize) {
  Bytes wire = encode_data_packet(header_of(DataType::kExtendedCartesian), cartesian_samples(96));
  wire.pop_back();
  try {
    parse_data_packet(wire, kAviaPointIntervalNs);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.kind(), ProtocolErrorKind::kWrongPacketSize);
    EXPECT_STREQ(e.what(),
                 "data packet of 1361 bytes: data type 2 (extended cartesian) needs exactly 1362 bytes");
  }
}

TEST(LivoxDataPacket, UnknownTypeIsNamed) {
  Bytes wire = encode_data_packet(header_of(DataType::kImu), ImuSample{});
  wire[9] = std::byte{9};
  try {
    parse_data_packet(wire, kAviaPointIntervalNs);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.kind(), ProtocolErrorKind::kUnknownDataType);
    EXPECT_STREQ(e.what(), "data packet of 42 bytes: unknown data type 9");
  }
}

TEST(LivoxDataPacket, EncoderRefusesMismatchedInput) {
  EXPECT_THROW(encode_data_packet(header_of(DataType::kSpherical), cartesian_samples(100)), ProtocolError);
  EXPECT_THROW(encode_data_packet(header_of(DataType::kCartesian), cartesian_samples(99)), ProtocolError);
  auto pairs = spherical_samples(96, true);
  pairs[1].azimuth_cdeg = static_cast<std::uint16_t>(pairs[0].azimuth_cdeg + 1);
  EXPECT_THROW(encode_data_packet(header_of(DataType::kDualExtendedSpherical), pairs), ProtocolError);
  EXPECT_THROW(encode_data_packet(header_of(DataType::kCartesian), ImuSample{}), ProtocolError);
}

TEST(LivoxDataPacket, RefusesABadPointInterval) {
  const Bytes wire = encode_data_packet(header_of(DataType::kCartesian), cartesian_samples(100));
  EXPECT_THROW(parse_data_packet(wire, -1.0), std::invalid_argument);
  EXPECT_THROW(parse_data_packet(wire, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(LivoxDataPacket, RefusesATimestampThatWouldOverflowPointTimes) {
  const Bytes wire =
      encode_data_packet(header_of(DataType::kCartesian, INT64_MAX - 10), cartesian_samples(100));
  EXPECT_THROW(parse_data_packet(wire, kMid70PointIntervalNs), ProtocolError);
}

}  // namespace
}  // namespace thermolio::livox
