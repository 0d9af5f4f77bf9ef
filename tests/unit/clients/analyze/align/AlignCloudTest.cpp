// The alignment's inputs: viewpoints interpolated from the trajectory (and none far outside it), thinning
// that keeps real points with their viewpoints, and the point-to-plane agreement with its constraint on
// hand-made planes.
#include <gtest/gtest.h>

#include <cmath>

#include "clients/analyze/align/AlignCloud.hpp"
#include "clients/analyze/align/SurfaceAgreement.hpp"

namespace thermolio::analyze::align {
namespace {

constexpr int64_t kT0 = 1'780'000'000'000'000'000;

Trajectory two_poses() {
  Trajectory t(2);
  t[0].stamp_ns = kT0;
  t[0].position_m = {0, 0, 1};
  t[1].stamp_ns = kT0 + 2'000'000'000;
  t[1].position_m = {4, 2, 1};
  return t;
}

TEST(AlignCloud, ViewpointsFollowTheTrajectoryAndNotBeyondIt) {
  const Trajectory t = two_poses();
  EXPECT_TRUE(position_at(t, kT0 + 500'000'000, 1.0).isApprox(Eigen::Vector3f(1, 0.5, 1)));
  EXPECT_TRUE(position_at(t, kT0 - 300'000'000, 1.0).isApprox(Eigen::Vector3f(0, 0, 1)));  // within the gap
  EXPECT_FALSE(position_at(t, kT0 + 3'500'000'000, 1.0).allFinite());                      // 1.5 s after
}

TEST(AlignCloud, ThinningKeepsRealPointsAndTheirViewpoints) {
  std::vector<fusion::VoxelRecord> voxels(4);
  voxels[0].position_m = {0.01f, 0.01f, 0.01f};
  voxels[0].first_ns = kT0;
  voxels[1].position_m = {0.05f, 0.05f, 0.05f};  // nearer the centre of the 0.1 m cube: kept
  voxels[1].first_ns = kT0 + 1'000'000'000;
  voxels[2].position_m = {1.05f, 0.05f, 0.05f};
  voxels[2].first_ns = kT0 + 9'000'000'000;  // 7 s after the trajectory: no viewpoint
  voxels[3].position_m = {NAN, 0, 0};
  const Trajectory t = two_poses();
  const AlignCloud c = thin_voxels(voxels, 0.1f, &t);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points_m[0], voxels[1].position_m);
  EXPECT_TRUE(c.viewpoints_m[0].isApprox(Eigen::Vector3f(2, 1, 1)));
  EXPECT_FALSE(c.viewpoints_m[1].allFinite());
  EXPECT_FALSE(c.has_normals());
  EXPECT_FALSE(thin_voxels(voxels, 0.1f, nullptr).has_viewpoints());
  EXPECT_THROW(thin_voxels(voxels, 0.0f, nullptr), std::invalid_argument);
}

// Points on the planes given by their normals through the origin region, 0.1 m apart, normals exact.
AlignCloud planes(bool ground, bool wall_x, bool wall_y) {
  AlignCloud c;
  const auto add = [&c](const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
    c.points_m.push_back(p);
    c.normals.push_back(n);
    c.curvature.push_back(0.0f);
  };
  for (float u = 0.05f; u < 4; u += 0.1f) {
    for (float v = 0.05f; v < 4; v += 0.1f) {
      if (ground) add({u, v, 0}, Eigen::Vector3f::UnitZ());
      if (wall_x) add({0, u, v}, Eigen::Vector3f::UnitX());
      if (wall_y) add({u, 0, v}, Eigen::Vector3f::UnitY());
    }
  }
  return c;
}

TEST(SurfaceAgreement, ACornerFixesEveryDirectionAPlaneDoesNot) {
  const AgreementTolerance tolerance{0.2, 0.05};
  const AlignCloud corner = planes(true, true, true);
  const SurfaceAgreement same =
      SurfaceIndex(corner).agreement(corner, Eigen::Isometry3d::Identity(), tolerance);
  EXPECT_EQ(same.overlap_fraction, 1.0);
  EXPECT_LT(same.rmse_m, 1e-6);
  EXPECT_GT(same.weakest_constraint, 0.05);

  const AlignCloud ground = planes(true, false, false);
  const SurfaceAgreement flat =
      SurfaceIndex(ground).agreement(ground, Eigen::Isometry3d::Identity(), tolerance);
  EXPECT_EQ(flat.overlap_fraction, 1.0);
  EXPECT_LT(flat.weakest_constraint, 1e-9);
  EXPECT_NE(flat.weakest_direction, "z");  // the one direction a ground plane does fix

  // Two walls without the ground: nothing fixes the height.
  const AlignCloud walls = planes(false, true, true);
  const SurfaceAgreement upright =
      SurfaceIndex(walls).agreement(walls, Eigen::Isometry3d::Identity(), tolerance);
  EXPECT_LT(upright.weakest_constraint, 1e-9);
  EXPECT_EQ(upright.weakest_direction, "z");
}

TEST(SurfaceAgreement, PointsOffTheSurfaceAreNotInliers) {
  const AlignCloud ground = planes(true, false, false);
  const SurfaceIndex index(ground);
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
  up.translation().z() = 0.03;
  const SurfaceAgreement near = index.agreement(ground, up, {0.2, 0.05});
  EXPECT_EQ(near.overlap_fraction, 1.0);
  EXPECT_NEAR(near.rmse_m, 0.03, 1e-5);
  EXPECT_NEAR(near.fitness_m2, 0.0009, 1e-7);
  up.translation().z() = 0.08;
  EXPECT_EQ(index.agreement(ground, up, {0.2, 0.05}).inliers, 0u);
}

}  // namespace
}  // namespace thermolio::analyze::align
