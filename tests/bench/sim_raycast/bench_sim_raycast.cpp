// bench_sim_raycast: ray casts per second on ONE thread in the overpass scene, for the two sensor streams
// the simulator renders, against what real time needs: Avia LiDAR 240 000 rays/s, thermal camera 640 x 512
// at 50 Hz = 16.4 M rays/s. Prints each query mode (loop of rtcIntersect1, rtcIntersect16 packets,
// rtcIntersect1M stream), then rays plus the temperature of every hit (sun-shadow rays included) at 12:45
// and 22:10, and the headroom factor of the whole real-time load. Never fails on time.
//
//   build-*/bin/bench_sim_raycast [--quick] [--scene NAME_OR_PATH]
// The pose is a person on the road at y = -3 m, 8 m west of the deck, eye height 1.6 m, looking east and
// 15 deg up at the deck's side face and underside (GEOMETRY.md's "good viewing").
#include <Eigen/Geometry>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "sim/scene/RayCaster.hpp"
#include "sim/scene/SceneLoader.hpp"
#include "sim/scene/TemperatureField.hpp"
#include "sim/sensors/LivoxScanPattern.hpp"
#include "tests/bench/BenchSupport.hpp"

namespace {

using thermolio::bench::thread_cpu_s;

using namespace thermolio::sim;
using Clock = std::chrono::steady_clock;

constexpr double kLidarRaysPerS = 240'000.0;
constexpr int kWidth = 640, kHeight = 512;
constexpr double kFrameRateHz = 50.0;
constexpr double kThermalRaysPerS = kWidth * kHeight * kFrameRateHz;
constexpr float kMaxRangeM = 200.0f;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Rays per second of this thread's CPU time (what one core does when it is ours; the machine is shared, so
// wall time mostly measures the neighbours): the best run and the median.
struct Rate {
  double best = 0.0, median = 0.0;
};

template <typename F>
Rate measure(std::size_t rays, int runs, F&& f) {
  std::vector<double> rates;
  for (int i = 0; i < runs; ++i) {
    const double t0 = thread_cpu_s();
    f();
    rates.push_back(static_cast<double>(rays) / (thread_cpu_s() - t0));
  }
  std::sort(rates.begin(), rates.end());
  return {rates.back(), rates[rates.size() / 2]};
}

Eigen::Matrix3f viewer_rotation() {
  // Body frame x forward, y left, z up; pitched up 15 deg (a negative rotation about y lifts x).
  return Eigen::AngleAxisf(static_cast<float>(-15.0 * std::numbers::pi / 180.0), Eigen::Vector3f::UnitY())
      .toRotationMatrix();
}

std::vector<Eigen::Vector3f> camera_directions() {
  const double fx = 0.5 * kWidth / std::tan(0.5 * 88.5 * std::numbers::pi / 180.0);
  const double fy = 0.5 * kHeight / std::tan(0.5 * 73.2 * std::numbers::pi / 180.0);
  const Eigen::Matrix3f r = viewer_rotation();
  std::vector<Eigen::Vector3f> dirs;
  dirs.reserve(kWidth * kHeight);
  for (int v = 0; v < kHeight; ++v)
    for (int u = 0; u < kWidth; ++u) {
      // Optical frame (x right, y down, z forward) -> body (forward, left, up).
      const float xc = static_cast<float>((u + 0.5 - 0.5 * kWidth) / fx);
      const float yc = static_cast<float>((v + 0.5 - 0.5 * kHeight) / fy);
      dirs.push_back((r * Eigen::Vector3f(1.0f, -xc, -yc)).normalized());
    }
  return dirs;
}

// The same rays reordered into 4 x 4 pixel tiles, so each 16-ray packet is a square (more coherent than a
// 16 x 1 strip of a row).
std::vector<Eigen::Vector3f> tiled(const std::vector<Eigen::Vector3f>& rows) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(rows.size());
  for (int ty = 0; ty < kHeight; ty += 4)
    for (int tx = 0; tx < kWidth; tx += 4)
      for (int y = ty; y < ty + 4; ++y)
        for (int x = tx; x < tx + 4; ++x) out.push_back(rows[static_cast<std::size_t>(y * kWidth + x)]);
  return out;
}

