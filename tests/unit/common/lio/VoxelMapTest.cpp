// VoxelMap against brute force: the k nearest among exactly the searched cells (and, with 27 cells and a
// radius up to one voxel, among all points), the density bound and spacing, and the window that keeps memory
// flat while the rig travels 10 km.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <tuple>

#include "common/lio/VoxelMap.hpp"

namespace thermolio::lio {
namespace {

using Key = std::tuple<int, int, int>;

// Voxel of p by the definition floor(p / size) (size a power of two, so no rounding question).
Key key_of(const Eigen::Vector3f& p, double size) {
  return {int(std::floor(p.x() / size)), int(std::floor(p.y() / size)), int(std::floor(p.z() / size))};
}

// The cells a neighbourhood of n searches, by its definition: offsets with at most 0 / 1 / 2 / 3 non-zero
// components for n = 1 / 7 / 19 / 27.
bool in_neighbourhood(const Key& q, const Key& p, int n) {
  const int dx = std::abs(std::get<0>(p) - std::get<0>(q));
  const int dy = std::abs(std::get<1>(p) - std::get<1>(q));
  const int dz = std::abs(std::get<2>(p) - std::get<2>(q));
  if (dx > 1 || dy > 1 || dz > 1) return false;
  const int nonzero = dx + dy + dz;
  const int allowed = n == 1 ? 0 : n == 7 ? 1 : n == 19 ? 2 : 3;
  return nonzero <= allowed;
}

std::vector<float> brute_force_sq(const std::vector<Eigen::Vector3f>& cloud, const std::vector<Key>& keys,
                                  const Eigen::Vector3f& q, std::size_t k, float max_d, double size, int n,
                                  bool all_cells) {
  std::vector<float> d;
  const Key kq = key_of(q, size);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!all_cells && !in_neighbourhood(kq, keys[i], n)) continue;
    const float dsq = (cloud[i] - q).squaredNorm();
    if (dsq <= max_d * max_d) d.push_back(dsq);
  }
  std::sort(d.begin(), d.end());
  if (d.size() > k) d.resize(k);
  return d;
}

std::vector<Eigen::Vector3f> random_cloud(std::size_t n, float half_extent_m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-half_extent_m, half_extent_m);
  std::vector<Eigen::Vector3f> cloud(n);
  for (auto& p : cloud) p = Eigen::Vector3f(u(rng), u(rng), u(rng));
  return cloud;
}

VoxelMapConfig keep_everything(int neighbourhood) {
  VoxelMapConfig c;
  c.voxel_size_m = 0.5;
  c.max_points_per_voxel = 256;  // far above the densest voxel of the test clouds: the map holds them all
  c.min_point_spacing_m = 0;
  c.window_radius_m = 1000;
  c.search_neighbourhood = neighbourhood;
  return c;
}

void expect_matches_brute_force(const VoxelMap& map, const std::vector<Eigen::Vector3f>& cloud,
                                const std::vector<Eigen::Vector3f>& queries, std::size_t k, float max_d,
                                bool all_cells) {
  std::vector<Eigen::Vector3f> found;
  std::vector<float> found_sq;
  const int n = map.config().search_neighbourhood;
  std::vector<Key> keys;
  for (const auto& p : cloud) keys.push_back(key_of(p, map.config().voxel_size_m));
  for (const auto& q : queries) {
    const std::size_t count = map.nearest(q, k, max_d, found, found_sq);
    const auto truth = brute_force_sq(cloud, keys, q, k, max_d, map.config().voxel_size_m, n, all_cells);
    ASSERT_EQ(count, truth.size()) << "n " << n << " q " << q.transpose();
    ASSERT_EQ(found.size(), count);
    for (std::size_t i = 0; i < count; ++i) {
      EXPECT_FLOAT_EQ(found_sq[i], truth[i]) << "n " << n << " neighbour " << i;
      EXPECT_FLOAT_EQ((found[i] - q).squaredNorm(), truth[i]);  // the point really is at that distance
    }
  }
}

TEST(VoxelMap, NearestIsTheBruteForceNearestAmongTheSearchedCells) {
  const auto cloud = random_cloud(20000, 4.0f, 1);  // ~5 points per 0.5 m voxel
  const auto queries = random_cloud(300, 4.5f, 2);
  for (int n : {1, 7, 19, 27}) {
    VoxelMap map(keep_everything(n));
    map.insert(cloud);
    ASSERT_EQ(map.point_count(), cloud.size());
    for (std::size_t k : {std::size_t{1}, std::size_t{5}, std::size_t{20}})
      for (float max_d : {0.2f, 0.5f, 2.0f}) expect_matches_brute_force(map, cloud, queries, k, max_d, false);
  }
}

