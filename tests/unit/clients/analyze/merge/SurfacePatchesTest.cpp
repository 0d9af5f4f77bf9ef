#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "SyntheticViews.hpp"
#include "clients/analyze/merge/SurfacePatches.hpp"
#include "clients/analyze/merge/ViewCoverage.hpp"

namespace thermolio::analyze::merge {
namespace {

SurfacePatches patches_of(const std::vector<fusion::VoxelRecord>& voxels, double patch_m = 0.05) {
  SurfacePatches p(patch_m);
  for (const fusion::VoxelRecord& v : voxels) p.add(v.position_m, v.weight_sum, v.observations);
  return p;
}

TEST(SurfacePatches, AxisAlignedWallHasItsArea) {
  // A 3 m x 2 m wall at x = 1.013 (not on a patch boundary) and one at x = 1.0 exactly (every voxel on the
  // boundary: two patches deep), both 6 m^2.
  for (const double x : {1.013, 1.0}) {
    const auto voxels = test::plane_voxels({x, 0.0, 0.0}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                           3.0, 2.0, 0.02, 1.0f, 20.0f);
    EXPECT_NEAR(patches_of(voxels).area_m2(), 6.0, 6.0 * 0.04) << "x = " << x;
  }
}

TEST(SurfacePatches, TiltedAndThickSurfacesKeepTheirArea) {
  // 4 m x 2 m, turned 30 deg about z and 20 deg about x: |n_dominant| well below 1.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(30 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(20 * std::numbers::pi / 180, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const auto tilted = test::plane_voxels({0.3, 0.2, 0.1}, R * Eigen::Vector3d::UnitX(),
                                         R * Eigen::Vector3d::UnitY(), 4.0, 2.0, 0.015, 1.0f, 20.0f);
  EXPECT_NEAR(patches_of(tilted).area_m2(), 8.0, 8.0 * 0.08);
  // A floor three voxels (4.5 cm) thick: counted once, not three times.
  const auto thick = test::plane_voxels({0.0, 0.0, -0.01}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                        2.0, 2.0, 0.015, 1.0f, 20.0f, 3);
  EXPECT_NEAR(patches_of(thick).area_m2(), 4.0, 4.0 * 0.06);
}

TEST(SurfacePatches, TwoFacesOfABoxCountApart) {
  // The deck and underside of a 0.6 m slab: two runs per column.
  auto top = test::plane_voxels({0.0, 0.0, 0.61}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 2.0,
                                1.0, 0.02, 1.0f, 20.0f);
  const auto bottom = test::plane_voxels({0.0, 0.0, 0.01}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                         2.0, 1.0, 0.02, 1.0f, 20.0f);
  top.insert(top.end(), bottom.begin(), bottom.end());
  EXPECT_NEAR(patches_of(top).area_m2(), 4.0, 4.0 * 0.04);
}

TEST(SurfacePatches, QualityIsTheMeanObservationWeight) {
  const auto voxels = test::plane_voxels({0.011, 0.011, 0.011}, Eigen::Vector3d::UnitX(),
                                         Eigen::Vector3d::UnitY(), 0.04, 0.04, 0.02, 0.7f, 20.0f);
  const SurfacePatches p = patches_of(voxels);
  EXPECT_NEAR(p.quality(p.key_of(voxels.front().position_m)), 0.7, 1e-6);
  EXPECT_EQ(p.quality({100, 100, 100}), 0.0);
  EXPECT_THROW(SurfacePatches(0.0), std::invalid_argument);
}

TEST(ViewCoverage, TheSecondViewAddsWhatTheFirstDidNotSee) {
  // View A: a wall 4 m wide; view B: the same wall's right half (1.5 cm off, a registration error, across a
  // patch boundary) and a side wall of 3 m^2 only it sees.
  const auto a = test::plane_voxels({2.043, 0.0, 0.0}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                    4.0, 2.0, 0.02, 1.0f, 20.0f);
  auto b = test::plane_voxels({2.058, 2.0, 0.0}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 2.0, 2.0,
                              0.02, 1.0f, 20.0f);
  const auto side = test::plane_voxels({0.5, 4.313, 0.0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(),
                                       1.5, 2.0, 0.02, 1.0f, 20.0f);
  b.insert(b.end(), side.begin(), side.end());
  const std::vector<SurfacePatches> views{patches_of(a), patches_of(b)};
  const std::vector<ViewCoverage> c = view_coverage(views, 1);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].area_m2, 8.0, 0.3);
  EXPECT_NEAR(c[0].added_area_m2, c[0].area_m2, 1e-9);  // the first adds all it sees
  EXPECT_NEAR(c[1].area_m2, 7.0, 0.3);
  EXPECT_NEAR(c[1].added_area_m2, 3.0, 0.25);  // the side wall; the shared half counts as seen
  // Without tolerance the shared half lies in other patches than A's: all of it new.
  EXPECT_GT(view_coverage(views, 0)[1].added_patches, c[1].added_patches);
}

}  // namespace
}  // namespace thermolio::analyze::merge