std::vector<Eigen::Vector3f> lidar_directions(std::size_t n) {
  const LivoxScanPattern pattern(avia_scan_pattern_config());
  const Eigen::Matrix3f r = viewer_rotation();
  std::vector<Eigen::Vector3f> dirs(n);
  for (std::size_t i = 0; i < n; ++i) dirs[i] = r * pattern.ray_direction(i).cast<float>();
  return dirs;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string scene_name = "overpass";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) {
      quick = true;
    } else if (!std::strcmp(argv[i], "--scene") && i + 1 < argc) {
      scene_name = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--quick] [--scene NAME_OR_PATH]\n", argv[0]);
      return 2;
    }
  }
  const int runs = quick ? 3 : 7;
  try {
    const auto t_load = Clock::now();
    const Scene scene = Scene::load(resolve_scene_path(scene_name));
    const double load_s = seconds_since(t_load);
    const Eigen::Vector3f origin(-8.0f, -3.0f, 1.6f);
    const std::vector<Eigen::Vector3f> cam_rows = camera_directions();
    const std::vector<Eigen::Vector3f> cam = tiled(cam_rows);
    const std::vector<Eigen::Vector3f> lidar = lidar_directions(quick ? 48'000 : 240'000);
    std::vector<RayHit> hits(std::max(cam.size(), lidar.size()));
    std::vector<SurfaceSample> samples(cam.size());

    std::printf("scene %s: %zu surfaces, %zu triangles, loaded in %.1f ms; one thread, rays per CPU second, best (median) of %d\n\n",
                scene.name().c_str(), scene.surface_count(), scene.triangle_count(), 1e3 * load_s, runs);
    std::printf("%-52s %14s %14s %9s\n", "case", "rays/s best", "median", "hit %");

    struct ModeName {
      RayQueryMode mode;
      const char* name;
    };
    const ModeName modes[] = {{RayQueryMode::kSingle, "rtcIntersect1 loop"},
                              {RayQueryMode::kPacket16, "rtcIntersect16 packets"},
                              {RayQueryMode::kStream, "rtcIntersect1M stream"}};
    Rate thermal_best{}, lidar_best{};
    {
      const RayCaster caster(scene);
      std::span<RayHit> cam_hits(hits.data(), cam.size());
      const Rate r = measure(cam.size(), runs, [&] { caster.intersect(origin, cam_rows, cam_hits, kMaxRangeM); });
      std::printf("%-52s %14.0f %14.0f\n", "thermal 640x512, packets of 16 x 1 pixel rows", r.best, r.median);
    }
    for (const ModeName& m : modes) {
      RayCasterConfig config;
      config.query_mode = m.mode;
      const RayCaster caster(scene, config);
      std::span<RayHit> cam_hits(hits.data(), cam.size());
      const Rate rc = measure(cam.size(), runs, [&] { caster.intersect(origin, cam, cam_hits, kMaxRangeM); });
      const double cam_hit = 100.0 * std::count_if(cam_hits.begin(), cam_hits.end(), [](auto& h) { return h.hit(); }) /
                             static_cast<double>(cam.size());
      std::printf("%-52s %14.0f %14.0f %9.1f\n", (std::string("thermal 640x512 in 4x4 tiles, ") + m.name).c_str(), rc.best,
                  rc.median, cam_hit);
      std::span<RayHit> lidar_hits(hits.data(), lidar.size());
      const Rate rl = measure(lidar.size(), runs, [&] { caster.intersect(origin, lidar, lidar_hits, kMaxRangeM); });
      const double lidar_hit =
          100.0 * std::count_if(lidar_hits.begin(), lidar_hits.end(), [](auto& h) { return h.hit(); }) /
          static_cast<double>(lidar.size());
      std::printf("%-52s %14.0f %14.0f %9.1f\n", (std::string("Avia LiDAR, ") + m.name).c_str(), rl.best, rl.median,
                  lidar_hit);
      if (rc.median > thermal_best.median) thermal_best = rc;
      if (rl.median > lidar_best.median) lidar_best = rl;
    }

    // Rays and the temperature of every hit, default caster (packets), one snapshot per frame.
    const RayCaster caster(scene);
    const TemperatureField field(scene, caster);
    Rate with_temperature[2];
    const double hours[2] = {12.75, 22.0 + 10.0 / 60.0};
    for (int k = 0; k < 2; ++k) {
      std::span<RayHit> cam_hits(hits.data(), cam.size());
      with_temperature[k] = measure(cam.size(), runs, [&] {
        const TemperatureField::Snapshot now = field.at(hours[k]);
        caster.intersect(origin, cam, cam_hits, kMaxRangeM);
        now.sample(cam_hits, samples);
      });
      const double lit = 100.0 * std::count_if(samples.begin(), samples.end(), [](auto& s) { return s.sun_fraction > 0; }) /
                         static_cast<double>(samples.size());
      char label[80];
      std::snprintf(label, sizeof label, "thermal rays + temperature at %05.2f h", hours[k]);
      std::printf("%-52s %14.0f %14.0f %8.1f%% sunlit\n", label, with_temperature[k].best, with_temperature[k].median,
                  lit);
    }

    // The same, rendered in chunks of 1024 rays: hits stay in L1 between casting and sampling.
    Rate chunked;
    {
      constexpr std::size_t kChunk = 1024;
      std::vector<RayHit> chunk_hits(kChunk);
      chunked = measure(cam.size(), runs, [&] {
        const TemperatureField::Snapshot now = field.at(hours[0]);
        for (std::size_t begin = 0; begin < cam.size(); begin += kChunk) {
          const std::size_t n = std::min(kChunk, cam.size() - begin);
          std::span<RayHit> h(chunk_hits.data(), n);
          caster.intersect(origin, std::span<const Eigen::Vector3f>(cam.data() + begin, n), h, kMaxRangeM);
          now.sample(h, std::span<SurfaceSample>(samples.data() + begin, n));
        }
      });
      std::printf("%-52s %14.0f %14.0f\n", "  same at 12.75 h in chunks of 1024 rays", chunked.best, chunked.median);
    }

    // One core, real time: the fraction of each second spent on LiDAR rays plus thermal rays with temperatures
    // (the sunny case, the dearer one); headroom = 1 / that fraction.
    const double sunny = std::max(with_temperature[0].median, chunked.median);
    const double busy = kLidarRaysPerS / lidar_best.median + kThermalRaysPerS / sunny;
    std::printf("\nneeded: LiDAR %.0f rays/s (headroom %.1fx), thermal %.0f rays/s (headroom %.2fx with temperature at "
                "12:45, %.2fx rays only)\n",
                kLidarRaysPerS, lidar_best.median / kLidarRaysPerS, kThermalRaysPerS, sunny / kThermalRaysPerS,
                thermal_best.median / kThermalRaysPerS);
    std::printf("both streams on one core: %.2f s of work per second -> headroom %.2fx (medians)\n", busy, 1.0 / busy);
    std::printf("thermal frame rate one core sustains with temperatures: %.1f Hz at 640x512, %.1f Hz at 320x256\n",
                sunny / (kWidth * kHeight), sunny / (kWidth * kHeight / 4));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sim_raycast: %s\n", e.what());
    return 1;
  }
  return 0;
}
