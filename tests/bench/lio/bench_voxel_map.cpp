// bench_voxel_map: the LIO map side on one core — VoxelMap insert rate, k = 5 nearest-neighbour query time
// at 100 k and 1 M map points (7, 19 and 27 searched cells), recentre sweeps, plane fits, and the voxel
// downsampling of a 24 k-point (Avia) scan, ours against PCL's VoxelGrid when PCL is installed.
// Prints figures; never fails on time.
//   build/bin/bench_voxel_map [repetitions]
#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <tuple>
#include <vector>

#include "common/lio/Downsample.hpp"
#include "common/lio/PlaneFit.hpp"
#include "common/lio/VoxelMap.hpp"

#ifdef THERMOLIO_BENCH_HAVE_PCL
#include "tests/bench/lio/PclVoxelGrid.hpp"
#endif

namespace {

using namespace thermolio::lio;
// CPU time of this thread, not wall time: the figures are per core, and a loaded (shared) host would otherwise
// count the other processes' time slices.
struct Clock {
  using duration = std::chrono::nanoseconds;
  using rep = duration::rep;
  using period = duration::period;
  using time_point = std::chrono::time_point<Clock>;
  static constexpr bool is_steady = true;
  static time_point now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return time_point(duration(ts.tv_sec * 1'000'000'000LL + ts.tv_nsec));
  }
};

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// A built-up area of half-side half_m: the ground, and 8 m walls every 10 m along x and y (the surfaces a
// LiDAR sees in a street or a hall), points with 1 cm noise.
class Scene {
 public:
  Scene(float half_m, unsigned seed) : half_(half_m), rng_(seed) {}
  Eigen::Vector3f point(float noise_m = 0.01f) {
    std::uniform_real_distribution<float> u(-half_, half_), h(0.0f, 8.0f), pick(0.0f, 1.0f);
    std::normal_distribution<float> n(0.0f, noise_m);
    const int walls = static_cast<int>(2 * half_ / 10);
    const float ground_area = 4 * half_ * half_, wall_area = 2.0f * walls * 2 * half_ * 8;
    Eigen::Vector3f p;
    if (pick(rng_) < ground_area / (ground_area + wall_area)) {
      p = {u(rng_), u(rng_), 0};
    } else {
      std::uniform_int_distribution<int> w(0, walls - 1);
      const float at = -half_ + 5.0f + 10.0f * w(rng_);
      p = pick(rng_) < 0.5f ? Eigen::Vector3f(at, u(rng_), h(rng_)) : Eigen::Vector3f(u(rng_), at, h(rng_));
    }
    return p + Eigen::Vector3f(n(rng_), n(rng_), n(rng_));
  }

