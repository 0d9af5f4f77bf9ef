// The publisher end to end over a loopback DDS domain: a blackbody scene of two known temperatures (a 30 degC
// background and a 45 degC square over a quarter of the image), rendered to DN through the radiometric model
// and offered at 50 Hz, comes out on thermolio/thermal_image at about preview.rate_hz of wall time, stamped
// with its frames' exposures, as a PNG of the camera's size whose grey levels read back to the two
// temperatures; after set_radiometry (a calibration change) the same DN read as other temperatures.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thread>
#include <vector>

#include "common/dds/Participant.hpp"
#include "common/dds/Reader.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "daemon/preview/ThermalPreviewPublisher.hpp"
#include "tests/unit/common/dds/LoopbackDomain.hpp"
#include "tests/unit/support/ExpectThrow.hpp"

namespace thermolio::daemon {
namespace {

constexpr int kWidth = 64, kHeight = 48;
constexpr double kBackgroundC = 30.0, kSquareC = 45.0;
constexpr int64_t kMs = 1'000'000, kT0 = 1'765'000'000'000'000'000;

radiometry::RadiometricParameters camera_radiometry(double gain_k = 280.0) {
  radiometry::RadiometricParameters p;
  p.gain_k = gain_k;
  p.offset_b = -1500.0;
  return p;
}

bool in_square(int x, int y) {
  return x >= kWidth / 4 && x < 3 * kWidth / 4 && y >= kHeight / 4 && y < 3 * kHeight / 4;
}

drivers::ThermalFrame blackbody_frame(int64_t stamp_ns, uint64_t number) {
  const radiometry::RadiometricModel truth(camera_radiometry());
  const auto background = static_cast<uint16_t>(std::lround(truth.dn_from_temperature_c(kBackgroundC)));
  const auto square = static_cast<uint16_t>(std::lround(truth.dn_from_temperature_c(kSquareC)));
  drivers::ThermalFrame f;
  f.host_stamp_ns = stamp_ns;
  f.host_stamp_mapped = true;
  f.frame_number = number;
  f.width = kWidth;
  f.height = kHeight;
  f.pixel_format = "Mono16";
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) f.pixels.push_back(in_square(x, y) ? square : background);
  }
  return f;
}

class PreviewPublisherTest : public ::testing::Test {
 protected:
  dds::Participant daemon_side_{dds::ParticipantConfig{}};
  dds::Participant viewer_side_{dds::ParticipantConfig{}};
  dds::Reader<thermolio_msg_ThermalImage> reader_{viewer_side_};

  ThermalPreviewPublisherConfig config() const {
    ThermalPreviewPublisherConfig c;
    c.correction = {1.0, 20.0};  // a blackbody: the model's own temperature
    return c;
  }

  // Offers `seconds` of 50 Hz frames in real time (the schedule paces by the wall clock) and collects what
  // arrives; *wall_s: how long the offering took.
  std::vector<dds::Received<thermolio_msg_ThermalImage>> run(ThermalPreviewPublisher& publisher,
                                                             double seconds, double* wall_s = nullptr) {
    std::vector<dds::Received<thermolio_msg_ThermalImage>> out;
    const auto start = std::chrono::steady_clock::now();
    const int frames = static_cast<int>(seconds * 50);
    for (int i = 0; i < frames; ++i) {
      publisher.offer(blackbody_frame(kT0 + i * 20 * kMs, i));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      for (auto& r : reader_.take()) {
        if (r.meta.valid_data) out.push_back(std::move(r));
      }
    }
    if (wall_s) *wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(publisher.drain(5.0));
    for (auto& r : dds::testing::take_valid(reader_, 1, std::chrono::milliseconds(300)))
      out.push_back(std::move(r));
    return out;
  }
};