TEST(VoxelMap, TwentySevenCellsWithinOneVoxelIsTheExactNearest) {
  // Every point within one voxel size of q lies in q's 3x3x3 block: the result is the global k nearest.
  const auto cloud = random_cloud(5000, 3.0f, 3);
  const auto queries = random_cloud(300, 3.0f, 4);
  VoxelMap map(keep_everything(27));
  map.insert(cloud);
  expect_matches_brute_force(map, cloud, queries, 5, 0.5f, /*all_cells=*/true);
}

TEST(VoxelMap, SparseCloudsAndEdgeCases) {
  VoxelMap map(keep_everything(7));
  std::vector<Eigen::Vector3f> out{Eigen::Vector3f::Ones()};
  EXPECT_EQ(map.nearest(Eigen::Vector3f::Zero(), 5, 1.0f, out), 0u);  // empty map
  EXPECT_TRUE(out.empty());
  const std::vector<Eigen::Vector3f> two{{0.1f, 0.1f, 0.1f}, {0.3f, 0.1f, 0.1f}};
  map.insert(two);
  EXPECT_EQ(map.nearest(Eigen::Vector3f(0.12f, 0.1f, 0.1f), 5, 1.0f, out), 2u);
  EXPECT_EQ(out[0], two[0]);
  EXPECT_EQ(map.nearest(Eigen::Vector3f(0.12f, 0.1f, 0.1f), 0, 1.0f, out), 0u);
  EXPECT_EQ(map.nearest(Eigen::Vector3f(NAN, 0, 0), 5, 1.0f, out), 0u);
  EXPECT_THROW(map.nearest(Eigen::Vector3f::Zero(), VoxelMap::kMaxNeighbours + 1, 1.0f, out),
               std::invalid_argument);
  const std::vector<Eigen::Vector3f> bad{{NAN, 0, 0}, {INFINITY, 0, 0}, {1e30f, 0, 0}};
  map.insert(bad);
  EXPECT_EQ(map.point_count(), 2u);
  // Negative coordinates: -0.1 is in voxel -1, not 0 (floor, not truncation).
  EXPECT_EQ(map.voxel_of(Eigen::Vector3f(-0.1f, 0.1f, -0.6f)), (std::array<int32_t, 3>{-1, 0, -2}));
}

TEST(VoxelMap, DensityIsBoundedAndPointsKeepTheirSpacing) {
  VoxelMapConfig c;
  c.voxel_size_m = 0.5;
  c.max_points_per_voxel = 20;
  c.min_point_spacing_m = 0.1;
  VoxelMap map(c);
  // 5000 points in one voxel [0, 0.5)^3.
  auto cloud = random_cloud(5000, 0.25f, 5);
  for (auto& p : cloud) p += Eigen::Vector3f::Constant(0.25f);
  map.insert(cloud);
  EXPECT_EQ(map.voxel_count(), 1u);
  EXPECT_EQ(map.point_count(), 20u);
  std::vector<Eigen::Vector3f> held;
  map.copy_points(held);
  ASSERT_EQ(held.size(), 20u);
  for (std::size_t i = 0; i < held.size(); ++i) {
    EXPECT_NE(std::find(cloud.begin(), cloud.end(), held[i]), cloud.end());  // a real input point
    for (std::size_t j = i + 1; j < held.size(); ++j) EXPECT_GE((held[i] - held[j]).norm(), 0.1f);
  }
  // Spacing alone: a sparse voxel refuses a point 5 cm from one it holds, takes one 15 cm away.
  VoxelMap sparse(c);
  const std::vector<Eigen::Vector3f> a{{0.1f, 0.1f, 0.1f}, {0.15f, 0.1f, 0.1f}, {0.1f, 0.25f, 0.1f}};
  sparse.insert(a);
  EXPECT_EQ(sparse.point_count(), 2u);
  // Inserting the same point twice adds nothing.
  sparse.insert(std::span(a.data(), 1));
  EXPECT_EQ(sparse.point_count(), 2u);
}

