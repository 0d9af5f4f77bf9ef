// The live detection's cost per map update (issue 13 §8: a 1.5 M-voxel map re-examined incrementally in
// <= 50 ms an update) beside a full examination of the same map, on a synthetic walk: a corridor 2 m wide
// with 3 m walls and a floor, 2 cm voxels (~20 000 a metre), cold and warm defects every few metres. The
// walker advances `step_m` per update; an update reveals the corridor that far ahead and observes again the
// `view_m` behind the front (every voxel there changes: one more observation moves its mean position,
// temperature and scatter), as the fusion does frame after frame. The map is first grown to each size in one
// examination (a full one: timed), then `updates` updates are timed there; at the end a fresh detector
// examines the whole final map once more.
//
// Usage: bench_anomaly_incremental [--sizes 500000,1000000,1600000] [--updates 20] [--step-m 0.1]
//                                  [--view-m 1.0]
// Prints per size: voxels, changed voxels per update, the update's median / p90 / max wall and CPU ms, and
// what it re-examined; then the full examinations' seconds.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "common/anomaly/AnomalyDetector.hpp"
#include "tests/bench/BenchSupport.hpp"

namespace {

using thermolio::anomaly::IncrementalAnomalyDetector;
using thermolio::anomaly::SurfaceVoxel;

constexpr double kVoxel = 0.02, kHeight = 3.0, kWidth = 2.0;

struct Corridor {
  // Voxels in the order the walk reveals them: per 2 cm slice along x, the left wall, the right wall, the
  // floor.
  std::vector<SurfaceVoxel> voxels;
  std::vector<std::uint32_t> slice_start;  // first voxel of each slice
  std::mt19937 rng{5};
  std::normal_distribution<float> noise{0.0f, 0.05f}, depth{0.0f, 0.004f};