// The temperature each decoded grey level stands for, per region: {background, square}, averaged.
std::pair<double, double> region_temperatures(const thermolio_msg_ThermalImage& m) {
  const auto bytes = dds::elements(m.data);
  const cv::Mat grey = cv::imdecode(std::vector<uint8_t>(bytes.begin(), bytes.end()), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(grey.type(), CV_8UC1);
  EXPECT_EQ(grey.cols, kWidth);
  EXPECT_EQ(grey.rows, kHeight);
  double sum[2] = {0, 0};
  int n[2] = {0, 0};
  const double step = (m.max_temperature_c - m.min_temperature_c) / 255.0;
  for (int y = 0; y < grey.rows; ++y) {
    for (int x = 0; x < grey.cols; ++x) {
      const int k = in_square(x, y) ? 1 : 0;
      sum[k] += m.min_temperature_c + grey.at<uint8_t>(y, x) * step;
      ++n[k];
    }
  }
  return {sum[0] / n[0], sum[1] / n[1]};
}

TEST_F(PreviewPublisherTest, PublishesDecodablePngsOfTheSceneAtTheConfiguredRate) {
  ThermalPreviewPublisher publisher(daemon_side_, "test-rig", config(), camera_radiometry());
  ASSERT_TRUE(dds::testing::eventually([&] { return reader_.matched_writers() == 1; }));
  double wall_s = 0.0;
  const auto images = run(publisher, 2.0, &wall_s);
  // 4 Hz of the time the frames took to arrive (2 s, more when sleeps overrun), one more when the last
  // frame lands on a due time; best effort on loopback loses none in practice.
  EXPECT_GE(double(images.size()), 4.0 * wall_s - 1.5) << wall_s << " s";
  EXPECT_LE(double(images.size()), 4.0 * wall_s + 1.5) << wall_s << " s";
  EXPECT_EQ(publisher.images_written(), images.size());
  for (std::size_t i = 0; i < images.size(); ++i) {
    const thermolio_msg_ThermalImage& m = *images[i].sample;
    EXPECT_EQ(dds::view(m.device_id), "test-rig");
    EXPECT_EQ(dds::view(m.encoding), "png");
    EXPECT_EQ(m.width, uint32_t(kWidth));
    EXPECT_EQ(m.height, uint32_t(kHeight));
    EXPECT_EQ(m.stamp_ns, kT0 + int64_t(m.frame_number) * 20 * kMs);
    EXPECT_EQ(images[i].meta.source_time_ns, m.stamp_ns);
    if (i > 0) {
      // 250 ms of arrival apart: fewer 20 ms frames arrive in that time when sleeps overrun.
      const double apart_ms = double(m.stamp_ns - images[i - 1].sample->stamp_ns) / kMs;
      EXPECT_GE(apart_ms, 100.0);
      EXPECT_LE(apart_ms, 270.0);
    }
    // The automatic range is the two temperatures (1 % and 99 % fall in the background and the square).
    EXPECT_NEAR(m.min_temperature_c, kBackgroundC, 0.05);
    EXPECT_NEAR(m.max_temperature_c, kSquareC, 0.05);
    const auto [background, square] = region_temperatures(m);
    const double step = (m.max_temperature_c - m.min_temperature_c) / 255.0;
    EXPECT_NEAR(background, kBackgroundC, 0.05 + step / 2);
    EXPECT_NEAR(square, kSquareC, 0.05 + step / 2);
  }
  const status::QueueStatus q = publisher.queue_health();
  EXPECT_EQ(q.name, "preview/frames");
  EXPECT_EQ(q.dropped, 0u);
}

TEST_F(PreviewPublisherTest, ACalibrationChangeTakesEffectAndABadOneIsRefused) {
  ThermalPreviewPublisher publisher(daemon_side_, "test-rig", config(), camera_radiometry());
  ASSERT_TRUE(dds::testing::eventually([&] { return reader_.matched_writers() == 1; }));
  test::expect_throw_naming([&] { publisher.set_radiometry(camera_radiometry(-1.0)); }, "camera.radiometry");
  // The frames' DN read through a 10 % higher gain: less radiance per DN, so colder.
  publisher.set_radiometry(camera_radiometry(308.0));
  const auto images = run(publisher, 0.6);
  ASSERT_FALSE(images.empty());
  const radiometry::RadiometricModel changed(camera_radiometry(308.0));
  const radiometry::RadiometricModel truth(camera_radiometry());
  const double expected = changed.temperature_from_dn(std::lround(truth.dn_from_temperature_c(kBackgroundC)));
  EXPECT_LT(expected, kBackgroundC - 1.0);
  EXPECT_NEAR(images.back().sample->min_temperature_c, expected, 0.05);
}

TEST_F(PreviewPublisherTest, RateZeroPublishesNothingAndBadKeysAreRefused) {
  ThermalPreviewPublisherConfig off = config();
  off.rate_hz = 0.0;
  ThermalPreviewPublisher publisher(daemon_side_, "test-rig", off, camera_radiometry());
  for (int i = 0; i < 10; ++i) publisher.offer(blackbody_frame(kT0 + i * 20 * kMs, i));
  EXPECT_TRUE(publisher.drain(1.0));
  EXPECT_EQ(publisher.images_written(), 0u);
  ThermalPreviewPublisherConfig bad = config();
  bad.rate_hz = 0.05;
  test::expect_throw_naming(
      [&] { ThermalPreviewPublisher p(daemon_side_, "test-rig", bad, camera_radiometry()); },
      "preview.rate_hz");
}

}  // namespace
}  // namespace thermolio::daemon
