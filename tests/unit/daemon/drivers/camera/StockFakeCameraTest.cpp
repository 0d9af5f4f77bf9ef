// The driver against a camera nobody here wrote: Aravis's stock arv-fake-gv-camera-0.8, started by the test
// on 127.0.0.1. Its frames are Aravis's documented Mono16 test pattern, which the test recomputes.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "daemon/drivers/camera/AravisCamera.hpp"
#include "tests/unit/daemon/drivers/camera/GigETestSupport.hpp"

extern char** environ;

namespace thermolio::drivers::camera::gige_test {
namespace {

using namespace std::chrono_literals;

// Runs arv-fake-gv-camera-0.8 -i 127.0.0.1 -s <serial> for the life of the object.
class StockFakeCamera {
 public:
  explicit StockFakeCamera(const std::string& serial) {
    const std::string tool = ARV_FAKE_GV_CAMERA;
    std::vector<std::string> args = {tool, "-i", "127.0.0.1", "-s", serial};
    std::vector<char*> argv;
    for (std::string& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    if (tool.empty() || posix_spawn(&pid_, tool.c_str(), nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~StockFakeCamera() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    for (int i = 0; i < 100; ++i) {
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) return;
      std::this_thread::sleep_for(20ms);
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
};

AravisCameraConfig stock_config(const std::string& serial) {
  AravisCameraConfig config;
  config.selector.serial_number = serial;
  config.pixel_format = "Mono16";
  config.frame_rate_hz = 50.0;
  config.width_px = 640;  // the stock camera starts at 512 x 512 Mono8
  config.height_px = 512;
  config.reconnect_period_s = 0.2;
  return config;
}

TEST(StockFakeCamera, StreamsAtTheSetRateSizeAndFormat) {
  StockFakeCamera tool("TLSTOCK1");
  ASSERT_TRUE(tool.started()) << "cannot run " << ARV_FAKE_GV_CAMERA << " (Debian package aravis-tools)";
  FrameCollector collector;
  AravisCamera camera(stock_config("TLSTOCK1"), collector.callback());
  camera.start();
  const std::vector<ThermalFrame> frames = collector.wait_for(26, 15s);
  const auto status = camera.status().front();
  camera.stop();
  ASSERT_GE(frames.size(), 26u) << status.detail;
  // On an idle host nothing is lost; on a loaded one (parallel tests) the kernel may drop a GVSP packet
  // from a full socket buffer and a frame is incomplete. Such frames must be counted, never delivered, and
  // stay rare.
  EXPECT_LE(status.dropped, frames.size() / 5) << status.detail;
  EXPECT_EQ(status.malformed, 0u);
  uint64_t id_gaps = 0;

  for (size_t k = 0; k < frames.size(); ++k) {
    const ThermalFrame& frame = frames[k];
    ASSERT_EQ(frame.width, 640u);
    ASSERT_EQ(frame.height, 512u);
    ASSERT_EQ(frame.pixel_format, "Mono16");
    ASSERT_EQ(frame.pixels.size(), 640u * 512u);
    if (k > 0) {
      // 16-bit block ids, 0 skipped on wrap; a missing id is a frame the driver counted as dropped.
      const uint64_t expected = frames[k - 1].frame_number == 0xFFFF ? 1 : frames[k - 1].frame_number + 1;
      if (frame.frame_number != expected) {
        const uint64_t previous = frames[k - 1].frame_number;
        id_gaps += frame.frame_number > previous ? frame.frame_number - previous - 1
                                                 : (0xFFFF - previous) + (frame.frame_number - 1);  // wrapped
      }
    }
    // The stock camera stamps a frame with the host's CLOCK_REALTIME (g_get_real_time, us) before drawing
    // and sending it, on this same host: its device clock is the host clock, and the receive time is later
    // by the drawing and sending (ms; over 100 ms seen on a loaded host, hence the loose bound, which
    // still tells the host clock from any other).
    const int64_t receive_minus_device_ns = frame.host_receive_ns - frame.device_stamp_ns;
    EXPECT_GE(receive_minus_device_ns, 0);
    EXPECT_LT(receive_minus_device_ns, 2'000'000'000);
    // Aravis's fake-camera Mono16 ramp at default gain and exposure (scale 1):
    // DN(x, y) = 256 * (x + y + frame id) mod 65535.
    size_t differing = 0;
    for (uint32_t y = 0; y < frame.height; y += 37) {
      for (uint32_t x = 0; x < frame.width; x += 13) {
        const uint16_t expected = static_cast<uint16_t>((256u * (x + y + frame.frame_number)) % 65535u);
        differing += frame.pixels[y * frame.width + x] != expected ? 1 : 0;
      }
    }
    EXPECT_EQ(differing, 0u) << "frame " << frame.frame_number;
  }
  EXPECT_LE(id_gaps, status.dropped) << "frames missing from the stream but not counted as dropped";
  // The camera's pacing, from its own timestamps (not the test's clock): 50 Hz is a 20 ms period. The fake
  // camera's thread sleeps to the next period boundary; on a loaded host it wakes late and skips slots
  // (intervals of 40 ms and, after a late one, shorter), so only bounds are robust: never faster than the
  // set rate, and clearly faster than the 25 Hz (40 ms) the camera runs at when the rate is not applied.
  const double mean_s = static_cast<double>(frames.back().device_stamp_ns - frames.front().device_stamp_ns) *
                        1e-9 / static_cast<double>(frames.size() - 1);
  EXPECT_GE(mean_s, 0.019);
  EXPECT_LE(mean_s, 0.036);
  std::printf("stock fake camera: %zu frames, mean device-stamp interval %.3f ms\n", frames.size(), mean_s * 1e3);
}

TEST(StockFakeCamera, RefusedPixelFormatIsAnErrorNamingIt) {
  StockFakeCamera tool("TLSTOCK2");
  ASSERT_TRUE(tool.started());
  FrameCollector collector;
  AravisCameraConfig config = stock_config("TLSTOCK2");
  config.pixel_format = "Mono14";  // the stock camera's GenICam XML has no Mono14
  AravisCamera camera(config, collector.callback());
  camera.start();
  ASSERT_TRUE(eventually([&] { return state_of(camera) == thermolio_msg_SENSOR_ERROR; }, 10s))
      << camera.status().front().detail;
  const auto status = camera.status().front();
  camera.stop();
  EXPECT_NE(status.detail.find("Mono14"), std::string::npos) << status.detail;
  EXPECT_EQ(collector.size(), 0u);
}

}  // namespace
}  // namespace thermolio::drivers::camera::gige_test
