// Our simulated camera (sim/gige, a real GigE Vision device on 127.0.0.1) read by our driver
// (daemon/drivers/camera) through Aravis: the DN the frame source wrote must arrive bit for bit, with the
// device timestamps the server's DeviceClock gives, and the driver must survive the camera going away.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "daemon/drivers/camera/AravisCamera.hpp"
#include "sim/gige/GigECameraServer.hpp"
#include "tests/unit/daemon/drivers/camera/GigETestSupport.hpp"

namespace thermolio::drivers::camera::gige_test {
namespace {

using namespace std::chrono_literals;
using sim::gige::FrameRequest;
using sim::gige::GigECameraServer;
using sim::gige::GigECameraServerConfig;

// The DN the source writes for pixel i of frame n: every pixel and every frame different, all 16 bits used.
uint16_t pattern(uint64_t frame_index, size_t pixel, uint16_t mask) {
  return static_cast<uint16_t>((pixel * 2654435761u + frame_index * 40503u) & mask);
}

// What the server sent, by block id.
struct SentFrames {
  std::mutex mutex;
  std::map<uint64_t, FrameRequest> by_block;  // pixels span not kept valid; only the metadata is used

  sim::gige::FrameSource source(uint16_t mask = 0xFFFF) {
    return [this, mask](const FrameRequest& frame) {
      for (size_t i = 0; i < frame.pixels.size(); ++i) frame.pixels[i] = pattern(frame.frame_index, i, mask);
      std::lock_guard lock(mutex);
      FrameRequest copy = frame;
      copy.pixels = {};
      by_block[frame.block_id] = copy;
    };
  }
  std::optional<FrameRequest> find(uint64_t block_id) {
    std::lock_guard lock(mutex);
    const auto it = by_block.find(block_id);
    if (it == by_block.end()) return std::nullopt;
    return it->second;
  }
};

GigECameraServerConfig server_config(const std::string& serial) {
  GigECameraServerConfig config;
  config.interface = "127.0.0.1";
  config.serial_number = serial;
  config.frame_rate_hz = 50.0;
  return config;
}

AravisCameraConfig driver_config() {
  AravisCameraConfig config;
  config.frame_rate_hz = 50.0;
  config.stall_timeout_s = 0.3;
  config.lost_timeout_s = 1.0;
  config.reconnect_period_s = 0.2;
  return config;
}

void expect_frame_as_sent(const ThermalFrame& frame, SentFrames& sent, uint16_t mask) {
  const std::optional<FrameRequest> request = sent.find(frame.frame_number);
  ASSERT_TRUE(request) << "block " << frame.frame_number << " was never sent";
  ASSERT_EQ(frame.width, 640u);
  ASSERT_EQ(frame.height, 512u);
  ASSERT_EQ(frame.pixels.size(), 640u * 512u);
  EXPECT_EQ(frame.device_stamp_ns, request->device_stamp_ns);
  size_t differing = 0;
  for (size_t i = 0; i < frame.pixels.size(); ++i) {
    differing += frame.pixels[i] != pattern(request->frame_index, i, mask) ? 1 : 0;
  }
  EXPECT_EQ(differing, 0u) << "block " << frame.frame_number;
}

TEST(GigELoopback, FramesArriveBitExactWithTheServersDeviceStamps) {
  SentFrames sent;
  GigECameraServerConfig server_cfg = server_config("TLLOOP01");
  server_cfg.device_clock.device_clock_at_start_s = 1000.0;
  server_cfg.device_clock.drift_ppm = 50.0;
  GigECameraServer server(server_cfg, sent.source());
  server.start();

  FrameCollector collector;
  AravisCameraConfig config = driver_config();
  config.selector.serial_number = "TLLOOP01";  // found by broadcast discovery on loopback
  AravisCamera camera(config, collector.callback());
  camera.start();
  const std::vector<ThermalFrame> frames = collector.wait_for(30, 10s);
  camera.stop();
  ASSERT_GE(frames.size(), 30u) << camera.status().front().detail;

  const sim::gige::DeviceClock clock = server.device_clock();
  for (size_t k = 0; k < frames.size(); ++k) {
    expect_frame_as_sent(frames[k], sent, 0xFFFF);
    EXPECT_EQ(frames[k].pixel_format, "Mono16");
    if (k > 0) {
      EXPECT_EQ(frames[k].frame_number, frames[k - 1].frame_number + 1);  // no wrap in 30 frames
    }
    // Device stamps follow the configured clock: 1000 s at the server's start, +50 ppm.
    const FrameRequest request = *sent.find(frames[k].frame_number);
    EXPECT_EQ(frames[k].device_stamp_ns, clock.device_ns(request.host_time_ns));
    // Frames are exposed on the 20 ms boundaries of the host's real-time clock.
    EXPECT_EQ(request.host_time_ns % 20'000'000, 0) << request.host_time_ns;
  }
  EXPECT_GE(frames.front().device_stamp_ns, 1'000'000'000'000);
  EXPECT_LT(frames.front().device_stamp_ns, 1'000'000'000'000 + 60'000'000'000);

  // Once ClockSync locked (20 frames), a mapped stamp lies between the frame's true host time and its
  // receive time: the fit follows the lower envelope of (receive - device), so it is never later than a
  // receive in its window, and the smallest delays are >= 0, so it is not earlier than the truth (1-2 ms
  // of slack for fit and extrapolation). The delay includes the source's rendering: the fake camera stamps
  // a frame before asking for its pixels and sends after; that is a constant latency ClockSync cannot see
  // (fixed_offset_s), as a real camera's readout is.
  std::vector<double> errors_s;
  for (const ThermalFrame& frame : frames) {
    if (!frame.host_stamp_mapped) continue;
    const FrameRequest request = *sent.find(frame.frame_number);
    const int64_t error_ns = frame.host_stamp_ns - request.host_time_ns;
    EXPECT_GE(error_ns, -2'000'000) << "block " << frame.frame_number;
    EXPECT_LE(frame.host_stamp_ns, frame.host_receive_ns + 1'000'000) << "block " << frame.frame_number;
    errors_s.push_back(static_cast<double>(error_ns) * 1e-9);
  }
  ASSERT_GE(errors_s.size(), 5u);
  std::sort(errors_s.begin(), errors_s.end());
  std::printf("host-time mapping: %zu mapped frames, mapped - true: median %.3f ms, max %.3f ms\n", errors_s.size(),
              errors_s[errors_s.size() / 2] * 1e3, errors_s.back() * 1e3);

  const auto status = camera.status().front();
  EXPECT_EQ(status.dropped, 0u);
  EXPECT_EQ(status.malformed, 0u);
  EXPECT_GE(status.received, 30u);
}

TEST(GigELoopback, Mono14ThroughThePatchedGenICamXml) {
  SentFrames sent;
  GigECameraServer server(server_config("TLLOOP14"), sent.source(0x3FFF));
  server.start();
  FrameCollector collector;
  AravisCameraConfig config = driver_config();
  config.selector.ip_address = "127.0.0.1";  // opened directly, no discovery
  config.pixel_format = "Mono14";
  AravisCamera camera(config, collector.callback());
  camera.start();
  const std::vector<ThermalFrame> frames = collector.wait_for(5, 10s);
  camera.stop();
  ASSERT_GE(frames.size(), 5u) << camera.status().front().detail;
  for (const ThermalFrame& frame : frames) {
    EXPECT_EQ(frame.pixel_format, "Mono14");
    expect_frame_as_sent(frame, sent, 0x3FFF);
  }
}

TEST(GigELoopback, LostWhenTheCameraStopsAndStreamingAgainAfterRestart) {
  SentFrames sent;
  GigECameraServer server(server_config("TLLOOP02"), sent.source());
  server.start();
  FrameCollector collector;
  AravisCameraConfig config = driver_config();
  config.selector.ip_address = "127.0.0.1";
  config.selector.serial_number = "TLLOOP02";
  AravisCamera camera(config, collector.callback());
  camera.start();
  ASSERT_TRUE(eventually([&] { return state_of(camera) == thermolio_msg_SENSOR_STREAMING; }, 10s))
      << camera.status().front().detail;

  server.stop();
  const auto stopped_at = std::chrono::steady_clock::now();
  // lost_timeout_s = 1 s; the bound leaves room for Aravis's heartbeat and a loaded machine.
  ASSERT_TRUE(eventually([&] { return state_of(camera) == thermolio_msg_SENSOR_LOST; }, 5s))
      << camera.status().front().detail;
  const double lost_after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped_at).count();
  std::printf("LOST %.2f s after the camera stopped\n", lost_after_s);
  const size_t before_restart = collector.size();

  server.start();  // a power cycle: new device clock, block ids from 65401 again
  ASSERT_TRUE(eventually([&] { return state_of(camera) == thermolio_msg_SENSOR_STREAMING; }, 15s))
      << camera.status().front().detail;
  const std::vector<ThermalFrame> frames = collector.wait_for(before_restart + 3, 5s);
  ASSERT_GE(frames.size(), before_restart + 3);
  const auto status = camera.status().front();
  EXPECT_EQ(status.reconnects, 1u);
  EXPECT_EQ(status.malformed, 0u);
  camera.stop();
  expect_frame_as_sent(frames.back(), sent, 0xFFFF);
}

TEST(GigELoopback, UnknownSerialKeepsSearchingAndSaysWhichCamera) {
  SentFrames sent;
  GigECameraServer server(server_config("TLLOOP03"), sent.source());
  server.start();
  FrameCollector collector;
  AravisCameraConfig config = driver_config();
  config.selector.serial_number = "NOSUCHCAM9";
  AravisCamera camera(config, collector.callback());
  camera.start();
  ASSERT_TRUE(eventually([&] { return camera.status().front().detail.find("no camera") != std::string::npos; }, 5s));
  const auto status = camera.status().front();
  camera.stop();
  EXPECT_EQ(status.state, thermolio_msg_SENSOR_SEARCHING);
  EXPECT_NE(status.detail.find("NOSUCHCAM9"), std::string::npos) << status.detail;
  EXPECT_NE(status.detail.find("TLLOOP03"), std::string::npos) << status.detail;  // what was found instead
  EXPECT_EQ(collector.size(), 0u);
}

TEST(GigELoopback, LostPacketsAreCountedAsDroppedAndNeverDelivered) {
  SentFrames sent;
  GigECameraServerConfig server_cfg = server_config("TLLOOP04");
  // 640 x 512 x 2 bytes in ~470 packets: 0.2 % loss leaves about 40 % of the frames whole.
  server_cfg.gvsp_lost_packet_ratio = 0.002;
  GigECameraServer server(server_cfg, sent.source());
  server.start();
  FrameCollector collector;
  AravisCameraConfig config = driver_config();
  config.selector.ip_address = "127.0.0.1";
  AravisCamera camera(config, collector.callback());
  camera.start();
  ASSERT_TRUE(eventually([&] { return camera.status().front().dropped >= 5 && collector.size() >= 3; }, 15s))
      << camera.status().front().detail << " dropped " << camera.status().front().dropped;
  camera.stop();
  for (const ThermalFrame& frame : collector.wait_for(0, 0ms)) expect_frame_as_sent(frame, sent, 0xFFFF);
}

TEST(GigECameraServer, RefusesAnUnknownInterfaceAndATakenPort) {
  SentFrames sent;
  GigECameraServerConfig config = server_config("TLLOOP05");
  config.interface = "no-such-if0";
  GigECameraServer nowhere(config, sent.source());
  try {
    nowhere.start();
    FAIL() << "started on a missing interface";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("no-such-if0"), std::string::npos) << error.what();
  }

  GigECameraServer first(server_config("TLLOOP06"), sent.source());
  first.start();
  GigECameraServer second(server_config("TLLOOP07"), sent.source());
  try {
    second.start();
    FAIL() << "two cameras on one GVCP port";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("3956"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(second.running());
}

TEST(GigECameraServer, RejectsBadConfiguration) {
  SentFrames sent;
  GigECameraServerConfig config = server_config("TLLOOP08");
  config.pixel_format = "Mono12";
  EXPECT_THROW(GigECameraServer(config, sent.source()), std::invalid_argument);
  config = server_config("SERIAL-LONGER-THAN-15");
  EXPECT_THROW(GigECameraServer(config, sent.source()), std::invalid_argument);
  EXPECT_THROW(GigECameraServer(server_config("TLLOOP09"), nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::drivers::camera::gige_test
