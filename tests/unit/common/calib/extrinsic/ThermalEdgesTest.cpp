// The modified Canny against step edges drawn at known sub-pixel positions (area-antialiased), and what it
// must not report: weak steps, slow ramps, noise, short blobs, pixels next to missing data.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "common/calib/extrinsic/ThermalEdges.hpp"

namespace thermolio::calib {
namespace {

// A step of `step_k` across the line through `point` with unit `normal` (warmer on the +normal side),
// averaged over 8 x 8 samples per pixel, plus Gaussian noise.
cv::Mat1f step_image(int w, int h, const Eigen::Vector2d& point, const Eigen::Vector2d& normal, double base_c,
                     double step_k, double noise_k = 0, std::uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 1);
  cv::Mat1f image(h, w);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      int warm = 0;
      for (int j = 0; j < 8; ++j) {
        for (int i = 0; i < 8; ++i) {
          const Eigen::Vector2d s(u - 0.5 + (i + 0.5) / 8, v - 0.5 + (j + 0.5) / 8);
          warm += normal.dot(s - point) > 0;
        }
      }
      image(v, u) = static_cast<float>(base_c + step_k * warm / 64.0 + noise_k * noise(rng));
    }
  }
  return image;
}

Eigen::Vector2d unit_at_deg(double deg) {
  return {std::cos(deg * std::numbers::pi / 180), std::sin(deg * std::numbers::pi / 180)};
}

TEST(ThermalEdges, LocatesAStepEdgeToSubPixelAccuracy) {
  for (const double angle_deg : {0.0, 25.0, 45.0, 70.0, 90.0}) {
    const Eigen::Vector2d point(80.3, 64.7), normal = unit_at_deg(angle_deg);
    const cv::Mat1f image = step_image(160, 128, point, normal, 20, 5);
    const ThermalEdges edges = detect_thermal_edges(image);
    ASSERT_GT(edges.pixels.size(), 80u) << "angle " << angle_deg;
    ASSERT_EQ(edges.pixels.size(), edges.gradient_dir.size());
    ASSERT_EQ(static_cast<int>(edges.pixels.size()), cv::countNonZero(edges.mask));
    double worst = 0, sum = 0;
    for (std::size_t i = 0; i < edges.pixels.size(); ++i) {
      const double distance = std::abs(normal.dot(edges.pixels[i] - point));
      worst = std::max(worst, distance);
      sum += normal.dot(edges.pixels[i] - point);
      EXPECT_GT(edges.gradient_dir[i].dot(normal), 0.95) << "gradient points to the warm side";
      EXPECT_NEAR(edges.contrast_k[i], 5.0, 1.0);
    }
    EXPECT_LT(worst, 0.25) << "angle " << angle_deg;
    EXPECT_LT(std::abs(sum / edges.pixels.size()), 0.05) << "mean offset, angle " << angle_deg;
  }
}

TEST(ThermalEdges, SubPixelOffAlsoFindsTheEdgeButOnPixelCentres) {
  ThermalEdgeConfig config;
  config.subpixel = false;
  const Eigen::Vector2d point(80.5, 64), normal(1, 0);
  const ThermalEdges edges = detect_thermal_edges(step_image(160, 128, point, normal, 20, 5), config);
  ASSERT_GT(edges.pixels.size(), 80u);
  for (const auto& p : edges.pixels) {
    EXPECT_EQ(p.x(), std::round(p.x()));
    EXPECT_NEAR(std::abs(p.x() - point.x()), 0.5, 1e-9);
  }
}

TEST(ThermalEdges, StillAccurateUnderCameraNoise) {
  const Eigen::Vector2d point(80.3, 64.7), normal = unit_at_deg(30);
  const cv::Mat1f image = step_image(160, 128, point, normal, 20, 3, 0.035, 5);
  const ThermalEdges edges = detect_thermal_edges(image);
  ASSERT_GT(edges.pixels.size(), 80u);
  double sum2 = 0;
  for (const auto& p : edges.pixels) sum2 += std::pow(normal.dot(p - point), 2);
  EXPECT_LT(std::sqrt(sum2 / edges.pixels.size()), 0.15);
}

