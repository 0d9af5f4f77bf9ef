// Points per second of FrameFusion::fuse() on one thread: a 640x512 frame of a wall 6-12 m away with a
// pillar in front (so the z-buffer occludes), normals given, 100 % and 25 % of the points painted. Also the
// time of estimate_normals() per point cloud (once per scan, not per frame) and of the radiometric inverse
// alone, to show where the time goes.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "common/camera/PinholeCamera.hpp"
#include "common/fusion/FrameFusion.hpp"
#include "common/fusion/SurfaceNormals.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "tests/bench/BenchSupport.hpp"

using namespace thermolio;

namespace {

using thermolio::bench::load_average;
using thermolio::bench::thread_cpu_s;

// Points on a wall (x = 9 + small relief) and a pillar (x in [4, 4.4]) in front of a camera at the origin
// looking along +x, spread over the camera's view plus a margin (what a LiDAR scan beyond the camera's
// field of view looks like: ~25 % of the points fall outside the image).
std::vector<Eigen::Vector3f> make_points(std::size_t count, const camera::PinholeCamera& cam,
                                         std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-100.0, cam.width_px() + 100.0),
      v(-100.0, cam.height_px() + 100.0);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Eigen::Vector3f> points;
  points.reserve(count);
  // Camera frame (z forward) -> world (x forward, y left, z up).
  while (points.size() < count) {
    const auto ray = cam.unproject(Eigen::Vector2d(u(rng), v(rng)));
    if (!ray) continue;
    const Eigen::Vector3d d(ray->z(), -ray->x(), -ray->y());
    double t = (9.0 + 0.2 * std::sin(d.y() * 20.0)) / d.x();
    if (std::abs(d.y() / d.x()) < 0.3 / 4.0) t = 4.0 / d.x();  // pillar
    points.push_back((t * d + noise(rng) * d).cast<float>());
  }
  return points;
}

struct Figures {
  double points_per_cpu_s, points_per_s, observed_fraction;
};

Figures run(const fusion::FrameFusion& fusion, const fusion::ThermalImageView& frame,
            const Eigen::Isometry3d& T, const std::vector<Eigen::Vector3f>& points,
            const std::vector<Eigen::Vector3f>& normals, const std::vector<uint8_t>& paint, double seconds) {
  std::vector<fusion::Observation> out;
  out.reserve(points.size());
  std::size_t frames = 0, observed = 0;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_s();
  double elapsed = 0;
  while (elapsed < seconds) {
    out.clear();
    const auto stats = fusion.fuse(frame, T, 0.2, points, normals, paint, out);
    observed += stats.observed;
    ++frames;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  const double cpu = thread_cpu_s() - cpu_start;
  const double total = static_cast<double>(frames * points.size());
  return {total / cpu, total / elapsed, static_cast<double>(observed) / total};
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 2.0;
  const camera::PinholeCamera cam(
      camera::intrinsics_from_field_of_view(640, 512, 32.0, 26.0, {-0.1, 0.02, 0.0005, -0.0003, 0.0}));
  radiometry::RadiometricParameters rp;
  rp.gain_k = 250.0;
  rp.offset_b = 2000.0;
  const radiometry::RadiometricModel model(rp);
  // Body = world at the origin; camera optical frame from body (x fwd, y left, z up).
  Eigen::Isometry3d T_cam_body = Eigen::Isometry3d::Identity();
  T_cam_body.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  const Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  const fusion::FrameFusion fusion(cam, model, T_cam_body, fusion::FusionConfig{});

  std::mt19937_64 rng(9);
  std::vector<uint16_t> dn(640 * 512);
  std::uniform_int_distribution<int> noise(-30, 30);
  for (std::size_t i = 0; i < dn.size(); ++i) {
    dn[i] = static_cast<uint16_t>(
        model.dn_from_scene(10.0 + 20.0 * static_cast<double>(i % 640) / 640.0, 0.95, 20.0) + noise(rng));
  }
  const fusion::ThermalImageView frame{640, 512, dn.data(), 0};

  std::printf(
      "bench_fusion: FrameFusion::fuse(), 640 x 512 frame, distortion on, normals given, one thread, "
      "%.1f s per case\n",
      seconds);
  std::printf("  %8s %8s %14s %14s %10s %10s %14s\n", "points", "painted", "points/cpu-s", "points/s",
              "ns/point", "observed", "normals ns/pt");
  for (const std::size_t count : {std::size_t{20000}, std::size_t{50000}, std::size_t{100000}}) {
    const auto points = make_points(count, cam, rng);
    std::vector<Eigen::Vector3f> normals;
    const double n0 = thread_cpu_s();
    for (int k = 0; k < 5; ++k) fusion::estimate_normals(points, 0.25, Eigen::Vector3f::Zero(), normals);
    const double normals_ns = (thread_cpu_s() - n0) / 5.0 / static_cast<double>(count) * 1e9;
    for (const double painted : {1.0, 0.25}) {
      std::vector<uint8_t> paint(count, 0);
      for (std::size_t i = 0; i < count; ++i) paint[i] = (static_cast<double>(i % 100) < painted * 100.0);
      const Figures f = run(fusion, frame, T_world_body, points, normals, paint, seconds);
      std::printf("  %8zu %7.0f%% %14.3g %14.3g %10.1f %9.0f%% %14.1f\n", count, painted * 100.0,
                  f.points_per_cpu_s, f.points_per_s, 1e9 / f.points_per_cpu_s, 100.0 * f.observed_fraction,
                  normals_ns);
    }
  }
  // The radiometric inverse alone (one per observed point).
  const double c0 = thread_cpu_s();
  double sum = 0;
  constexpr int kInverses = 2'000'000;
  for (int i = 0; i < kInverses; ++i)
    sum += model.object_temperature_from_dn(9000.0 + (i % 5000), 0.95, 20.0);
  std::printf("  object_temperature_from_dn alone: %.1f ns\n", (thread_cpu_s() - c0) / kInverses * 1e9);
  std::printf(
      "  points/cpu-s from this thread's CPU time; points/s wall clock (load average %s); target >= 2e6\n"
      "  (checksum %g)\n",
      load_average().c_str(), sum);
  return 0;
}
