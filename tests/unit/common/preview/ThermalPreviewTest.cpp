// The preview against independent truth: percentiles against a sorted copy (linear between order statistics),
// grey levels of the file decoded by OpenCV mapped back onto the input temperatures (within half a grey
// step, PNG; a few steps, JPEG), downscaling against block means computed here, infinities and the fixed
// range at the ends of the grey scale, and the config's rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <vector>

#include "common/preview/ThermalPreview.hpp"
#include "tests/unit/support/ExpectThrow.hpp"

namespace thermolio::preview {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// The percentile by definition: sorted, linear between the neighbours of position p / 100 * (n - 1).
double sorted_percentile(std::vector<float> values, double percent) {
  std::erase_if(values, [](float v) { return !std::isfinite(v); });
  std::sort(values.begin(), values.end());
  const double position = percent / 100.0 * (values.size() - 1);
  const auto i = static_cast<std::size_t>(position);
  if (i + 1 >= values.size()) return values.back();
  return values[i] + (position - i) * (values[i + 1] - values[i]);
}

radiometry::TemperatureImage ramp_image(int w, int h, float from_c, float to_c) {
  radiometry::TemperatureImage image;
  image.width_px = w;
  image.height_px = h;
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.2f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x)
      image.temperature_c.push_back(from_c + (to_c - from_c) * x / (w - 1.0f) + noise(rng));
  }
  return image;
}

cv::Mat decoded(const EncodedPreview& p) {
  cv::Mat m = cv::imdecode(p.bytes, cv::IMREAD_UNCHANGED);
  EXPECT_FALSE(m.empty()) << p.encoding << " does not decode";
  return m;
}

TEST(ThermalPreview, PercentilesAreThoseOfTheSortedFiniteValues) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-30.0f, 80.0f);
  std::vector<float> values(1001);
  for (float& v : values) v = u(rng);
  values[5] = kInf;
  values[17] = -kInf;
  values[99] = std::numeric_limits<float>::quiet_NaN();
  for (double p : {0.0, 1.0, 2.5, 50.0, 99.0, 100.0}) {
    ASSERT_TRUE(finite_percentile(values, p).has_value());
    EXPECT_NEAR(*finite_percentile(values, p), sorted_percentile(values, p), 1e-4) << p;
  }
  EXPECT_FALSE(finite_percentile(std::vector<float>{kInf, -kInf}, 50.0).has_value());
  EXPECT_FLOAT_EQ(*finite_percentile(std::vector<float>{7.0f}, 99.0), 7.0f);
}

TEST(ThermalPreview, AutomaticRangeIsThePercentilesOrAtLeastTheMinimumSpan) {
  const radiometry::TemperatureImage ramp = ramp_image(64, 48, 10.0f, 40.0f);
  const std::optional<GreyRange> r = automatic_range(ramp.temperature_c, 1.0, 1.0);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->min_temperature_c, sorted_percentile(ramp.temperature_c, 1.0), 1e-4);
  EXPECT_NEAR(r->max_temperature_c, sorted_percentile(ramp.temperature_c, 99.0), 1e-4);
  // A uniform scene: 1 K about its temperature, no division by a zero span.
  const std::vector<float> uniform(100, 21.5f);
  const std::optional<GreyRange> flat = automatic_range(uniform, 1.0, 1.0);
  ASSERT_TRUE(flat);
  EXPECT_FLOAT_EQ(flat->min_temperature_c, 21.0f);
  EXPECT_FLOAT_EQ(flat->max_temperature_c, 22.0f);
}

TEST(ThermalPreview, PngGreyLevelsMapBackToTheTemperaturesWithinHalfAStep) {
  const radiometry::TemperatureImage ramp = ramp_image(64, 48, 10.0f, 40.0f);
  const ThermalPreviewConfig config;  // png, automatic 1 .. 99 %
  const EncodedPreview p = encode_preview(ramp, config);
  EXPECT_EQ(p.encoding, "png");
  ASSERT_GE(p.bytes.size(), 8u);
  EXPECT_EQ(std::vector<uint8_t>(p.bytes.begin(), p.bytes.begin() + 8),
            (std::vector<uint8_t>{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}));
  const cv::Mat grey = decoded(p);
  ASSERT_EQ(grey.type(), CV_8UC1);
  ASSERT_EQ(grey.cols, 64);
  ASSERT_EQ(grey.rows, 48);
  EXPECT_EQ(p.width_px, 64);
  EXPECT_EQ(p.height_px, 48);
  const double lo = p.range.min_temperature_c, hi = p.range.max_temperature_c, step = (hi - lo) / 255.0;
  int inside = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const double t = ramp.temperature_c[y * 64 + x];
      const int g = grey.at<uint8_t>(y, x);
      if (t <= lo) {
        EXPECT_EQ(g, 0) << t;
      } else if (t >= hi) {
        EXPECT_EQ(g, 255) << t;
      } else {
        ++inside;
        EXPECT_NEAR(lo + g * step, t, 0.5 * step + 1e-5) << x << "," << y;
      }
    }
  }
  EXPECT_GT(inside, 64 * 48 * 9 / 10);
}

