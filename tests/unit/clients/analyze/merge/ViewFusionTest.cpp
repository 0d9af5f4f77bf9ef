#include <gtest/gtest.h>

#include <bit>

#include "SyntheticViews.hpp"
#include "clients/analyze/merge/ViewFusion.hpp"

namespace thermolio::analyze::merge {
namespace {

std::vector<SurfacePatches> patches_of(const std::vector<std::vector<fusion::VoxelRecord>>& views) {
  std::vector<SurfacePatches> out;
  for (const auto& voxels : views) {
    SurfacePatches& p = out.emplace_back(0.05);
    for (const fusion::VoxelRecord& v : voxels) p.add(v.position_m, v.weight_sum, v.observations);
  }
  return out;
}

// Two views of one wall (x = 2.01, y 0..2, z 0..1): A head-on (weight 0.9, 20 degC) over y 0..2, B at a
// grazing angle (weight 0.3, 25 degC: what a worse view's bias looks like) over y 1..3, 1 cm behind A's
// surface; B alone sees y 2..3.
struct TwoViews {
  std::vector<std::vector<fusion::VoxelRecord>> views;
  TwoViews() {
    views.push_back(test::plane_voxels({2.011, 0.0, 0.0}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                       2.0, 1.0, 0.02, 0.9f, 20.0f));
    views.push_back(test::plane_voxels({2.021, 1.0, 0.0}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                       2.0, 1.0, 0.02, 0.3f, 25.0f));
  }
};

TEST(ViewFusion, EachPatchKeepsItsBestViewAndNoAverage) {
  const TwoViews t;
  const std::vector<SurfacePatches> patches = patches_of(t.views);
  const FusedViews f = fuse_views(t.views, patches, 0.02, 0.005, MergeConfig{});
  ASSERT_EQ(f.voxels.size(), f.views_mask.size());
  std::size_t shared = 0, b_only = 0;
  for (std::size_t i = 0; i < f.voxels.size(); ++i) {
    const fusion::VoxelRecord& v = f.voxels[i];
    // Never a blend: every temperature is one view's.
    EXPECT_TRUE(v.temperature_c == 20.0f || v.temperature_c == 25.0f) << v.temperature_c;
    const float y = v.position_m.y();
    if (y > 1.1f && y < 1.9f) {
      ++shared;
      EXPECT_EQ(v.session_index, 0u) << "A's head-on view is the better one at y " << y;
      EXPECT_EQ(std::popcount(f.views_mask[i]), 2) << "both saw y " << y;
    } else if (y > 2.1f) {
      ++b_only;
      EXPECT_EQ(v.session_index, 1u);
      EXPECT_EQ(f.views_mask[i], 2u) << "only B saw y " << y;
    } else if (y < 0.9f) {
      EXPECT_EQ(f.views_mask[i], 1u) << "only A saw y " << y;
    }
  }
  EXPECT_GT(shared, 1500u);
  EXPECT_GT(b_only, 1500u);
  // The shared metre is one layer (A's), not A's and B's 1 cm apart.
  EXPECT_EQ(f.voxels_kept[0], t.views[0].size());
  EXPECT_LT(f.voxels_kept[1], t.views[1].size() * 6 / 10);
  EXPECT_GT(f.dropped_voxels, 2000u);
}

TEST(ViewFusion, AWorseViewFillsTheBestViewsHoles) {
  TwoViews t;
  // A has a 20 cm hole at y 1.4..1.6, z 0.4..0.6 (an occlusion); B sees through it.
  std::erase_if(t.views[0], [](const fusion::VoxelRecord& v) {
    return v.position_m.y() > 1.4f && v.position_m.y() < 1.6f && v.position_m.z() > 0.4f &&
           v.position_m.z() < 0.6f;
  });
  const FusedViews f = fuse_views(t.views, patches_of(t.views), 0.02, 0.005, MergeConfig{});
  std::size_t filled = 0;
  for (const fusion::VoxelRecord& v : f.voxels)
    if (v.position_m.y() > 1.45f && v.position_m.y() < 1.55f && v.position_m.z() > 0.45f &&
        v.position_m.z() < 0.55f) {
      EXPECT_EQ(v.session_index, 1u);
      ++filled;
    }
  EXPECT_EQ(filled, 16u);  // all 4 x 4 of B's voxels in the hole's middle 10 cm: patches A has no voxel in
}

TEST(ViewFusion, TheOtherFaceOfAnEdgeStaysWhereTheBestViewIsNext) {
  // A: a wall x = 2.011 up to y = 1.04, weight 0.9. B (weight 0.3): a side face y = 1.031 from the wall back
  // to x = 2.5. In the corner patch A is the best view; B's side-face voxels there that are not next to A's
  // stay.
  std::vector<std::vector<fusion::VoxelRecord>> views;
  views.push_back(test::plane_voxels({2.011, 0.0, 0.0}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                     1.04, 0.5, 0.02, 0.9f, 20.0f));
  views.push_back(test::plane_voxels({2.011, 1.031, 0.0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(),
                                     0.49, 0.5, 0.02, 0.3f, 25.0f));
  const FusedViews f = fuse_views(views, patches_of(views), 0.02, 0.005, MergeConfig{});
  EXPECT_GT(f.gap_voxels, 0u);
  std::size_t side_in_corner = 0;
  for (const fusion::VoxelRecord& v : f.voxels)
    if (v.session_index == 1 && v.position_m.x() < 2.05f) ++side_in_corner;
  EXPECT_EQ(side_in_corner, f.gap_voxels);
  EXPECT_EQ(f.voxels_kept[0], views[0].size());
}

TEST(ViewFusion, OneSessionsVoxelsInOneCellKeepTheBetter) {
  std::vector<std::vector<fusion::VoxelRecord>> views(1);
  fusion::VoxelRecord a;
  a.position_m = {0.011f, 0.011f, 0.011f};
  a.observations = 2;
  a.weight_sum = 1.0f;
  a.temperature_c = 10;
  a.voxel_size_m = 0.02f;
  fusion::VoxelRecord b = a;
  b.position_m = {0.015f, 0.012f, 0.013f};
  b.weight_sum = 1.6f;
  b.temperature_c = 12;
  views[0] = {a, b};
  const FusedViews f = fuse_views(views, patches_of(views), 0.02, 0.005, MergeConfig{});
  ASSERT_EQ(f.voxels.size(), 1u);
  EXPECT_EQ(f.voxels[0].temperature_c, 12.0f);
  EXPECT_EQ(f.same_cell_voxels, 1u);
}

TEST(ViewFusion, RefusesMoreThanThirtyTwoViews) {
  const std::vector<std::vector<fusion::VoxelRecord>> views(33);
  const std::vector<SurfacePatches> patches(33, SurfacePatches(0.05));
  EXPECT_THROW(fuse_views(views, patches, 0.02, 0.005, MergeConfig{}), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::analyze::merge
