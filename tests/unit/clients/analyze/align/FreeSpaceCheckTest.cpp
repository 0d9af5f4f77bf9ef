// The free-space check on hand-made clouds: a viewer looking at a wall from a row of viewpoints. Another
// session's points on the wall agree; a post standing in the space the viewer saw through conflicts; a post
// behind the wall was never observed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "clients/analyze/align/FreeSpaceCheck.hpp"

namespace thermolio::analyze::align {
namespace {

// The wall x = 10, y in [-5, 5], z in [0, 4] at 0.1 m, seen from (0, y, 1.6) for y in -4..4.
AlignCloud wall_viewer() {
  AlignCloud c;
  for (double y = -5; y <= 5; y += 0.1) {
    for (double z = 0; z <= 4; z += 0.1) {
      c.points_m.emplace_back(10.0f, static_cast<float>(y), static_cast<float>(z));
      c.viewpoints_m.emplace_back(0.0f, static_cast<float>(std::clamp(std::round(y), -4.0, 4.0)), 1.6f);
      c.normals.emplace_back(-1.0f, 0.0f, 0.0f);
      c.curvature.push_back(0.0f);
    }
  }
  return c;
}

AlignCloud post(double x, double y) {
  AlignCloud c;
  for (double z = 0; z <= 3; z += 0.05)
    c.points_m.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  return c;
}

TEST(FreeSpaceCheck, TheSameWallAgrees) {
  const AlignCloud viewer = wall_viewer();
  const FreeSpaceConflicts c =
      free_space_conflicts(viewer, viewer, Eigen::Isometry3d::Identity(), FreeSpaceConfig{});
  EXPECT_GT(c.rays, 1000u);
  EXPECT_GT(c.cells_observed, 1000u);
  EXPECT_EQ(c.cells_seen_through, 0u);
  EXPECT_EQ(c.conflict_fraction, 0.0);
}

TEST(FreeSpaceCheck, APostInTheSpaceTheViewerSawThroughConflicts) {
  const AlignCloud viewer = wall_viewer();
  // Given in the other session's frame 2 m off: viewer_from_other moves it to (5, 0).
  Eigen::Isometry3d viewer_from_other = Eigen::Isometry3d::Identity();
  viewer_from_other.translation() = Eigen::Vector3d(2, 0, 0);
  const FreeSpaceConflicts c = free_space_conflicts(viewer, post(3, 0), viewer_from_other, FreeSpaceConfig{});
  EXPECT_GT(c.cells_observed, 10u);
  EXPECT_EQ(c.cells_seen_through, c.cells_observed) << "every observed cell of the post is free space";
  EXPECT_EQ(c.conflict_fraction, 1.0);
}

TEST(FreeSpaceCheck, APostBehindTheWallWasNeverObserved) {
  const AlignCloud viewer = wall_viewer();
  const FreeSpaceConflicts c =
      free_space_conflicts(viewer, post(12, 0), Eigen::Isometry3d::Identity(), FreeSpaceConfig{});
  EXPECT_EQ(c.cells_observed, 0u);
  EXPECT_EQ(c.conflict_fraction, 0.0);
}

TEST(FreeSpaceCheck, GrazingRaysAndAViewerWithoutViewpointsCastNothing) {
  AlignCloud viewer = wall_viewer();
  // Normals along the wall: every ray would graze its point's surface.
  for (Eigen::Vector3f& n : viewer.normals) n = Eigen::Vector3f::UnitY();
  EXPECT_EQ(free_space_conflicts(viewer, post(5, 0), Eigen::Isometry3d::Identity(), FreeSpaceConfig{}).rays,
            0u);
  viewer = wall_viewer();
  viewer.viewpoints_m.clear();
  const FreeSpaceConflicts c =
      free_space_conflicts(viewer, post(5, 0), Eigen::Isometry3d::Identity(), FreeSpaceConfig{});
  EXPECT_EQ(c.rays, 0u);
  EXPECT_GT(c.cells, 0u);
  EXPECT_EQ(c.conflict_fraction, 0.0);
}

}  // namespace
}  // namespace thermolio::analyze::align
