// The source is located where it was drawn, and the ROI is its central >= 80 %.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "common/calib/radiometric/SourceRoi.hpp"

namespace thermolio::calib {
namespace {

cv::Mat1w frame_with_source(const cv::Rect& source, double background_dn, double source_dn, double noise_dn) {
  cv::Mat1d f(128, 160, background_dn);
  f(source).setTo(source_dn);
  cv::Mat1d noise(f.size());
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, noise_dn);
  f += noise;
  cv::Mat1w out;
  f.convertTo(out, CV_16U);
  return out;
}

TEST(SourceRoi, FindsTheDrawnSourceAndKeepsItsCentre) {
  const cv::Rect drawn(16, 13, 128, 102);
  const cv::Mat1w frame = frame_with_source(drawn, 7000, 9000, 4);
  std::string why;
  const auto roi = locate_source(frame, SourceRoiConfig{}, &why);
  ASSERT_TRUE(roi) << why;
  EXPECT_EQ(roi->source_bounds_px, drawn);
  EXPECT_EQ(roi->source_pixels, drawn.area());
  EXPECT_GE(roi->roi_fraction_of_source, 0.85);
  EXPECT_LT(roi->roi_fraction_of_source, 0.87);
  EXPECT_NEAR(roi->contrast_dn, 2000, 20);
  // Central: the centre is in, the source's edge and everything outside it out.
  EXPECT_TRUE(roi->roi_mask(64, 80));
  EXPECT_FALSE(roi->roi_mask(drawn.y, drawn.x + drawn.width / 2));
  EXPECT_FALSE(roi->roi_mask(drawn.y + drawn.height / 2, drawn.x + drawn.width - 1));
  EXPECT_EQ(cv::countNonZero(roi->roi_mask & ~roi->source_mask), 0);
}

TEST(SourceRoi, ColdSourceToo) {
  const cv::Rect drawn(30, 20, 100, 90);
  const auto roi = locate_source(frame_with_source(drawn, 7000, 5000, 4), SourceRoiConfig{});
  ASSERT_TRUE(roi);
  EXPECT_EQ(roi->source_bounds_px, drawn);
  EXPECT_LT(roi->contrast_dn, 0);
}

TEST(SourceRoi, NoSourceAtRoomTemperature) {
  std::string why;
  EXPECT_FALSE(locate_source(frame_with_source({16, 13, 128, 102}, 7000, 7005, 4), SourceRoiConfig{}, &why));
  EXPECT_NE(why.find("no source"), std::string::npos) << why;
}

TEST(SourceRoi, RefusesBadInput) {
  SourceRoiConfig c;
  c.roi_fraction_of_source = 0.7;  // the paper asks for >= 80 %
  EXPECT_THROW(c.validate(), std::invalid_argument);
  EXPECT_THROW(locate_source(cv::Mat1w(), SourceRoiConfig{}), std::invalid_argument);
  EXPECT_THROW(given_roi({150, 0, 20, 20}, {160, 128}), std::invalid_argument);
  const SourceRoi given = given_roi({10, 10, 20, 20}, {160, 128});
  EXPECT_EQ(given.roi_pixels, 400);
  EXPECT_FALSE(given.located);
}

}  // namespace
}  // namespace thermolio::calib
