// The k-d tree against brute force, and the matching (Eq. 5) on the synthetic scene at the true extrinsic
// and on hand-made lines where the direction check has to reject the pair.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "SyntheticEdgeScene.hpp"
#include "common/calib/extrinsic/EdgeMatching.hpp"
#include "common/calib/extrinsic/ThermalEdgeIndex.hpp"

namespace thermolio::calib {
namespace {

TEST(ThermalEdgeIndex, NearestMatchesBruteForce) {
  ThermalEdges edges;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, 640), v(0, 512);
  for (int i = 0; i < 3000; ++i) edges.pixels.emplace_back(u(rng), v(rng));
  const ThermalEdgeIndex index(edges);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector2d query(u(rng), v(rng));
    std::vector<double> brute;
    for (const auto& p : edges.pixels) brute.push_back((p - query).norm());
    std::sort(brute.begin(), brute.end());
    const auto found = index.nearest(query, 5, 1e9);
    ASSERT_EQ(found.size(), 5u);
    for (std::size_t j = 0; j < 5; ++j) EXPECT_NEAR(found[j].distance_px, brute[j], 1e-3);
    // The radius cuts.
    const auto within = index.nearest(query, 5, brute[2] + 1e-6);
    EXPECT_EQ(within.size(), 3u);
  }
  EXPECT_TRUE(ThermalEdgeIndex(ThermalEdges{}).nearest({1, 1}, 5, 10).empty());
}

TEST(EdgeMatching, AtTheTrueExtrinsicMatchesLieOnTheirLines) {
  const auto& view = test::default_view();
  const ThermalEdges thermal = detect_thermal_edges(view.temperature_c);
  const ThermalEdgeIndex index(thermal);
  const camera::PinholeCamera camera(view.intrinsics);
  EdgeMatchingConfig config;
  EdgeMatchStats stats;
  const auto matches = match_edges(view.lidar_edges, index, camera, view.T_cam_lidar, config, 5.0, &stats);
  ASSERT_GT(stats.projected, 300u);
  EXPECT_GT(static_cast<double>(matches.size()), 0.8 * static_cast<double>(stats.projected));
  std::vector<double> distances;
  for (const auto& m : matches) {
    distances.push_back(std::abs(m.distance_px));
    EXPECT_LE(m.direction_angle_deg, config.max_direction_angle_deg);
    EXPECT_NEAR(m.line_normal.norm(), 1.0, 1e-9);
  }
  std::sort(distances.begin(), distances.end());
  EXPECT_LT(distances[distances.size() / 2], 0.2);
  EXPECT_LT(distances[distances.size() * 95 / 100], 0.6);
  EXPECT_EQ(stats.matched, matches.size());
}

// An undistorted camera looking along +z, a horizontal thermal line at v = 100 and LiDAR edge points that
// project onto it: matched when their 3-D direction is horizontal, rejected when it is vertical.
TEST(EdgeMatching, RejectsNonParallelPairs) {
  camera::CameraIntrinsics intrinsics;
  intrinsics.width_px = 320;
  intrinsics.height_px = 240;
  intrinsics.fx_px = intrinsics.fy_px = 300;
  intrinsics.cx_px = 159.5;
  intrinsics.cy_px = 119.5;
  const camera::PinholeCamera camera(intrinsics);
  ThermalEdges thermal;
  for (int u = 20; u < 300; ++u) thermal.pixels.emplace_back(u, 100.0);
  const ThermalEdgeIndex index(thermal);
  const double z = 5, y = (100 - 119.5) / 300 * z;
  LidarEdges along, across;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d p((40 + 10 * i - 159.5) / 300 * z, y, z);
    along.points.push_back({p, Eigen::Vector3d::UnitX(), 0});
    across.points.push_back({p, Eigen::Vector3d::UnitY(), 0});
  }
  EdgeMatchingConfig config;
  EdgeMatchStats stats;
  const auto matched = match_edges(along, index, camera, Eigen::Isometry3d::Identity(), config, 30.0, &stats);
  EXPECT_EQ(matched.size(), 20u);
  for (const auto& m : matched) {
    EXPECT_NEAR(std::abs(m.line_normal.y()), 1.0, 1e-9);
    EXPECT_NEAR(m.distance_px, 0.0, 1e-9);
  }
  EXPECT_TRUE(
      match_edges(across, index, camera, Eigen::Isometry3d::Identity(), config, 30.0, &stats).empty());
  EXPECT_EQ(stats.not_parallel, 20u);
  // A blob instead of a line: not collinear.
  ThermalEdges blob;
  for (int du = -3; du <= 3; ++du) {
    for (int dv = -3; dv <= 3; ++dv) blob.pixels.emplace_back(100 + du, 100 + dv);
  }
  const ThermalEdgeIndex blob_index(blob);
  LidarEdges one;
  one.points.push_back({Eigen::Vector3d((100 - 159.5) / 300 * z, y, z), Eigen::Vector3d::UnitX(), 0});
  config.k_neighbours = 20;
  EXPECT_TRUE(
      match_edges(one, blob_index, camera, Eigen::Isometry3d::Identity(), config, 30.0, &stats).empty());
  EXPECT_EQ(stats.not_collinear, 1u);
}

}  // namespace
}  // namespace thermolio::calib
