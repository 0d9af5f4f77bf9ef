// The MAVLink codec against an independent implementation: node-mavlink 2.3.0 (generated from the MAVLink
// XML) wrote tests/data/mavlink/node-mavlink-2.3.0-vectors.txt with known field values (see
// tests/mavlink-peer/vectors.mjs). Each frame must decode to those values and our encoder must write the same
// bytes, v2 truncation of trailing zeros included.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "common/mavlink/MavlinkFrame.hpp"
#include "common/mavlink/MavlinkMessages.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::mavlink {
namespace {

struct Vector {
  std::string name;
  int version = 2;
  Bytes bytes;
};

std::vector<Vector> vectors() {
  const std::string path = ::thermolio::test::source_path("tests/data/mavlink/node-mavlink-2.3.0-vectors.txt");
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<Vector> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    Vector v;
    std::string hex;
    f >> v.name >> v.version >> hex;
    for (std::size_t i = 0; i + 1 < hex.size(); i += 2) {
      v.bytes.push_back(static_cast<std::byte>(std::stoul(hex.substr(i, 2), nullptr, 16)));
    }
    out.push_back(std::move(v));
  }
  return out;
}

Frame only_frame(const Bytes& bytes) {
  const DatagramFrames d = parse_datagram(bytes);
  EXPECT_EQ(d.frames.size(), 1u) << d.first_problem;
  EXPECT_EQ(d.bad_checksum + d.malformed + d.unknown_message, 0);
  return d.frames.empty() ? Frame{} : d.frames.front();
}

TEST(MavlinkCodec, EveryNodeMavlinkFrameDecodesAndReencodesToTheSameBytes) {
  const auto all = vectors();
  ASSERT_EQ(all.size(), 9u);
  for (const auto& v : all) {
    const Frame f = only_frame(v.bytes);
    EXPECT_EQ(f.version, v.version) << v.name;
    EXPECT_EQ(f.system_id, 1) << v.name;
    EXPECT_EQ(f.component_id, 1) << v.name;
    Bytes again;
    const auto payload = [&]<typename M>(M) { return encode(decode<M>(f.payload)); };
    Bytes full;
    switch (f.message_id) {
      case Heartbeat::kId: full = payload(Heartbeat{}); break;
      case SystemTime::kId: full = payload(SystemTime{}); break;
      case ScaledImu::kId: full = payload(ScaledImu{}); break;
      case RawImu::kId: full = payload(RawImu{}); break;
      case HighresImu::kId: full = payload(HighresImu{}); break;
      case Timesync::kId: full = payload(Timesync{}); break;
      default: ADD_FAILURE() << v.name << ": message " << f.message_id;
    }
    again = v.version == 2 ? encode_v2(f.message_id, full, f.sequence, 1, 1) : encode_v1(f.message_id, full, f.sequence, 1, 1);
    EXPECT_EQ(again, v.bytes) << v.name << " v" << v.version;
  }
}

TEST(MavlinkCodec, TheFieldsAreTheOnesNodeMavlinkWasGiven) {
  std::map<std::string, std::vector<Frame>> by_name;
  for (const auto& v : vectors()) by_name[v.name].push_back(only_frame(v.bytes));

  const auto hb = decode<Heartbeat>(by_name["HEARTBEAT"][0].payload);
  EXPECT_EQ(hb.type, 2);
  EXPECT_EQ(hb.autopilot, 12);
  EXPECT_EQ(hb.base_mode, 81);
  EXPECT_EQ(hb.custom_mode, 65536u);
  EXPECT_EQ(hb.system_status, 4);
  EXPECT_EQ(hb.mavlink_version, 3);

  ASSERT_EQ(by_name["HIGHRES_IMU"].size(), 3u);
  for (int k : {0, 1}) {  // the same message in v2 and v1
    const auto imu = decode<HighresImu>(by_name["HIGHRES_IMU"][k].payload);
    EXPECT_EQ(imu.time_usec, 1234567890123u);
    EXPECT_EQ(imu.acc_m_s2, (std::array<float, 3>{0.125f, -0.25f, -9.80665f}));
    EXPECT_EQ(imu.gyro_rad_s, (std::array<float, 3>{0.001f, -0.002f, 0.5f}));
    EXPECT_EQ(imu.mag_gauss, (std::array<float, 3>{0.2f, 0.0f, 0.4f}));
    EXPECT_FLOAT_EQ(imu.abs_pressure_hpa, 1013.25f);
    EXPECT_FLOAT_EQ(imu.pressure_alt_m, 12.5f);
    EXPECT_FLOAT_EQ(imu.temperature_c, 31.5f);
    EXPECT_EQ(imu.fields_updated, HighresImu::kAccAndGyro);
  }
  EXPECT_EQ(by_name["HIGHRES_IMU"][0].payload.size(), 61u);  // v2: id 0 and the flags' high byte cut
  EXPECT_EQ(by_name["HIGHRES_IMU"][1].payload.size(), 63u);  // v1: whole
  const Frame& mostly_zero = by_name["HIGHRES_IMU"][2];
  EXPECT_EQ(mostly_zero.payload.size(), 20u);  // cut after zacc, the last non-zero field
  const auto z = decode<HighresImu>(mostly_zero.payload);  // the cut bytes read as zero
  EXPECT_EQ(z.time_usec, 5000000u);
  EXPECT_FLOAT_EQ(z.acc_m_s2[2], -9.81f);
  EXPECT_EQ(z.fields_updated, 0);

  const auto s = decode<ScaledImu>(by_name["SCALED_IMU"][0].payload);
  EXPECT_EQ(s.time_boot_ms, 42000u);
  EXPECT_EQ(s.acc_mg, (std::array<std::int16_t, 3>{12, -7, -1000}));
  EXPECT_EQ(s.gyro_mrad_s, (std::array<std::int16_t, 3>{3, -4, 250}));
  EXPECT_EQ(s.temperature_cdeg_c, 2550);

  const auto r = decode<RawImu>(by_name["RAW_IMU"][0].payload);
  EXPECT_EQ(r.time_usec, 42000123u);
  EXPECT_EQ(r.acc_raw, (std::array<std::int16_t, 3>{100, -200, -4096}));
  EXPECT_EQ(r.id, 1);
  EXPECT_EQ(r.temperature_cdeg_c, 2400);

  ASSERT_EQ(by_name["TIMESYNC"].size(), 2u);
  const auto request = decode<Timesync>(by_name["TIMESYNC"][0].payload);
  EXPECT_TRUE(request.is_request());
  EXPECT_EQ(request.ts1_ns, 1798189176204741000);
  EXPECT_EQ(request.target_system, 1);
  const auto reply = decode<Timesync>(by_name["TIMESYNC"][1].payload);
  EXPECT_FALSE(reply.is_request());
  EXPECT_EQ(reply.tc1_ns, 42000123456789);
  EXPECT_EQ(reply.ts1_ns, request.ts1_ns);

  const auto t = decode<SystemTime>(by_name["SYSTEM_TIME"][0].payload);
  EXPECT_EQ(t.time_unix_usec, 1798189176204741u);
  EXPECT_EQ(t.time_boot_ms, 42000u);
}

