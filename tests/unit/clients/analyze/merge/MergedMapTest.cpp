#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "SyntheticViews.hpp"
#include "clients/analyze/merge/MergedMap.hpp"
#include "common/fusion/ThermalMapFile.hpp"

namespace thermolio::analyze::merge {
namespace {

TEST(MergedMap, VoxelsComeBackFromTheSavedMapAsTheyWent) {
  // Voxels of two sessions across tile boundaries (4 m tiles), with a spread of temperatures.
  auto voxels = test::plane_voxels({3.5, -0.5, 0.011}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                   1.0, 1.0, 0.02, 0.8f, 21.0f);
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    voxels[i].session_index = static_cast<uint32_t>(i % 2);
    voxels[i].temperature_std_c = 0.25f;
    voxels[i].temperature_min_c = 20.5f;
    voxels[i].temperature_max_c = 21.5f;
  }
  fusion::FusionConfig config;
  MergedMap m = build_merged_map(voxels, config, {"west", "east"});
  EXPECT_EQ(m.duplicates, 0u);
  EXPECT_EQ(m.map.voxel_count(), voxels.size());
  const std::string path = ::testing::TempDir() + "/merged_map_test.tlmap";
  fusion::save_map(m.map, path);
  const fusion::ThermalVoxelMap back = fusion::load_map(path);
  EXPECT_EQ(back.sessions(), (std::vector<std::string>{"west", "east"}));
  std::vector<fusion::VoxelRecord> got = back.all_voxels();
  ASSERT_EQ(got.size(), voxels.size());
  const auto by_position = [](const fusion::VoxelRecord& a, const fusion::VoxelRecord& b) {
    return std::tie(a.position_m.x(), a.position_m.y()) < std::tie(b.position_m.x(), b.position_m.y());
  };
  std::sort(got.begin(), got.end(), by_position);
  std::sort(voxels.begin(), voxels.end(), by_position);
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR((got[i].position_m - voxels[i].position_m).norm(), 0.0, 1e-5);
    EXPECT_EQ(got[i].session_index, voxels[i].session_index);
    EXPECT_NEAR(got[i].temperature_std_c, 0.25f, 1e-5);
    EXPECT_EQ(got[i].temperature_c, voxels[i].temperature_c);
    EXPECT_EQ(got[i].observations, voxels[i].observations);
  }
}

TEST(MergedMap, TwoVoxelsOfOneCellKeepTheHeavier) {
  fusion::VoxelRecord a;
  a.position_m = {0.0101f, 0.0101f, 0.0101f};
  a.observations = 1;
  a.weight_sum = 0.5f;
  a.temperature_c = a.temperature_min_c = a.temperature_max_c = 10;
  a.voxel_size_m = 0.02f;
  fusion::VoxelRecord b = a;
  b.position_m = {0.0102f, 0.0102f, 0.0102f};
  b.weight_sum = 0.9f;
  b.temperature_c = b.temperature_min_c = b.temperature_max_c = 11;
  MergedMap m = build_merged_map(std::vector{a, b}, fusion::FusionConfig{}, {"only"});
  EXPECT_EQ(m.duplicates, 1u);
  ASSERT_EQ(m.map.voxel_count(), 1u);
  EXPECT_EQ(m.map.all_voxels()[0].temperature_c, 11.0f);
  b.session_index = 3;
  EXPECT_THROW(build_merged_map(std::vector{b}, fusion::FusionConfig{}, {"only"}), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::analyze::merge