TEST(ThermalEdges, IgnoresNoiseWeakStepsAndSlowRamps) {
  // Uniform scene with NETD 35 mK.
  const cv::Mat1f noise = step_image(160, 128, {80, 64}, {1, 0}, 20, 0, 0.035, 9);
  EXPECT_TRUE(detect_thermal_edges(noise).pixels.empty());
  // A 0.3 K step is below the 0.5 K minimum contrast.
  EXPECT_TRUE(detect_thermal_edges(step_image(160, 128, {80.3, 64}, {1, 0}, 20, 0.3)).pixels.empty());
  // 8 K over the image width as a ramp: 0.05 K/px is below the gradient floor, whatever the percentiles.
  cv::Mat1f ramp(128, 160);
  for (int v = 0; v < ramp.rows; ++v) {
    for (int u = 0; u < ramp.cols; ++u) ramp(v, u) = static_cast<float>(15 + 0.05 * u);
  }
  EXPECT_TRUE(detect_thermal_edges(ramp).pixels.empty());
}

TEST(ThermalEdgesRobustness, HotPixelsNeitherSetThresholdsNorMakeEdges) {
  cv::Mat1f image = step_image(160, 128, {80.3, 64}, unit_at_deg(10), 20, 4);
  const std::size_t clean = detect_thermal_edges(image).pixels.size();
  std::mt19937 rng(2);
  for (int i = 0; i < 20; ++i) image(static_cast<int>(rng() % 128), static_cast<int>(rng() % 160)) = 1000.0F;
  const ThermalEdges edges = detect_thermal_edges(image);
  // The step stays (a few of its pixels may coincide with a hot pixel), the isolated hot pixels are too
  // short to be segments.
  EXPECT_GT(edges.pixels.size(), clean * 8 / 10);
  for (const auto& p : edges.pixels) EXPECT_LT(std::abs(unit_at_deg(10).dot(p - Eigen::Vector2d(80.3, 64))), 1.5);
}

TEST(ThermalEdgesRobustness, DropsShortSegments) {
  cv::Mat1f image(128, 160, 20.0F);
  cv::rectangle(image, cv::Rect(20, 20, 3, 3), cv::Scalar(26), cv::FILLED);    // contour ~8 px: dropped
  cv::rectangle(image, cv::Rect(70, 40, 40, 40), cv::Scalar(26), cv::FILLED);  // contour ~156 px: kept
  const ThermalEdges edges = detect_thermal_edges(image);
  ASSERT_GT(edges.pixels.size(), 100u);
  for (const auto& p : edges.pixels) EXPECT_GT(p.x(), 60);
}

TEST(ThermalEdgesRobustness, NoEdgesNextToMissingPixels) {
  cv::Mat1f image = step_image(160, 128, {80.3, 64}, {1, 0}, 20, 5);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cv::rectangle(image, cv::Rect(70, 50, 20, 20), cv::Scalar(nan), cv::FILLED);
  ThermalEdgeConfig config;
  const ThermalEdges edges = detect_thermal_edges(image, config);
  ASSERT_GT(edges.pixels.size(), 50u);
  for (const auto& p : edges.pixels) {
    const bool near_hole = p.x() > 70 - config.border_margin_px - 1 && p.x() < 90 + config.border_margin_px &&
                           p.y() > 50 - config.border_margin_px - 1 && p.y() < 70 + config.border_margin_px;
    EXPECT_FALSE(near_hole) << p.transpose();
  }
}

TEST(ThermalEdgesRobustness, RefusesBadInputNamingIt) {
  EXPECT_THROW(detect_thermal_edges(cv::Mat1f()), std::invalid_argument);
  EXPECT_THROW(detect_thermal_edges(cv::Mat1f(5, 5, 20.0F)), std::invalid_argument);
  try {
    detect_thermal_edges(cv::Mat1f(64, 64, std::numeric_limits<float>::quiet_NaN()));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no finite pixel"), std::string::npos);
  }
  ThermalEdgeConfig config;
  config.min_contrast_k = -1;
  try {
    detect_thermal_edges(cv::Mat1f(64, 64, 20.0F), config);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("extrinsic.thermal_edges.min_contrast_k"), std::string::npos);
  }
}

}  // namespace
}  // namespace thermolio::calib