TEST(MavlinkCodec, SeveralFramesInOneDatagramAndGarbageBetween) {
  const auto all = vectors();
  Bytes datagram;
  datagram.push_back(std::byte{0x55});  // garbage before the first frame
  for (const auto& v : all) datagram.insert(datagram.end(), v.bytes.begin(), v.bytes.end());
  const DatagramFrames d = parse_datagram(datagram);
  EXPECT_EQ(d.frames.size(), all.size());
  EXPECT_EQ(d.malformed, 1);
  EXPECT_FALSE(d.first_problem.empty());
}

TEST(MavlinkCodec, AFlippedBitIsACountedChecksumErrorNotAFrame) {
  const auto all = vectors();
  for (std::size_t bit = 0; bit < 8 * all[1].bytes.size(); bit += 7) {
    Bytes b = all[1].bytes;
    if (bit / 8 < 2) continue;  // magic and length: other failure modes, tested below
    b[bit / 8] ^= static_cast<std::byte>(1u << (bit % 8));
    const DatagramFrames d = parse_datagram(b);
    EXPECT_TRUE(d.frames.empty()) << "bit " << bit;
    EXPECT_EQ(d.bad_checksum + d.unknown_message + d.malformed, 1) << "bit " << bit;
  }
}

TEST(MavlinkCodec, CutFramesUnknownMessagesAndSignaturesAreHandled) {
  const Bytes imu = vectors()[1].bytes;
  for (std::size_t n = 1; n < imu.size(); ++n) {  // every truncation
    const DatagramFrames d = parse_datagram(ByteSpan(imu.data(), n));
    EXPECT_TRUE(d.frames.empty());
    EXPECT_EQ(d.malformed, 1) << n;
  }
  // A signed v2 frame: the 13 signature bytes are skipped, the frame read.
  Bytes signed_frame = imu;
  signed_frame[2] = std::byte{kIncompatSigned};
  // The checksum covers the incompatibility flags: recompute it as a signer would.
  signed_frame.resize(signed_frame.size() - 2);
  const std::uint16_t crc =
      crc_x25_byte(HighresImu::kCrcExtra, crc_x25(ByteSpan(signed_frame).subspan(1)));
  signed_frame.push_back(static_cast<std::byte>(crc & 0xFF));
  signed_frame.push_back(static_cast<std::byte>(crc >> 8));
  signed_frame.insert(signed_frame.end(), kSignatureBytes, std::byte{0xAB});
  const DatagramFrames s = parse_datagram(signed_frame);
  ASSERT_EQ(s.frames.size(), 1u) << s.first_problem;
  EXPECT_TRUE(s.frames[0].signed_frame);
  EXPECT_EQ(decode<HighresImu>(s.frames[0].payload).time_usec, 1234567890123u);
  // An unknown message id is skipped and counted.
  Bytes unknown = imu;
  unknown[7] = std::byte{0xEE};
  EXPECT_EQ(parse_datagram(unknown).unknown_message, 1);
  // A payload longer than its message is refused by name.
  EXPECT_THROW(decode<Timesync>(Bytes(19, std::byte{1})), MessageError);
}

}  // namespace
}  // namespace thermolio::mavlink
