// The Fig. 4 panels: written, readable, of the expected size; the temperature each cloud point samples
// through the calibration against the scene's truth (what the camera sees along the ray to the point).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "SyntheticEdgeScene.hpp"
#include "common/calib/extrinsic/ExtrinsicFigures.hpp"
#include "common/calib/extrinsic/ExtrinsicSolver.hpp"

namespace thermolio::calib {
namespace {

// Median of |sampled - truth| over the points the camera sees, and the fraction off by more than 0.5 K.
std::pair<double, double> sampling_error(const std::vector<Eigen::Vector3f>& cloud, const std::vector<float>& sampled,
                                         const Eigen::Isometry3d& true_T) {
  const auto& view = test::default_view();
  const Eigen::Vector3d camera_origin = true_T.inverse().translation();
  std::vector<double> errors;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!std::isfinite(sampled[i])) continue;
    const Eigen::Vector3d d = cloud[i].cast<double>() - camera_origin;
    const auto hit = test::cast_ray(view.scene, camera_origin, d.normalized());
    const double truth = hit ? hit->temperature_c : view.scene.sky_temperature_c;
    errors.push_back(std::abs(sampled[i] - truth));
  }
  std::sort(errors.begin(), errors.end());
  const auto wrong = std::count_if(errors.begin(), errors.end(), [](double e) { return e > 0.5; });
  return {errors[errors.size() / 2], static_cast<double>(wrong) / static_cast<double>(errors.size())};
}

TEST(ExtrinsicFigures, PointsSampleTheTemperatureTheyShowThroughTheTrueCalibration) {
  const auto& view = test::default_view();
  const auto cloud = test::scene_cloud(view.scene, 0.5);
  ASSERT_GT(cloud.size(), 10000u);
  const auto at_truth = sample_point_temperatures(cloud, view.temperature_c, view.intrinsics, view.T_cam_lidar);
  ASSERT_EQ(at_truth.size(), cloud.size());
  const auto [median_truth, wrong_truth] = sampling_error(cloud, at_truth, view.T_cam_lidar);
  EXPECT_LT(median_truth, 0.05);
  EXPECT_LT(wrong_truth, 0.05);  // points whose bilinear sample straddles an edge
  // 2 deg off: points near edges pick up the neighbouring faces.
  const auto off = sample_point_temperatures(cloud, view.temperature_c, view.intrinsics,
                                             test::perturbed(view.T_cam_lidar, 2.0, 0.0, 1));
  const auto [median_off, wrong_off] = sampling_error(cloud, off, view.T_cam_lidar);
  EXPECT_GT(wrong_off, 3 * wrong_truth + 0.02) << "at the truth " << wrong_truth << ", median " << median_off;
}

TEST(ExtrinsicFigures, WritesTheThreePanels) {
  const auto& view = test::default_view();
  const ThermalEdges thermal = detect_thermal_edges(view.temperature_c);
  const auto cloud = test::scene_cloud(view.scene, 0.5);
  ExtrinsicFigureInput input;
  input.temperature_c = &view.temperature_c;
  input.thermal_edges = &thermal;
  input.cloud_lidar_m = cloud;
  input.lidar_edges = &view.lidar_edges;
  input.intrinsics = view.intrinsics;
  input.T_cam_lidar = view.T_cam_lidar;
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "calib_extrinsic_figures";
  std::filesystem::remove_all(dir);
  ExtrinsicFigureConfig config;
  config.cloud_width_px = 800;
  config.cloud_height_px = 500;
  const ExtrinsicFigurePaths paths = write_extrinsic_figures(input, dir.string(), "test", config);
  const cv::Mat edges_png = cv::imread(paths.thermal_edges_png), depth_png = cv::imread(paths.depth_overlay_png),
                cloud_png = cv::imread(paths.colourised_cloud_png);
  ASSERT_FALSE(edges_png.empty()) << paths.thermal_edges_png;
  ASSERT_FALSE(depth_png.empty()) << paths.depth_overlay_png;
  ASSERT_FALSE(cloud_png.empty()) << paths.colourised_cloud_png;
  EXPECT_EQ(edges_png.cols, 2 * 640);
  EXPECT_EQ(edges_png.rows, 2 * 512);
  EXPECT_EQ(depth_png.size(), edges_png.size());
  EXPECT_EQ(cloud_png.cols, 800);
  EXPECT_GT(paths.points_coloured, cloud.size() / 3);
  // Where no LiDAR point projects the depth panel is grey; where they do it is coloured.
  const cv::Mat3b depth3 = depth_png;
  std::size_t coloured = 0;
  for (const auto& px : depth3) coloured += !(px[0] == px[1] && px[1] == px[2]);
  EXPECT_GT(coloured, depth3.total() / 10);
}

TEST(ExtrinsicFigures, RefusesMissingImage) {
  ExtrinsicFigureInput input;
  EXPECT_THROW(write_extrinsic_figures(input, ::testing::TempDir()), std::invalid_argument);
  ExtrinsicFigureConfig config;
  config.upscale = 0;
  EXPECT_THROW(config.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::calib
