// Per-pixel rays of the simulated camera: unit length, through their own pixel centre, the paper's field
// of view between the edge rays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/thermal/PixelRays.hpp"

namespace thermolio::sim {
namespace {

TEST(PixelRays, EveryRayReprojectsToItsPixel) {
  const camera::PinholeCamera camera(simulated_thermal_camera_intrinsics());
  const PixelRays rays(camera);
  ASSERT_EQ(rays.rays().size(), 640u * 512u);
  double worst_px = 0.0;
  for (int v = 0; v < 512; v += 7) {
    for (int u = 0; u < 640; u += 5) {
      const Eigen::Vector3f& ray = rays.at(u, v);
      EXPECT_NEAR(ray.norm(), 1.0f, 1e-6f);
      const auto pixel = camera.project_unbounded(ray.cast<double>());
      ASSERT_TRUE(pixel.has_value());
      worst_px = std::max(worst_px, (*pixel - Eigen::Vector2d(u, v)).norm());
    }
  }
  EXPECT_LT(worst_px, 1e-3);  // float rays
  const auto angle_deg = [](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    return std::acos(std::clamp(a.dot(b), -1.0f, 1.0f)) * 180.0 / std::numbers::pi;
  };
  // Pixel centres sit half a pixel inside the edges, so a little under the 88.5 x 73.2 deg of the edges.
  EXPECT_NEAR(angle_deg(rays.at(0, 255), rays.at(639, 255)), 88.5, 0.5);
  EXPECT_NEAR(angle_deg(rays.at(319, 0), rays.at(319, 511)), 73.2, 0.5);
}

}  // namespace
}  // namespace thermolio::sim