TEST(VoxelMap, RecentreDropsVoxelsOutsideTheWindowAndKeepsTheRest) {
  VoxelMapConfig c = keep_everything(7);
  c.window_radius_m = 5;
  c.recentre_min_travel_m = 0;  // exact window on every call
  VoxelMap map(c);
  const auto cloud = random_cloud(30000, 10.0f, 6);
  map.insert(cloud);
  ASSERT_EQ(map.point_count(), cloud.size());
  const Eigen::Vector3d rig(3.0, -1.0, 0.5);
  map.recentre(rig);
  // Truth: the points whose voxel centre is within the radius of the rig.
  std::vector<Eigen::Vector3f> inside;
  for (const auto& p : cloud) {
    const Key k = key_of(p, 0.5);
    const Eigen::Vector3d centre((std::get<0>(k) + 0.5) * 0.5, (std::get<1>(k) + 0.5) * 0.5,
                                 (std::get<2>(k) + 0.5) * 0.5);
    if ((centre - rig).norm() <= 5.0) inside.push_back(p);
  }
  EXPECT_EQ(map.point_count(), inside.size());
  std::vector<Eigen::Vector3f> held;
  map.copy_points(held);
  auto less = [](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
  };
  std::sort(held.begin(), held.end(), less);
  std::sort(inside.begin(), inside.end(), less);
  EXPECT_EQ(held, inside);
  // The hash table still finds everything after the deletions (backward shift keeps chains intact).
  expect_matches_brute_force(map, inside, random_cloud(300, 6.0f, 7), 5, 1.0f, false);
  // New points outside the window are not added; inside they are.
  const std::vector<Eigen::Vector3f> far{{-9.0f, 9.0f, 9.0f}}, near{{3.01f, -1.01f, 0.51f}};
  const std::size_t before = map.point_count();
  map.insert(far);
  EXPECT_EQ(map.point_count(), before);
  map.insert(near);
  EXPECT_EQ(map.point_count(), before + 1);
}

TEST(VoxelMap, MemoryStaysBoundedWhileTheRigTravelsTenKilometres) {
  VoxelMapConfig c;  // defaults: 0.5 m voxels, 20 points, 100 m window, sweep every metre
  c.window_radius_m = 50;
  VoxelMap map(c);
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-60.0f, 60.0f);
  std::vector<Eigen::Vector3f> scan(2000);
  std::size_t peak_points = 0, memory_at_1km = 0, peak_memory = 0;
  for (int step = 0; step <= 2000; ++step) {  // 5 m per step
    const Eigen::Vector3d rig(5.0 * step, 0.3 * step, 0);
    for (auto& p : scan) p = rig.cast<float>() + Eigen::Vector3f(u(rng), u(rng), u(rng) * 0.1f);
    map.insert(scan);
    map.recentre(rig);
    peak_points = std::max(peak_points, map.point_count());
    peak_memory = std::max(peak_memory, map.memory_bytes());
    if (step == 200) memory_at_1km = map.memory_bytes();
    // Nothing held is outside the window (+ the voxel half-diagonal) once recentred.
    if (step % 500 == 0) {
      std::vector<Eigen::Vector3f> held;
      map.copy_points(held);
      for (const auto& p : held) ASSERT_LE((p.cast<double>() - rig).norm(), 50.0 + 0.5);
    }
  }
  // A scan point lies within 85 m (its half-diagonal) of the rig that inserted it; the rig moves 5 m a step,
  // so after 28 steps it is more than 50 m + 1 m sweep lag + a voxel away and swept: the map holds at most the
  // last 28 scans, whatever the distance travelled (4 M points were inserted).
  EXPECT_GT(map.point_count(), 0u);
  EXPECT_LE(peak_points, 28u * 2000u);
  EXPECT_LE(peak_memory, memory_at_1km * 5 / 4);  // flat after the first kilometre
}

TEST(VoxelMapConfig, RefusesOutOfRangeValuesByName) {
  auto refused = [](auto edit, const char* key) {
    VoxelMapConfig c;
    edit(c);
    try {
      VoxelMap map(c);
      ADD_FAILURE() << key << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  refused([](VoxelMapConfig& c) { c.voxel_size_m = 0; }, "voxel_size_m");
  refused([](VoxelMapConfig& c) { c.voxel_size_m = NAN; }, "voxel_size_m");
  refused([](VoxelMapConfig& c) { c.max_points_per_voxel = 0; }, "max_points_per_voxel");
  refused([](VoxelMapConfig& c) { c.min_point_spacing_m = -1; }, "min_point_spacing_m");
  refused([](VoxelMapConfig& c) { c.window_radius_m = 0.1; }, "window_radius_m");
  refused([](VoxelMapConfig& c) { c.search_neighbourhood = 6; }, "search_neighbourhood");
  refused([](VoxelMapConfig& c) { c.recentre_min_travel_m = -1; }, "recentre_min_travel_m");
  VoxelMap map{VoxelMapConfig{}};
  EXPECT_THROW(map.recentre(Eigen::Vector3d(NAN, 0, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::lio
