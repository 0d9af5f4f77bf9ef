// fit_view: orientation conventions (azimuth, elevation, plan view), a proper rotation, and a fit that
// keeps every voxel of a box in the viewport while filling it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>

#include "common/render/ViewCamera.hpp"
#include "tests/unit/common/render/TestClouds.hpp"

namespace thermolio::render {
namespace {

// The eight corners of a 6 x 4 x 3 m box centred at (10, -5, 2), plus voxels along its edges.
std::vector<fusion::VoxelRecord> box_cloud() {
  std::vector<fusion::VoxelRecord> v;
  const Eigen::Vector3f lo(7, -7, 0.5f), hi(13, -3, 3.5f);
  for (int i = 0; i <= 60; ++i) {
    const float t = static_cast<float>(i) / 60;
    for (int a = 0; a < 3; ++a) {
      for (int c = 0; c < 4; ++c) {
        Eigen::Vector3f p;
        const int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
        p[a] = lo[a] + t * (hi[a] - lo[a]);
        p[b1] = (c & 1) ? hi[b1] : lo[b1];
        p[b2] = (c & 2) ? hi[b2] : lo[b2];
        fusion::VoxelRecord r;
        r.position_m = p;
        r.voxel_size_m = 0.02f;
        v.push_back(r);
      }
    }
  }
  return v;
}

TEST(ViewCameraTest, AzimuthMinus90ElevationZeroLooksAlongPlusYWithXRight) {
  std::vector<fusion::VoxelRecord> v;
  test::add_xz_rectangle(v, -1, 1, -1, 1, 0, 20, 0.05f);
  RenderConfig c;
  c.azimuth_deg = -90;
  c.elevation_deg = 0;
  const ViewCamera cam = fit_view(v, c, {0, 0, 800, 600});
  EXPECT_TRUE(cam.R_cam_world.row(2).transpose().isApprox(Eigen::Vector3f::UnitY(), 1e-5f));
  EXPECT_TRUE(cam.R_cam_world.row(0).transpose().isApprox(Eigen::Vector3f::UnitX(), 1e-5f));
  EXPECT_TRUE(cam.R_cam_world.row(1).transpose().isApprox(-Eigen::Vector3f::UnitZ(), 1e-5f));
  float u = 0, w = 0, d = 0;
  ASSERT_TRUE(cam.project({0.5f, 0, 0.5f}, u, w, d));
  EXPECT_GT(u, cam.cx_px);
  EXPECT_LT(w, cam.cy_px);
}

TEST(ViewCameraTest, PlanViewKeepsTheAzimuthsOrientation) {
  std::vector<fusion::VoxelRecord> v = box_cloud();
  RenderConfig c;
  c.projection = RenderConfig::Projection::kOrthographic;
  c.azimuth_deg = -90;
  c.elevation_deg = 90;  // looking straight down: +x right, +y up as on a map
  const ViewCamera cam = fit_view(v, c, {0, 0, 800, 600});
  EXPECT_TRUE(cam.R_cam_world.row(2).transpose().isApprox(-Eigen::Vector3f::UnitZ(), 1e-5f));
  EXPECT_TRUE(cam.R_cam_world.row(0).transpose().isApprox(Eigen::Vector3f::UnitX(), 1e-5f));
  EXPECT_TRUE(cam.R_cam_world.row(1).transpose().isApprox(-Eigen::Vector3f::UnitY(), 1e-5f));
}

TEST(ViewCameraTest, FitsABoxFromAnyDirectionInBothProjections) {
  const auto v = box_cloud();
  for (auto projection : {RenderConfig::Projection::kPerspective, RenderConfig::Projection::kOrthographic}) {
    for (double az : {-150.0, -60.0, 0.0, 33.0, 90.0}) {
      for (double el : {-45.0, 0.0, 30.0, 75.0, 90.0}) {
        RenderConfig c;
        c.projection = projection;
        c.azimuth_deg = az;
        c.elevation_deg = el;
        const Viewport vp{0, 0, 1000, 600};
        const ViewCamera cam = fit_view(v, c, vp);
        const Eigen::Matrix3f R = cam.R_cam_world;
        ASSERT_TRUE((R * R.transpose()).isIdentity(1e-5f));
        ASSERT_NEAR(R.determinant(), 1.0f, 1e-5f);
        float lo_u = std::numeric_limits<float>::max(), hi_u = -lo_u, lo_v = lo_u, hi_v = -lo_u;
        for (const auto& r : v) {
          float u = 0, w = 0, d = 0;
          ASSERT_TRUE(cam.project(r.position_m, u, w, d)) << az << "/" << el;
          lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u), lo_v = std::min(lo_v, w),
          hi_v = std::max(hi_v, w);
        }
        const std::string where =
            std::string(projection == RenderConfig::Projection::kPerspective ? "persp" : "ortho") + " az " +
            std::to_string(az) + " el " + std::to_string(el);
        EXPECT_GE(lo_u, 0) << where;
        EXPECT_LE(hi_u, vp.width_px) << where;
        EXPECT_GE(lo_v, 0) << where;
        EXPECT_LE(hi_v, vp.height_px) << where;
        const float fill = std::max((hi_u - lo_u) / vp.width_px, (hi_v - lo_v) / vp.height_px);
        EXPECT_GT(fill, 0.75f) << where;
      }
    }
  }
}

TEST(ViewCameraTest, GivenEyeAndTargetAreKept) {
  const auto v = box_cloud();
  RenderConfig c;
  c.eye_m = Eigen::Vector3d(0, 0, 10);
  c.target_m = Eigen::Vector3d(10, -5, 2);
  const ViewCamera cam = fit_view(v, c, {0, 0, 800, 600});
  EXPECT_TRUE(cam.eye_m.isApprox(Eigen::Vector3f(0, 0, 10)));
  float u = 0, w = 0, d = 0;
  ASSERT_TRUE(cam.project({10, -5, 2}, u, w, d));
  EXPECT_NEAR(u, 400, 1e-3);
  EXPECT_NEAR(w, 300, 1e-3);
  EXPECT_NEAR(d, (Eigen::Vector3d(10, -5, 2) - Eigen::Vector3d(0, 0, 10)).norm(), 1e-4);
  // Behind the eye: not drawn.
  EXPECT_FALSE(cam.project({-10, 5, 18}, u, w, d));
}

TEST(ViewCameraTest, NoFinitePositionThrows) {
  std::vector<fusion::VoxelRecord> v(3);
  for (auto& r : v) r.position_m.setConstant(std::numeric_limits<float>::infinity());
  EXPECT_THROW(fit_view(v, RenderConfig{}, {0, 0, 100, 100}), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::render