 private:
  float half_;
  std::mt19937 rng_;
};

struct BuiltMap {
  double offered = 0, insert_ms = 0;
};

BuiltMap build(VoxelMap& map, Scene& scene, std::size_t target_points) {
  BuiltMap b;
  std::vector<Eigen::Vector3f> batch(10000);
  while (map.point_count() < target_points && b.offered < 50.0 * target_points) {
    for (auto& p : batch) p = scene.point();
    const auto t0 = Clock::now();
    map.insert(batch);
    b.insert_ms += ms_since(t0);
    b.offered += batch.size();
  }
  return b;
}

void bench_map(std::size_t target_points, float half_m, int repetitions) {
  for (int neighbourhood : {7, 19, 27}) {
    VoxelMapConfig c;  // defaults: 0.5 m voxels, 20 points >= 0.1 m apart, 100 m window
    c.search_neighbourhood = neighbourhood;
    VoxelMap map(c);
    Scene scene(half_m, 1);
    const BuiltMap built = build(map, scene, target_points);
    if (neighbourhood == 7) {
      std::printf("map %7zu points, %6zu voxels, %5.1f MB: built from %.2f M offered points in %.0f ms "
                  "(%.0f ns per offered point, %.2f M points/s)\n",
                  map.point_count(), map.voxel_count(), map.memory_bytes() / 1e6, built.offered / 1e6,
                  built.insert_ms, 1e6 * built.insert_ms / built.offered, built.offered / built.insert_ms / 1e3);
      // A downsampled scan (5 000 points) added to the full map: most are refused by spacing or density.
      std::vector<Eigen::Vector3f> scan(5000);
      std::vector<double> t;
      for (int r = 0; r < repetitions; ++r) {
        for (auto& p : scan) p = scene.point();
        const auto t0 = Clock::now();
        map.insert(scan);
        t.push_back(ms_since(t0));
      }
      std::printf("  insert a 5 000-point scan into it: %.3f ms (%.0f ns per point)\n", median(t),
                  1e6 * median(t) / scan.size());
      // A sweep (the rig moved past recentre_min_travel_m), drops nothing here: the window holds it all.
      std::vector<double> s;
      for (int r = 0; r < repetitions; ++r) {
        const auto t0 = Clock::now();
        map.recentre(Eigen::Vector3d(1.5 * (r + 1), 0, 0));
        s.push_back(ms_since(t0));
      }
      std::printf("  recentre sweep: %.3f ms (every recentre_min_travel_m = %.1f m of travel)\n", median(s),
                  c.recentre_min_travel_m);
    }
    // Queries as the LIO makes them: scan points near the surfaces (5 cm off), k = 5, within 1 m.
    Scene queries_scene(half_m, 2);
    std::vector<Eigen::Vector3f> queries(100000);
    for (auto& q : queries) q = queries_scene.point(0.05f);
    std::vector<Eigen::Vector3f> out;
    out.reserve(VoxelMap::kMaxNeighbours);
    std::vector<double> per_query_ns;
    std::size_t found = 0;
    for (int r = 0; r < repetitions; ++r) {
      found = 0;
      const auto t0 = Clock::now();
      for (const auto& q : queries) found += map.nearest(q, 5, 1.0f, out);
      per_query_ns.push_back(1e6 * ms_since(t0) / queries.size());
    }
    // The same queries in a spatially coherent order (by 4 m block), as a scan's points in time order come
    // (a rosette beam moves < 1 deg between shots): neighbouring queries share cache lines.
    std::vector<Eigen::Vector3f> ordered = queries;
    auto block = [](const Eigen::Vector3f& p) {
      return std::make_tuple(int(std::floor(p.z() / 4)), int(std::floor(p.y() / 4)), int(std::floor(p.x() / 4)));
    };
    std::sort(ordered.begin(), ordered.end(), [&](const auto& a, const auto& b) { return block(a) < block(b); });
    std::vector<double> ordered_ns;
    for (int r = 0; r < repetitions; ++r) {
      const auto t0 = Clock::now();
      for (const auto& q : ordered) found += map.nearest(q, 5, 1.0f, out);
      ordered_ns.push_back(1e6 * ms_since(t0) / queries.size());
    }
    std::printf("  k=5 nearest, %2d cells: %6.0f ns per query in random order, %6.0f ns in scan-like order "
                "(%.2f neighbours found on average)\n",
                neighbourhood, median(per_query_ns), median(ordered_ns),
                double(found) / queries.size() / (repetitions + 1));
  }
}

void bench_plane_fit(int repetitions) {
  Scene scene(20, 3);
  VoxelMap map(VoxelMapConfig{});
  build(map, scene, 200000);
  std::vector<std::vector<Eigen::Vector3f>> sets;
  std::vector<Eigen::Vector3f> out;
  for (int i = 0; i < 20000; ++i)
    if (map.nearest(scene.point(0.05f), 5, 1.0f, out) == 5) sets.push_back(out);
  std::vector<double> t;
  std::size_t valid = 0;
  for (int r = 0; r < repetitions; ++r) {
    valid = 0;
    const auto t0 = Clock::now();
    for (const auto& s : sets) valid += fit_plane(s, 0.1f).has_value() ? 1 : 0;
    t.push_back(1e6 * ms_since(t0) / sets.size());
  }
  std::printf("fit_plane of 5 neighbours: %.0f ns per fit (%.1f %% valid at 0.1 m)\n", median(t),
              100.0 * valid / sets.size());
}

// An Avia-like scan from inside the Scene's street grid: rays from 1.5 m above the ground, uniform over a
// 70 x 77 deg field of view around +x, to the first surface (ground, or an 8 m wall every 10 m), 2 cm noise
// along the ray. Its density falls with range squared, as a real scan's does.
std::vector<LidarPoint> lidar_like_scan(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> az(-0.61f, 0.61f), el(-0.67f, 0.67f);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  const Eigen::Vector3f origin(0.3f, 0.2f, 1.5f);
  auto wall_hit = [](float o, float d, float oz, float dz, float& t) {  // walls at 5 + 10 k
    if (std::abs(d) < 1e-6f) return false;
    for (int k = -10; k <= 10; ++k) {
      const float tk = (5.0f + 10.0f * k - o) / d;
      if (tk <= 0 || tk > 100) continue;
      const float z = oz + tk * dz;
      if (z >= 0 && z <= 8 && (tk < t)) t = tk;
    }
    return true;
  };
  std::vector<LidarPoint> scan;
  while (scan.size() < n) {
    const float a = az(rng), e = el(rng);
    const Eigen::Vector3f d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    float t = d.z() < 0 ? -origin.z() / d.z() : 1e9f;
    wall_hit(origin.x(), d.x(), origin.z(), d.z(), t);
    wall_hit(origin.y(), d.y(), origin.z(), d.z(), t);
    if (t > 100) continue;  // sky
    scan.push_back(LidarPoint{origin + (t + noise(rng)) * d, 10.0f, int64_t(4167 * scan.size())});
  }
  return scan;
}

void bench_downsample(int repetitions) {
  const std::vector<LidarPoint> scan = lidar_like_scan(24000, 4);
  for (float leaf : {0.2f, 0.5f}) {
    std::vector<LidarPoint> out;
    std::vector<double> t;
    for (int r = 0; r < repetitions; ++r) {
      const auto t0 = Clock::now();
      voxel_downsample(scan, leaf, out);
      t.push_back(ms_since(t0));
    }
    std::printf("voxel_downsample 24 000 points, leaf %.1f m: %.3f ms -> %zu points\n", leaf, median(t),
                out.size());
#ifdef THERMOLIO_BENCH_HAVE_PCL
    std::size_t pcl_points = 0;
    const double pcl_ms = bench::pcl_voxel_grid_ms(scan, leaf, repetitions, pcl_points);
    std::printf("pcl::VoxelGrid   24 000 points, leaf %.1f m: %.3f ms -> %zu points (centroids, conversions included)\n",
                leaf, pcl_ms, pcl_points);
    const double uniform_ms = bench::pcl_uniform_sampling_ms(scan, leaf, repetitions, pcl_points);
    std::printf("pcl::UniformSampling 24 000 points, leaf %.1f m: %.3f ms -> %zu points (conversions included)\n",
                leaf, uniform_ms, pcl_points);
#endif
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  bench_map(100000, 16.0f, repetitions);
  bench_map(1000000, 50.0f, repetitions);
  bench_plane_fit(repetitions);
  bench_downsample(repetitions);
  return 0;
}
