// ReplaySource against files written independently here (McapWriter + Cyclone's CDR, the layout
// thermolio-record writes): every raw sample comes back with its recorded stamps, in order, bad messages are
// counted and skipped, and a file without raw topics is refused with its name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <vector>

#include "common/dds/Cdr.hpp"
#include "common/livox/DataPacket.hpp"
#include "common/mcap/McapWriter.hpp"
#include "common/recording/TopicChannels.hpp"
#include "daemon/replay/ReplaySource.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::daemon {
namespace {

namespace fs = std::filesystem;

struct Delivered {
  std::mutex mutex;
  std::vector<int64_t> lidar_stamps, imu_stamps, thermal_stamps;
  std::vector<std::vector<uint8_t>> lidar_bytes;
  std::vector<size_t> lidar_points;
  std::vector<float> imu_gyro_x;
  std::vector<uint16_t> first_pixels;
};

fs::path temp_file(const std::string& name) {
  // This program's scratch folder, removed at exit.
  static const thermolio::test::ScratchDir dir("thermolio-replay-test");
  return dir / name;
}

std::vector<uint8_t> livox_packet(int64_t device_ns, int n) {
  livox::DataPacketHeader h;
  h.data_type = static_cast<uint8_t>(livox::DataType::kExtendedCartesian);
  h.timestamp_raw = static_cast<uint64_t>(device_ns);
  std::vector<livox::CartesianSample> samples(96);
  for (int i = 0; i < 96; ++i) samples[size_t(i)] = {1000 + i, -2000 + n, 300, uint8_t(i), 0};
  const auto bytes = livox::encode_data_packet(h, samples);
  return {reinterpret_cast<const uint8_t*>(bytes.data()), reinterpret_cast<const uint8_t*>(bytes.data()) + bytes.size()};
}

// Writes `n` of each raw kind for device "rig-a" and a pose for "rig-b" (not raw: ignored), with a
// corrupt lidar message in the middle when `corrupt` is set.
void write_recording(const fs::path& path, int n, bool corrupt, std::vector<std::vector<uint8_t>>* packets) {
  mcap::McapWriter writer;
  writer.open(path);
  recording::TopicChannels channels(writer);
  const std::string device = "rig-a", model = "avia", format = "Mono16";
  for (int i = 0; i < n; ++i) {
    const int64_t t = 1'765'000'000'000'000'000 + int64_t(i) * 10'000'000;
    auto packet = livox_packet(5'000'000'000 + i * 400'000, i);
    thermolio_msg_RawLidarPacket l{};
    l.device_id = dds::borrow(device);
    l.stamp_ns = t;
    l.device_stamp_ns = 5'000'000'000 + i * 400'000;
    l.receive_ns = t + 1000;
    l.sensor_model = dds::borrow(model);
    l.packet = dds::borrow_sequence<dds_sequence_octet>(std::span(packet));
    channels.write(l, device, t);
    packets->push_back(packet);
    if (corrupt && i == n / 2) {
      const std::vector<uint8_t> junk{0, 1, 0, 0, 0xff, 0xff, 0xff, 0x7f};
      channels.write(dds::topic_spec(dds::TopicId::RawLidar), device, t, t, junk);
    }
    thermolio_msg_RawImu m{};
    m.device_id = dds::borrow(device);
    m.stamp_ns = t + 1;
    m.angular_velocity_rad_s = {0.5 * i, 0, 0};
    m.linear_acceleration_g = {0, 0, 1};
    channels.write(m, device, t + 1);
    std::vector<uint16_t> pixels(8 * 4, uint16_t(1000 + i));
    thermolio_msg_RawThermalFrame f{};
    f.device_id = dds::borrow(device);
    f.stamp_ns = t + 2;
    f.frame_number = uint64_t(i);
    f.width = 8;
    f.height = 4;
    f.pixel_format = dds::borrow(format);
    f.pixels = dds::borrow_sequence<dds_sequence_uint16>(std::span(pixels));
    channels.write(f, device, t + 2);
    const std::string other = "rig-b";
    thermolio_msg_RawImu o{};
    o.device_id = dds::borrow(other);
    o.stamp_ns = t;
    channels.write(o, other, t);
  }
  writer.close();
}

ReplaySource make_source(const fs::path& path, Delivered& out, const std::string& device = "rig-a") {
  drivers::LidarCallbacks lidar;
  lidar.on_points = [&out](const drivers::LidarPacket& p) {
    std::lock_guard lock(out.mutex);
    out.lidar_stamps.push_back(p.host_stamp_ns);
    out.lidar_bytes.emplace_back(p.bytes.begin(), p.bytes.end());
    out.lidar_points.push_back(p.parsed->points.size());
  };
  lidar.on_imu = [&out](const drivers::ImuReading& r) {
    std::lock_guard lock(out.mutex);
    out.imu_stamps.push_back(r.host_stamp_ns);
    out.imu_gyro_x.push_back(r.sample.gyro_x_rad_s);
  };
  auto thermal = [&out](drivers::ThermalFrame&& f) {
    std::lock_guard lock(out.mutex);
    out.thermal_stamps.push_back(f.host_stamp_ns);
    out.first_pixels.push_back(f.pixels.at(0));
  };
  return ReplaySource(ReplayConfig{path, device, 0.0}, lidar, thermal);
}

TEST(ReplaySource, DeliversEveryRawSampleWithItsRecordedStamps) {
  const fs::path path = temp_file("all.mcap");
  std::vector<std::vector<uint8_t>> packets;
  write_recording(path, 20, false, &packets);
  Delivered out;
  ReplaySource source = make_source(path, out);
  source.start();
  ASSERT_TRUE(source.wait_finished(10));
  ASSERT_EQ(out.lidar_stamps.size(), 20u);
  ASSERT_EQ(out.imu_stamps.size(), 20u) << "rig-b's IMU must not be replayed for rig-a";
  ASSERT_EQ(out.thermal_stamps.size(), 20u);
  for (int i = 0; i < 20; ++i) {
    const int64_t t = 1'765'000'000'000'000'000 + int64_t(i) * 10'000'000;
    EXPECT_EQ(out.lidar_stamps[size_t(i)], t);
    EXPECT_EQ(out.imu_stamps[size_t(i)], t + 1);
    EXPECT_EQ(out.thermal_stamps[size_t(i)], t + 2);
    EXPECT_EQ(out.lidar_bytes[size_t(i)], packets[size_t(i)]);
    EXPECT_EQ(out.lidar_points[size_t(i)], 96u);
    EXPECT_FLOAT_EQ(out.imu_gyro_x[size_t(i)], 0.5f * float(i));
    EXPECT_EQ(out.first_pixels[size_t(i)], 1000 + i);
  }
  const auto status = source.status();
  ASSERT_EQ(status.size(), 3u);
  for (const auto& s : status) {
    EXPECT_EQ(s.state, thermolio_msg_SENSOR_CONNECTED) << s.name;
    EXPECT_THAT(s.detail, ::testing::HasSubstr("finished"));
    EXPECT_EQ(s.received, 20u);
    EXPECT_EQ(s.malformed, 0u);
  }
}

TEST(ReplaySource, CountsAndSkipsACorruptMessage) {
  const fs::path path = temp_file("corrupt.mcap");
  std::vector<std::vector<uint8_t>> packets;
  write_recording(path, 10, true, &packets);
  Delivered out;
  ReplaySource source = make_source(path, out);
  source.start();
  ASSERT_TRUE(source.wait_finished(10));
  EXPECT_EQ(out.lidar_stamps.size(), 10u);
  EXPECT_EQ(source.status()[0].malformed, 1u);
}

TEST(ReplaySource, RefusesAFileWithoutRawTopicsNamingIt) {
  const fs::path path = temp_file("none.mcap");
  std::vector<std::vector<uint8_t>> packets;
  write_recording(path, 2, false, &packets);
  Delivered out;
  EXPECT_THAT([&] { make_source(path, out, "rig-zzz"); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("none.mcap")));
  const fs::path not_mcap = temp_file("text.mcap");
  { std::ofstream(not_mcap) << "hello"; }
  EXPECT_ANY_THROW(make_source(not_mcap, out));
}

TEST(ReplaySource, RealTimePacingFollowsLogTimes) {
  const fs::path path = temp_file("paced.mcap");
  std::vector<std::vector<uint8_t>> packets;
  write_recording(path, 11, false, &packets);  // 100 ms of log time
  Delivered out;
  drivers::LidarCallbacks none;
  ReplaySource source(ReplayConfig{path, "rig-a", 0.5}, none, nullptr);  // half speed: >= 200 ms
  const auto t0 = std::chrono::steady_clock::now();
  source.start();
  ASSERT_TRUE(source.wait_finished(10));
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(195));
}

}  // namespace
}  // namespace thermolio::daemon
