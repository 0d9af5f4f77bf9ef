// VoxelDownsampler against a brute-force scan: one index per occupied voxel, the point nearest its centre
// (the first of equals), ascending, non-finite and out-of-range points never chosen, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <tuple>

#include "common/geometry/VoxelDownsample.hpp"

namespace thermolio::geometry {
namespace {

std::vector<uint32_t> brute_force(const std::vector<Eigen::Vector3f>& points, float leaf) {
  // Independent of the grid: a std::map from the floored coordinates, distances in double.
  std::map<std::tuple<long, long, long>, std::pair<uint32_t, double>> best;
  for (uint32_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    if (!p.allFinite()) continue;
    const Eigen::Vector3f s = p / leaf;
    const std::tuple<long, long, long> key{long(std::floor(s.x())), long(std::floor(s.y())),
                                           long(std::floor(s.z()))};
    const Eigen::Vector3d centre(std::get<0>(key) + 0.5, std::get<1>(key) + 0.5, std::get<2>(key) + 0.5);
    const double d = (s.cast<double>() - centre).squaredNorm();
    const auto it = best.find(key);
    if (it == best.end() || d < it->second.second) best[key] = {i, d};
  }
  std::vector<uint32_t> out;
  for (const auto& [key, chosen] : best) out.push_back(chosen.first);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(VoxelDownsampler, KeepsThePointNearestEachVoxelCentreInInputOrder) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-20.0f, 20.0f);
  std::vector<Eigen::Vector3f> points(20000);
  for (auto& p : points) p = {u(rng), u(rng), 0.3f * u(rng)};
  VoxelDownsampler filter;
  std::vector<uint32_t> kept;
  for (const float leaf : {0.5f, 2.0f, 0.2f, 0.5f}) {  // reused: a warm filter gives the same answers
    filter.select(
        points.size(), leaf, [&](std::size_t i) { return points[i]; }, kept);
    EXPECT_EQ(kept, brute_force(points, leaf)) << "leaf " << leaf;
  }
}

TEST(VoxelDownsampler, FirstOfEquallyNearPointsWinsAndBadPointsAreNeverChosen) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> points{{nan, 0, 0},          {0.2f, 0.5f, 0.5f},
                                            {0.8f, 0.5f, 0.5f},  // 1 and 2 equally far from (0.5, 0.5, 0.5)
                                            {1e12f, 0, 0},        {1.5f, 0.5f, 0.5f},
                                            {0.5f, 0.5f, 0.5f},  // 5: exactly the centre of voxel 0
                                            {-0.5f, -0.5f, -0.5f}};
  VoxelDownsampler filter;
  std::vector<uint32_t> kept;
  filter.select(
      points.size(), 1.0f, [&](std::size_t i) { return points[i]; }, kept);
  EXPECT_EQ(kept, (std::vector<uint32_t>{4, 5, 6}));
  filter.select(
      3, 1.0f, [&](std::size_t i) { return points[i]; }, kept);
  EXPECT_EQ(kept, (std::vector<uint32_t>{1}));
  filter.select(
      0, 1.0f, [&](std::size_t i) { return points[i]; }, kept);
  EXPECT_TRUE(kept.empty());
}

TEST(VoxelDownsampler, RefusesALeafThatIsNotPositiveAndFinite) {
  VoxelDownsampler filter;
  std::vector<uint32_t> kept;
  auto any = [](std::size_t) { return Eigen::Vector3f::Zero().eval(); };
  for (const float leaf : {0.0f, -1.0f, std::numeric_limits<float>::infinity(), std::nanf("")}) {
    EXPECT_THROW(filter.select(1, leaf, any, kept), std::invalid_argument) << leaf;
  }
}

}  // namespace
}  // namespace thermolio::geometry
