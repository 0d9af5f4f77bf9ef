#include <gtest/gtest.h>

#include <bit>
#include <numbers>

#include "SyntheticViews.hpp"
#include "clients/analyze/merge/SessionMerger.hpp"

namespace thermolio::analyze::merge {
namespace {

// Three views of a corner of two walls (wall 1: x = 3.013, y 0..4; wall 2: y = 4.013, x 0..3; both 2 m high),
// each in its own frame: A sees wall 1, B walls 1 and 2 (its frame turned 40 deg and shifted), C wall 2 only.
struct ThreeViews {
  std::vector<std::vector<fusion::VoxelRecord>> voxels;
  std::vector<Eigen::Isometry3d> reference_from_session;
  ThreeViews() {
    const auto wall1 = test::plane_voxels({3.013, 0.0, 0.0}, Eigen::Vector3d::UnitY(),
                                          Eigen::Vector3d::UnitZ(), 4.0, 2.0, 0.02, 0.8f, 20.0f);
    const auto wall2 = test::plane_voxels({0.0, 4.013, 0.0}, Eigen::Vector3d::UnitX(),
                                          Eigen::Vector3d::UnitZ(), 3.0, 2.0, 0.02, 0.8f, 22.0f);
    const Eigen::Isometry3d T_b(Eigen::Translation3d(1.5, -2.0, 0.1) *
                                Eigen::AngleAxisd(40 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()));
    const Eigen::Isometry3d T_c(Eigen::Translation3d(-4.0, 0.5, 0.0) *
                                Eigen::AngleAxisd(-25 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()));
    const auto in_frame = [](const std::vector<fusion::VoxelRecord>& v,
                             const Eigen::Isometry3d& reference_from) {
      std::vector<fusion::VoxelRecord> out = v;
      for (fusion::VoxelRecord& r : out)
        r.position_m = (reference_from.inverse() * r.position_m.cast<double>()).cast<float>();
      return out;
    };
    voxels.push_back(wall1);
    std::vector<fusion::VoxelRecord> b = wall1;
    b.insert(b.end(), wall2.begin(), wall2.end());
    voxels.push_back(in_frame(b, T_b));
    voxels.push_back(in_frame(wall2, T_c));
    reference_from_session = {Eigen::Isometry3d::Identity(), T_b, T_c};
  }
};

TEST(SessionMerger, EachViewAddsWhatTheOnesBeforeItDidNotSee) {
  const ThreeViews t;
  std::vector<MergeInput> inputs;
  for (std::size_t s = 0; s < 3; ++s)
    inputs.push_back(
        {"view" + std::to_string(s), "id" + std::to_string(s), t.voxels[s], t.reference_from_session[s]});
  SessionMerger merger(MergeConfig{}, anomaly::AnomalyConfig{});
  merger.set_anomaly_finder([](std::span<const fusion::VoxelRecord>) { return anomaly::DetectionResult{}; });
  const MergeResult r = merger.merge(inputs, fusion::FusionConfig{});
  ASSERT_EQ(r.coverage.size(), 3u);
  EXPECT_NEAR(r.coverage[0].area_m2, 8.0, 0.3);
  EXPECT_NEAR(r.coverage[1].area_m2, 14.0, 0.5);
  EXPECT_NEAR(r.coverage[1].added_area_m2, 6.0, 0.3);  // wall 2
  EXPECT_NEAR(r.coverage[2].area_m2, 6.0, 0.3);
  EXPECT_LT(r.coverage[2].added_area_m2, 0.05);  // nothing the others did not see
  EXPECT_NEAR(r.merged_area_m2, 14.0, 0.5);
  // The merged voxels in the reference frame: wall 1 seen by A and B, wall 2 by B and C.
  ASSERT_TRUE(r.merged_map.has_value());
  EXPECT_EQ(r.merged_map->map.voxel_count(), r.fused.voxels.size());
  EXPECT_EQ(r.merged_map->map.sessions(), (std::vector<std::string>{"id0", "id1", "id2"}));
  std::size_t on_wall1 = 0, on_wall2 = 0;
  for (std::size_t i = 0; i < r.fused.voxels.size(); ++i) {
    const Eigen::Vector3f& p = r.fused.voxels[i].position_m;
    if (std::abs(p.x() - 3.013f) < 0.01f && p.y() > 0.1f && p.y() < 3.9f) {
      ++on_wall1;
      EXPECT_EQ(r.fused.views_mask[i], 3u) << p.transpose();
    } else if (std::abs(p.y() - 4.013f) < 0.01f && p.x() < 2.9f && p.x() > 0.1f) {
      ++on_wall2;
      EXPECT_EQ(r.fused.views_mask[i], 6u) << p.transpose();
    }
  }
  EXPECT_GT(on_wall1, 15000u);
  EXPECT_GT(on_wall2, 11000u);
  EXPECT_TRUE(r.persistence.empty());
}

TEST(SessionMerger, ASessionWithoutVoxelsIsNamed) {
  const ThreeViews t;
  const std::vector<fusion::VoxelRecord> none;
  const std::vector<MergeInput> inputs{{"a", "ida", t.voxels[0], Eigen::Isometry3d::Identity()},
                                       {"empty", "ide", none, Eigen::Isometry3d::Identity()}};
  try {
    SessionMerger(MergeConfig{}, anomaly::AnomalyConfig{}).merge(inputs, fusion::FusionConfig{});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "empty: the map holds no voxels");
  }
}

}  // namespace
}  // namespace thermolio::analyze::merge