TEST(ThermalPreview, FixedRangeAndInfinitiesSitAtTheEndsOfTheScale) {
  radiometry::TemperatureImage image;
  image.width_px = 3;
  image.height_px = 2;
  image.temperature_c = {-kInf, kInf, std::numeric_limits<float>::quiet_NaN(), -50.0f, 10.0f, 500.0f};
  ThermalPreviewConfig config;
  config.range = PreviewRange::kFixed;
  config.min_temperature_c = 0.0;
  config.max_temperature_c = 20.0;
  const GreyPreview g = grey_preview(image, config);
  EXPECT_FLOAT_EQ(g.range.min_temperature_c, 0.0f);
  EXPECT_FLOAT_EQ(g.range.max_temperature_c, 20.0f);
  EXPECT_EQ(g.grey, (std::vector<uint8_t>{0, 255, 0, 0, 128, 255}));  // 10 degC: 127.5 rounds to 128
  // Automatic, with only infinities: the fixed range, and infinities still at the ends.
  image.temperature_c = {-kInf, kInf, -kInf, kInf, kInf, kInf};
  config.range = PreviewRange::kAuto;
  const GreyPreview none = grey_preview(image, config);
  EXPECT_FLOAT_EQ(none.range.min_temperature_c, 0.0f);
  EXPECT_EQ(none.grey, (std::vector<uint8_t>{0, 255, 0, 255, 255, 255}));
}

TEST(ThermalPreview, JpegDecodesWithinAFewStepsAndQualityTradesSize) {
  const radiometry::TemperatureImage ramp = ramp_image(160, 120, -5.0f, 35.0f);
  ThermalPreviewConfig config;
  config.encoding = PreviewEncoding::kJpeg;
  config.jpeg_quality = 95;
  const EncodedPreview fine = encode_preview(ramp, config);
  config.jpeg_quality = 20;
  const EncodedPreview coarse = encode_preview(ramp, config);
  EXPECT_EQ(fine.encoding, "jpeg");
  EXPECT_LT(coarse.bytes.size(), fine.bytes.size());
  const cv::Mat grey = decoded(fine);
  ASSERT_EQ(grey.type(), CV_8UC1);
  ASSERT_EQ(grey.cols, 160);
  ASSERT_EQ(grey.rows, 120);
  const double lo = fine.range.min_temperature_c, step = (fine.range.max_temperature_c - lo) / 255.0;
  double sum_steps = 0.0;
  int n = 0;
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 160; ++x) {
      const double t = ramp.temperature_c[y * 160 + x];
      if (t <= lo || t >= fine.range.max_temperature_c) continue;
      sum_steps += std::abs(lo + grey.at<uint8_t>(y, x) * step - t) / step;
      ++n;
    }
  }
  EXPECT_LT(sum_steps / n, 3.0);  // the noise is ~1.3 steps: JPEG smooths some of it away
}

TEST(ThermalPreview, DownscalingAveragesTheFiniteTemperaturesOfEachBlock) {
  radiometry::TemperatureImage image;
  image.width_px = 5;
  image.height_px = 3;
  for (int i = 0; i < 15; ++i) image.temperature_c.push_back(static_cast<float>(i));
  image.temperature_c[1] = kInf;   // left out of its block's mean
  image.temperature_c[4] = -kInf;  // alone in its row of the last block with 9
  const radiometry::TemperatureImage small = downscaled(image, 2);
  ASSERT_EQ(small.width_px, 3);
  ASSERT_EQ(small.height_px, 2);
  const std::vector<float> expected = {(0 + 5 + 6) / 3.0f, (2 + 3 + 7 + 8) / 4.0f, 9.0f,
                                       (10 + 11) / 2.0f,   (12 + 13) / 2.0f,       14.0f};
  for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(small.temperature_c[i], expected[i]) << i;
  radiometry::TemperatureImage hot;
  hot.width_px = 2;
  hot.height_px = 1;
  hot.temperature_c = {kInf, kInf};
  EXPECT_EQ(downscaled(hot, 2).temperature_c, std::vector<float>{kInf});

  ThermalPreviewConfig config;
  config.downscale = 2;
  const EncodedPreview p = encode_preview(ramp_image(65, 48, 0.0f, 10.0f), config);
  EXPECT_EQ(p.width_px, 33);
  EXPECT_EQ(p.height_px, 24);
  EXPECT_EQ(decoded(p).cols, 33);
  test::expect_throw_naming([&] { downscaled(image, 0); }, "factor");
}

TEST(ThermalPreview, RefusesAFixedRangeThatIsNotIncreasing) {
  ThermalPreviewConfig config;
  config.min_temperature_c = 30.0;
  config.max_temperature_c = 30.0;
  test::expect_throw_naming([&] { config.validate(); }, "preview.max_temperature_c");
  test::expect_throw_naming([&] { grey_preview(ramp_image(4, 4, 0.0f, 1.0f), config); }, "max_temperature_c");
  config.max_temperature_c = 31.0;
  config.auto_percentile = 50.0;
  test::expect_throw_naming([&] { config.validate(); }, "preview.auto_percentile");
}

}  // namespace
}  // namespace thermolio::preview
