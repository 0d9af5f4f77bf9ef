// RawCapture over real DDS on a private loopback domain: what a rig publishes on the raw topics while the
// capture runs is in the file, only for its own device, and reads back through the daemon's own replay
// source (what `thermolio-daemon --replay` and the offline procedures use) with the published stamps.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <mutex>

#include "common/dds/Writer.hpp"
#include "common/livox/DataPacket.hpp"
#include "daemon/calib/RawCapture.hpp"
#include "daemon/replay/ReplaySource.hpp"
#include "tests/unit/common/dds/LoopbackDomain.hpp"
#include "tests/unit/support/ExpectThrow.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::daemon {
namespace {

namespace fs = std::filesystem;
using dds::testing::eventually;

std::vector<uint8_t> livox_packet(int64_t device_ns) {
  livox::DataPacketHeader h;
  h.data_type = static_cast<uint8_t>(livox::DataType::kExtendedCartesian);
  h.timestamp_raw = static_cast<uint64_t>(device_ns);
  std::vector<livox::CartesianSample> samples(96);
  for (int i = 0; i < 96; ++i) samples[size_t(i)] = {1000 + i, -2000, 300, uint8_t(i), 0};
  const auto bytes = livox::encode_data_packet(h, samples);
  return {reinterpret_cast<const uint8_t*>(bytes.data()),
          reinterpret_cast<const uint8_t*>(bytes.data()) + bytes.size()};
}

// Publishes like the daemon's RawPublisher: stamp_ns as the source time.
struct RawWriters {
  explicit RawWriters(dds::Participant& p) : lidar(p), imu(p), thermal(p) {}
  void write(const std::string& device, int64_t t) {
    const std::string model = "avia", format = "Mono16";
    auto packet = livox_packet(t % 1'000'000'000'000);
    thermolio_msg_RawLidarPacket l{};
    l.device_id = dds::borrow(device);
    l.stamp_ns = t;
    l.device_stamp_ns = t % 1'000'000'000'000;
    l.receive_ns = t + 1000;
    l.sensor_model = dds::borrow(model);
    l.packet = dds::borrow_sequence<dds_sequence_octet>(std::span(packet));
    lidar.write(l, t);
    thermolio_msg_RawImu m{};
    m.device_id = dds::borrow(device);
    m.stamp_ns = t + 1;
    m.linear_acceleration_g = {0, 0, 1};
    imu.write(m, t + 1);
    std::vector<uint16_t> pixels(8 * 4, 1234);
    thermolio_msg_RawThermalFrame f{};
    f.device_id = dds::borrow(device);
    f.stamp_ns = t + 2;
    f.width = 8;
    f.height = 4;
    f.pixel_format = dds::borrow(format);
    f.pixels = dds::borrow_sequence<dds_sequence_uint16>(std::span(pixels));
    thermal.write(f, t + 2);
  }
  dds::Writer<thermolio_msg_RawLidarPacket> lidar;
  dds::Writer<thermolio_msg_RawImu> imu;
  dds::Writer<thermolio_msg_RawThermalFrame> thermal;
};

fs::path temp_dir() {
  // This program's scratch folder, removed at exit.
  static const thermolio::test::ScratchDir dir("thermolio-raw-capture");
  return dir.path();
}

TEST(RawCapture, RecordsItsDevicesRawTopicsInTheFormatTheReplayReads) {
  dds::Participant daemon_side{dds::ParticipantConfig{}};
  RawWriters writers(daemon_side);  // the daemon's own raw publisher: local delivery
  const fs::path file = temp_dir() / "sub" / "capture.mcap";
  RawCaptureConfig config;
  config.path = file;
  config.device_id = "rig-a";
  config.duration_s = 2.5;  // ample time for the samples below, even on a loaded machine
  std::atomic<int> done_calls{0};
  RawCapture capture(daemon_side, config, [&](const RawCaptureProgress& p) {
    EXPECT_EQ(p.state, RawCaptureProgress::State::Done);
    ++done_calls;
  });
  ASSERT_TRUE(eventually([&] {
    return writers.lidar.matched_readers() >= 1 && writers.imu.matched_readers() >= 1 &&
           writers.thermal.matched_readers() >= 1;
  }));
  constexpr int kSamples = 25;
  const int64_t t0 = 1'766'000'000'000'000'000;
  for (int i = 0; i < kSamples; ++i) {
    writers.write("rig-a", t0 + int64_t(i) * 10'000'000);
    writers.write("rig-b", t0 + int64_t(i) * 10'000'000 + 5);  // another rig's: not ours to record
  }
  ASSERT_TRUE(eventually([&] { return capture.finished(); }, std::chrono::seconds(20)));
  EXPECT_EQ(done_calls.load(), 1);
  const RawCaptureProgress p = capture.progress();
  EXPECT_EQ(p.state, RawCaptureProgress::State::Done) << p.error;
  EXPECT_EQ(p.lidar_packets, uint64_t(kSamples));
  EXPECT_EQ(p.imu_samples, uint64_t(kSamples));
  EXPECT_EQ(p.thermal_frames, uint64_t(kSamples));
  EXPECT_EQ(p.first_stamp_ns, t0);
  EXPECT_EQ(p.last_stamp_ns, t0 + int64_t(kSamples - 1) * 10'000'000 + 2);
  EXPECT_GE(p.elapsed_s, 2.5);
  EXPECT_EQ(p.bytes, fs::file_size(file));

  // Read back by the replay source, as `thermolio-daemon --replay FILE` would.
  std::mutex mutex;
  std::vector<int64_t> lidar_stamps, imu_stamps, thermal_stamps;
  drivers::LidarCallbacks lidar;
  lidar.on_points = [&](const drivers::LidarPacket& packet) {
    std::lock_guard lock(mutex);
    lidar_stamps.push_back(packet.host_stamp_ns);
    EXPECT_EQ(packet.parsed->points.size(), 96u);
  };
  lidar.on_imu = [&](const drivers::ImuReading& r) {
    std::lock_guard lock(mutex);
    imu_stamps.push_back(r.host_stamp_ns);
  };
  ReplaySource replay(ReplayConfig{file, "", 0.0}, lidar, [&](drivers::ThermalFrame&& f) {
    std::lock_guard lock(mutex);
    thermal_stamps.push_back(f.host_stamp_ns);
    EXPECT_EQ(f.pixels.at(0), 1234);
  });
  replay.start();
  ASSERT_TRUE(replay.wait_finished(10));
  std::lock_guard lock(mutex);
  ASSERT_EQ(lidar_stamps.size(), size_t(kSamples)) << "only rig-a's samples, every one";
  ASSERT_EQ(imu_stamps.size(), size_t(kSamples));
  ASSERT_EQ(thermal_stamps.size(), size_t(kSamples));
  for (int i = 0; i < kSamples; ++i) {
    EXPECT_EQ(lidar_stamps[size_t(i)], t0 + int64_t(i) * 10'000'000);
    EXPECT_EQ(imu_stamps[size_t(i)], t0 + int64_t(i) * 10'000'000 + 1);
    EXPECT_EQ(thermal_stamps[size_t(i)], t0 + int64_t(i) * 10'000'000 + 2);
  }
}

TEST(RawCapture, CancelClosesAReadableFile) {
  dds::Participant daemon_side{dds::ParticipantConfig{}};
  RawCaptureConfig config;
  config.path = temp_dir() / "cancelled.mcap";
  config.device_id = "rig-a";
  config.duration_s = 60;
  RawCapture capture(daemon_side, config);
  capture.cancel();
  ASSERT_TRUE(eventually([&] { return capture.finished(); }));
  EXPECT_EQ(capture.progress().state, RawCaptureProgress::State::Failed);
  EXPECT_EQ(capture.progress().error, "cancelled");
  EXPECT_GT(fs::file_size(config.path), 0u);
}

TEST(RawCapture, BadSettingsAreRefusedByName) {
  dds::Participant p{dds::ParticipantConfig{}};
  RawCaptureConfig c;
  c.path = temp_dir() / "x.mcap";
  c.device_id = "rig-a";
  for (const double d : {0.0, -1.0, 601.0, std::nan("")}) {
    c.duration_s = d;
    SCOPED_TRACE("duration " + std::to_string(d));
    test::expect_throw_naming([&] { RawCapture capture(p, c); }, "duration_s");
  }
  c.duration_s = 1;
  c.path = "/proc/forbidden/x.mcap";
  EXPECT_ANY_THROW(RawCapture(p, c));
}

}  // namespace
}  // namespace thermolio::daemon
