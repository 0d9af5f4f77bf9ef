// voxel_downsample against an independent voxel count (std::map of floor(p / leaf)), and its promises:
// real input points (stamp and intensity kept), the one nearest the voxel centre, input order kept.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <tuple>

#include "common/lio/Downsample.hpp"

namespace thermolio::lio {
namespace {

std::vector<LidarPoint> random_scan(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-20.0f, 20.0f);
  std::vector<LidarPoint> scan(n);
  for (std::size_t i = 0; i < n; ++i)
    scan[i] = LidarPoint{Eigen::Vector3f(u(rng), u(rng), u(rng) * 0.1f), float(i % 256), int64_t(1000 * i)};
  return scan;
}

TEST(Downsample, OneRealPointPerVoxelNearestItsCentreInInputOrder) {
  const auto scan = random_scan(24000, 1);
  const float leaf = 0.5f;  // a power of two: floor(p / leaf) == floor(p * (1 / leaf)) exactly
  using Key = std::tuple<int, int, int>;
  std::map<Key, std::size_t> best;  // truth: voxel -> index of the point nearest its centre
  auto key = [&](const Eigen::Vector3f& p) {
    return Key{int(std::floor(p.x() / leaf)), int(std::floor(p.y() / leaf)), int(std::floor(p.z() / leaf))};
  };
  auto centre_dist = [&](const Eigen::Vector3f& p) {
    const Key k = key(p);
    const Eigen::Vector3f c((std::get<0>(k) + 0.5f) * leaf, (std::get<1>(k) + 0.5f) * leaf,
                            (std::get<2>(k) + 0.5f) * leaf);
    return (p - c).squaredNorm();
  };
  for (std::size_t i = 0; i < scan.size(); ++i) {
    auto [it, added] = best.emplace(key(scan[i].position_m), i);
    if (!added && centre_dist(scan[i].position_m) < centre_dist(scan[it->second].position_m)) it->second = i;
  }
  std::vector<LidarPoint> out;
  voxel_downsample(scan, leaf, out);
  ASSERT_EQ(out.size(), best.size());
  ASSERT_LT(out.size(), scan.size());
  for (std::size_t j = 0; j < out.size(); ++j) {
    const std::size_t i = best.at(key(out[j].position_m));
    EXPECT_EQ(out[j].position_m, scan[i].position_m);
    EXPECT_EQ(out[j].stamp_ns, scan[i].stamp_ns);
    EXPECT_EQ(out[j].intensity, scan[i].intensity);
    if (j > 0) {
      EXPECT_LT(out[j - 1].stamp_ns, out[j].stamp_ns);  // time order kept
    }
  }
}

TEST(Downsample, EdgeCases) {
  const auto scan = random_scan(100, 2);
  std::vector<LidarPoint> out(7);
  voxel_downsample(scan, 0.0f, out);  // no filter: a copy
  ASSERT_EQ(out.size(), scan.size());
  EXPECT_EQ(out.back().stamp_ns, scan.back().stamp_ns);
  voxel_downsample({}, 0.5f, out);
  EXPECT_TRUE(out.empty());
  voxel_downsample(scan, 1000.0f, out);  // one voxel... or a few around the origin
  EXPECT_LE(out.size(), 8u);
  EXPECT_GE(out.size(), 1u);
  EXPECT_THROW(voxel_downsample(scan, NAN, out), std::invalid_argument);
  std::vector<LidarPoint> self = scan;
  EXPECT_THROW(voxel_downsample(self, 0.5f, self), std::invalid_argument);
  std::vector<LidarPoint> bad = scan;
  bad[3].position_m.x() = NAN;
  bad[4].position_m.y() = 1e30f;
  voxel_downsample(bad, 0.01f, out);  // tiny leaf: every finite point its own voxel
  EXPECT_EQ(out.size(), scan.size() - 2);
}

}  // namespace
}  // namespace thermolio::lio
