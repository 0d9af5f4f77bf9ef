// Thermal preprocessing and the board description: percentile stretch against hand-computed levels, the
// inversion, refusal of bad images and board texts.
#include <gtest/gtest.h>

#include <limits>
#include <opencv2/core.hpp>
#include <string>

#include "common/calib/intrinsic/ChessboardGeometry.hpp"
#include "common/calib/intrinsic/ThermalPreprocessing.hpp"

namespace thermolio::calib {
namespace {

// A 16-bit frame of two levels 100 DN apart (a few kelvin of a heated board) with a handful of dead (0) and
// hot (65535) pixels that a min/max stretch would let squash the board's contrast.
cv::Mat two_level_frame() {
  cv::Mat frame(100, 100, CV_16UC1, cv::Scalar(7000));
  frame(cv::Rect(0, 0, 50, 100)).setTo(cv::Scalar(7100));
  frame.at<std::uint16_t>(3, 3) = 0;
  frame.at<std::uint16_t>(90, 90) = 65535;
  frame.at<std::uint16_t>(10, 80) = 65535;
  return frame;
}

TEST(ThermalPreprocessing, PercentileStretchIgnoresOutlierPixels) {
  ThermalPreprocessConfig config;
  const cv::Mat out = normalize_to_8bit(two_level_frame(), config);
  ASSERT_EQ(out.type(), CV_8UC1);
  EXPECT_EQ(out.at<std::uint8_t>(50, 20), 255);  // the warm half
  EXPECT_EQ(out.at<std::uint8_t>(50, 70), 0);    // the cold half
}

TEST(ThermalPreprocessing, InversionSwapsTheLevels) {
  ThermalPreprocessConfig config;
  config.clahe_clip_limit = 0.0;
  const cv::Mat out = preprocess_for_detection(two_level_frame(), true, config);
  EXPECT_EQ(out.at<std::uint8_t>(50, 20), 0);
  EXPECT_EQ(out.at<std::uint8_t>(50, 70), 255);
}

TEST(ThermalPreprocessing, ColourPhotographBecomesGrey) {
  cv::Mat colour(20, 20, CV_8UC3, cv::Scalar(10, 10, 10));
  colour(cv::Rect(0, 0, 10, 20)).setTo(cv::Scalar(200, 200, 200));
  const cv::Mat out = normalize_to_8bit(colour, {});
  ASSERT_EQ(out.type(), CV_8UC1);
  EXPECT_GT(out.at<std::uint8_t>(5, 5), 250);
  EXPECT_LT(out.at<std::uint8_t>(5, 15), 5);
}

TEST(ThermalPreprocessing, FlatFrameIsMidGrey) {
  const cv::Mat out = normalize_to_8bit(cv::Mat(8, 8, CV_16UC1, cv::Scalar(5000)), {});
  EXPECT_EQ(out.at<std::uint8_t>(4, 4), 128);
}

TEST(ThermalPreprocessing, RefusesBadInput) {
  EXPECT_THROW(normalize_to_8bit(cv::Mat(), {}), std::invalid_argument);
  EXPECT_THROW(normalize_to_8bit(cv::Mat(4, 4, CV_32SC1, cv::Scalar(1)), {}), std::invalid_argument);
  cv::Mat nan(4, 4, CV_32FC1, cv::Scalar(1.0f));
  nan.at<float>(1, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(normalize_to_8bit(nan, {}), std::invalid_argument);
  ThermalPreprocessConfig bad;
  bad.low_percentile = 60;
  bad.high_percentile = 40;
  try {
    normalize_to_8bit(two_level_frame(), bad);
    FAIL() << "accepted low > high percentile";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("high_percentile"), std::string::npos) << e.what();
  }
}

TEST(ChessboardGeometry, ParsesAndRefusesPatterns) {
  const ChessboardGeometry g = parse_chessboard_pattern("9x6", 0.025, "--board");
  EXPECT_EQ(g.inner_corners_cols, 9);
  EXPECT_EQ(g.inner_corners_rows, 6);
  EXPECT_EQ(g.corner_count(), 54);
  const auto points = g.object_points();
  ASSERT_EQ(points.size(), 54u);
  EXPECT_FLOAT_EQ(points[10].x, 0.025f);  // row 1, column 1
  EXPECT_FLOAT_EQ(points[10].y, 0.025f);
  for (const char* bad : {"", "9", "x6", "9x", "9*6", "2x6", "9x-6", "99999x6", "9x6x"}) {
    try {
      parse_chessboard_pattern(bad, 0.025, "--board");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--board"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(parse_chessboard_pattern("9x6", 0.0, "--board"), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::calib