  static double defect(double x, double y_or_z, int wall) {
    // A defect every 3.7 m, alternately cold and warm, of 0.3-0.5 m radius, at mid-height or mid-floor.
    const double period = 3.7;
    const double k = std::floor(x / period);
    const double cx = (k + 0.5) * period, cy = wall == 2 ? 1.0 : 1.4;
    const double r = 0.3 + 0.2 * std::fmod(k * 0.37 + wall * 0.21, 1.0);
    const double d = std::hypot(x - cx, y_or_z - cy);
    const double t = std::clamp((r + 0.075 - d) / 0.15, 0.0, 1.0);
    const double sign = (static_cast<long>(k) + wall) % 2 == 0 ? -1.0 : 1.0;
    return sign * 1.2 * t * t * (3 - 2 * t);
  }
  float temperature(const Eigen::Vector3f& p) const {
    if (p.z() < 0.01f && p.y() > 0.01f && p.y() < kWidth - 0.01)
      return 16.0f + float(defect(p.x(), p.y(), 2));
    return 20.0f + float(defect(p.x(), p.z(), p.y() < 1.0f ? 0 : 1));
  }
  void reveal_to(double x_end) {
    for (double x = slice_start.size() * kVoxel + 0.01; x < x_end; x += kVoxel) {
      slice_start.push_back(static_cast<std::uint32_t>(voxels.size()));
      for (int wall = 0; wall < 2; ++wall)
        for (double z = 0.01; z < kHeight; z += kVoxel) {
          const Eigen::Vector3f p(float(x), float(wall == 0 ? 0.0 : kWidth) + depth(rng), float(z));
          voxels.push_back({p, temperature(p) + noise(rng), 0.04f, 2});
        }
      for (double y = 0.03; y < kWidth - 0.02; y += kVoxel) {
        const Eigen::Vector3f p(float(x), float(y), depth(rng));
        voxels.push_back({p, temperature(p) + noise(rng), 0.04f, 2});
      }
    }
  }
  // One more observation of every voxel in [x0, x1).
  std::vector<std::uint32_t> observe(double x0, double x1) {
    std::vector<std::uint32_t> changed;
    const auto s0 = static_cast<std::size_t>(std::max(0.0, x0 / kVoxel));
    const auto s1 = std::min(slice_start.size(), static_cast<std::size_t>(x1 / kVoxel));
    for (std::size_t s = s0; s < s1; ++s) {
      const std::uint32_t end =
          s + 1 < slice_start.size() ? slice_start[s + 1] : static_cast<std::uint32_t>(voxels.size());
      for (std::uint32_t i = slice_start[s]; i < end; ++i) {
        SurfaceVoxel& v = voxels[i];
        const float n = static_cast<float>(v.observations);
        v.temperature_c = (v.temperature_c * n + temperature(v.position_m) + noise(rng)) / (n + 1);
        v.position_m.x() += 0.1f * depth(rng) / (n + 1);
        v.temperature_std_c *= 0.99f;
        ++v.observations;
        changed.push_back(i);
      }
    }
    return changed;
  }
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

std::vector<std::size_t> parse_sizes(const char* text) {
  std::vector<std::size_t> sizes;
  for (const char* p = text; *p;) {
    sizes.push_back(std::strtoull(p, const_cast<char**>(&p), 10));
    if (*p == ',') ++p;
  }
  return sizes;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes{500000, 1000000, 1600000};
  int updates = 20;
  double step_m = 0.1, view_m = 1.0;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string key = argv[a];
    if (key == "--sizes")
      sizes = parse_sizes(argv[a + 1]);
    else if (key == "--updates")
      updates = std::atoi(argv[a + 1]);
    else if (key == "--step-m")
      step_m = std::atof(argv[a + 1]);
    else if (key == "--view-m")
      view_m = std::atof(argv[a + 1]);
    else
      return std::fprintf(stderr, "unknown option %s\n", argv[a]), 2;
  }
  std::printf("load average: %s\n", thermolio::bench::load_average().c_str());
  std::printf("corridor walk: %.2f m per update, the last %.2f m observed again each update\n", step_m,
              view_m);
  std::printf("%9s %9s | %8s %8s %8s %8s | %9s %8s %9s %6s | %9s %9s\n", "voxels", "changed", "med_ms",
              "p90_ms", "max_ms", "cpu_ms", "reexamin", "bg", "reclust", "anom", "grow_s", "grow_cpu");
  Corridor corridor;
  IncrementalAnomalyDetector detector(thermolio::anomaly::AnomalyConfig{}, kVoxel);
  double front_m = 0;
  std::size_t held = 0;
  for (std::size_t target : sizes) {
    // Grow to the size in one examination.
    while (corridor.voxels.size() < target) corridor.reveal_to(front_m += 1.0);
    for (std::size_t i = held; i < corridor.voxels.size(); ++i)
      detector.set(static_cast<std::uint32_t>(i), corridor.voxels[i]);
    held = corridor.voxels.size();
    const auto g0 = std::chrono::steady_clock::now();
    const double gc0 = thermolio::bench::thread_cpu_s();
    detector.update();
    const double grow_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
    const double grow_cpu = thermolio::bench::thread_cpu_s() - gc0;
    std::vector<double> wall_ms, cpu_ms;
    std::size_t changed = 0, reexamined = 0, background = 0, reclustered = 0;
    for (int u = 0; u < updates; ++u) {
      front_m += step_m;
      corridor.reveal_to(front_m);
      std::vector<std::uint32_t> touched = corridor.observe(front_m - view_m, front_m - step_m);
      for (std::size_t i = held; i < corridor.voxels.size(); ++i)
        touched.push_back(static_cast<std::uint32_t>(i));
      held = corridor.voxels.size();
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = thermolio::bench::thread_cpu_s();
      for (std::uint32_t i : touched) detector.set(i, corridor.voxels[i]);
      const thermolio::anomaly::ExaminationWork work = detector.update();
      cpu_ms.push_back(1e3 * (thermolio::bench::thread_cpu_s() - c0));
      wall_ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      changed += work.changed_voxels, reexamined += work.reexamined_voxels,
          background += work.background_patches;
      reclustered += work.reclustered_voxels;
    }
    const double n = std::max(1, updates);
    std::printf("%9zu %9.0f | %8.1f %8.1f %8.1f %8.1f | %9.0f %8.0f %9.0f %6zu | %9.2f %9.2f\n",
                detector.voxel_count(), changed / n, percentile(wall_ms, 0.5), percentile(wall_ms, 0.9),
                percentile(wall_ms, 1.0), percentile(cpu_ms, 0.5), reexamined / n, background / n,
                reclustered / n, detector.anomalies().size(), grow_s, grow_cpu);
    std::fflush(stdout);
  }
  // The same final map examined whole by a fresh detector (what the daemon did every interval before).
  IncrementalAnomalyDetector full(thermolio::anomaly::AnomalyConfig{}, kVoxel);
  for (std::size_t i = 0; i < corridor.voxels.size(); ++i)
    full.set(static_cast<std::uint32_t>(i), corridor.voxels[i]);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thermolio::bench::thread_cpu_s();
  full.update();
  std::printf(
      "full examination of the final %zu voxels: %.2f s (CPU %.2f s), %zu anomalies (incremental: %zu)\n",
      full.voxel_count(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
      thermolio::bench::thread_cpu_s() - c0, full.anomalies().size(), detector.anomalies().size());
  return 0;
}
