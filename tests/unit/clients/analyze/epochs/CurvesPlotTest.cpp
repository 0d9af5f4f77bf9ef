// The curves' plot: a PNG OpenCV decodes at the configured width, with the wall's colour drawn along its
// curve and band, and errors for what it cannot draw or write.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "clients/analyze/epochs/CurvesPlot.hpp"

namespace thermolio::analyze::epochs {
namespace {

ValueSummary band(double mean_c, double half_width_c, std::size_t cells) {
  ValueSummary v;
  v.count = cells;
  v.mean = v.median = mean_c;
  v.min = mean_c - half_width_c;
  v.max = mean_c + half_width_c;
  v.p5 = mean_c - 0.5 * half_width_c;
  v.p95 = mean_c + 0.5 * half_width_c;
  return v;
}

class CurvesPlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            ("epochs_curves_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".png");
    curves_.cells = 1000;
    curves_.curves.push_back({std::nullopt, {band(14, 4, 1000), band(21, 6, 1000), band(12, 3, 1000)}});
    curves_.curves.push_back(
        {segment::SurfaceClass::kWall, {band(15, 2, 600), band(24, 3, 600), band(13, 1, 600)}});
    curves_.curves.push_back(
        {segment::SurfaceClass::kGround, {band(13, 1, 400), band(19, 2, 400), band(11, 1, 400)}});
  }
  void TearDown() override { std::filesystem::remove(path_); }

  CurvesPlotInput input() const { return {&curves_, {"e0900", "e1245", "e2210"}, {9.0, 12.75, 22.17}, 0.05}; }

  std::filesystem::path path_;
  EpochCurves curves_;
};

TEST_F(CurvesPlotTest, DrawsAPanelPerClassAndTheMeansTogether) {
  CurvesPlotConfig config;
  config.width_px = 1200;
  config.label = "hall";
  write_curves_plot(path_.string(), input(), config);
  const cv::Mat img = cv::imread(path_.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 1200);
  // 4 panels in 3 columns: two rows.
  EXPECT_GT(img.rows, 2 * config.panel_height_px);
  const std::array<uint8_t, 3> wall = curve_colour_bgr(segment::SurfaceClass::kWall);
  int wall_pixels = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b c = img.at<cv::Vec3b>(y, x);
      if (std::abs(c[0] - wall[0]) <= 6 && std::abs(c[1] - wall[1]) <= 6 && std::abs(c[2] - wall[2]) <= 6)
        ++wall_pixels;
    }
  // Two lines of ~13 hours across a third of the image, markers and the legend: far more than a swatch.
  EXPECT_GT(wall_pixels, 600);
}

TEST_F(CurvesPlotTest, RefusesWhatItCannotDraw) {
  CurvesPlotInput bad = input();
  bad.epoch_names.pop_back();
  EXPECT_THROW(write_curves_plot(path_.string(), bad, {}), std::invalid_argument);
  EpochCurves none;
  EXPECT_THROW(write_curves_plot(path_.string(), {&none, {"a"}, {9.0}, 0.05}, {}), std::invalid_argument);
  CurvesPlotConfig narrow;
  narrow.width_px = 10;
  EXPECT_THROW(write_curves_plot(path_.string(), input(), narrow), std::invalid_argument);
  EXPECT_THROW(write_curves_plot("/nonexistent/dir/curves.png", input(), {}), std::runtime_error);
}

}  // namespace
}  // namespace thermolio::analyze::epochs
