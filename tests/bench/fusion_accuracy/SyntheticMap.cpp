#include "tests/bench/fusion_accuracy/SyntheticMap.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "clients/analyze/trajectory/Association.hpp"
#include "clients/analyze/trajectory/TumTrajectory.hpp"
#include "common/camera/PinholeCamera.hpp"
#include "common/util/TumFormat.hpp"
#include "tests/bench/fusion_accuracy/TruthWorld.hpp"

namespace thermolio::bench {
namespace {

struct Accumulator {
  Eigen::Vector3d sum_p = Eigen::Vector3d::Zero();
  double sum_t = 0, sum_t2 = 0;
  float min_t = INFINITY, max_t = -INFINITY;
  uint32_t n = 0;
  int64_t first_ns = INT64_MAX, last_ns = INT64_MIN;

  void add(const Eigen::Vector3d& p, double t, int64_t stamp_ns) {
    sum_p += p;
    sum_t += t;
    sum_t2 += t * t;
    min_t = std::min(min_t, float(t));
    max_t = std::max(max_t, float(t));
    ++n;
    first_ns = std::min(first_ns, stamp_ns);
    last_ns = std::max(last_ns, stamp_ns);
  }
};

template <typename T>
void put(std::ofstream& out, T value) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  out.write(b, sizeof(T));
}

}  // namespace

void write_synthetic_map(const std::string& truth_dir, const std::string& map_path,
                         const std::string& estimate_path, const SyntheticMapConfig& c) {
  const TruthWorld tw = load_truth_world(truth_dir);
  const sim::SimulatedWorld& world = *tw.world;
  const analyze::Trajectory truth = analyze::read_tum_trajectory(truth_dir + "/trajectory.tum");
  // The made-up LIO world: the scene turned 30 deg about z and moved.
  Eigen::Isometry3d G = Eigen::Isometry3d::Identity();
  G.linear() = Eigen::AngleAxisd(30.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  G.translation() = Eigen::Vector3d(1.0, -2.0, 0.3);

  {
    std::ofstream out(estimate_path);
    if (!out) throw std::runtime_error(estimate_path + ": cannot write");
    for (std::size_t i = 0; i < truth.size(); i += 4) {
      const Eigen::Isometry3d T = G * truth[i].pose();
      const Eigen::Quaterniond q(T.rotation());
      out << util::format_tum_line(truth[i].stamp_ns, T.translation().x(), T.translation().y(), T.translation().z(),
                                   q.x(), q.y(), q.z(), q.w())
          << "\n";
    }
  }

  std::vector<int32_t> occluders;
  for (std::size_t s = 0; s < world.scene().surface_count(); ++s)
    if (world.scene().surface(s).name.find("pillar") != std::string::npos) occluders.push_back(int32_t(s));
  auto is_occluder = [&](int32_t id) { return std::find(occluders.begin(), occluders.end(), id) != occluders.end(); };

  const camera::PinholeCamera camera(tw.rig.camera.intrinsics);
  std::vector<Eigen::Vector3f> rays_cam;
  for (int v = 0; v < camera.height_px(); v += c.pixel_step_px)
    for (int u = 0; u < camera.width_px(); u += c.pixel_step_px)
      if (const auto r = camera.unproject({double(u), double(v)})) rays_cam.push_back(r->cast<float>());
  const Eigen::Isometry3d T_body_cam = tw.rig.T_imu_lidar * tw.rig.T_cam_lidar.inverse();

  std::mt19937 rng(c.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::unordered_map<int64_t, Accumulator> voxels;
  auto add = [&](const Eigen::Vector3f& p_scene, double t_c, int64_t stamp_ns) {
    Eigen::Vector3d p = p_scene.cast<double>();
    if (c.position_noise_m > 0) p += c.position_noise_m * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    const Eigen::Vector3d p_lio = G * p;
    const int64_t ix = int64_t(std::floor(p_lio.x() / c.voxel_size_m)) & 0x1fffff;
    const int64_t iy = int64_t(std::floor(p_lio.y() / c.voxel_size_m)) & 0x1fffff;
    const int64_t iz = int64_t(std::floor(p_lio.z() / c.voxel_size_m)) & 0x1fffff;
    voxels[(ix << 42) | (iy << 21) | iz].add(p_lio, t_c + c.noise_c * noise(rng), stamp_ns);
  };

  std::vector<Eigen::Vector3f> dirs(rays_cam.size());
  std::vector<sim::RayHit> hits(rays_cam.size());
  std::vector<sim::SurfaceSample> samples(rays_cam.size());
  const int64_t step_ns = int64_t(c.frame_step_s * 1e9);
  for (int64_t stamp = truth.front().stamp_ns; stamp <= truth.back().stamp_ns; stamp += step_ns) {
    auto it = std::lower_bound(truth.begin(), truth.end(), stamp,
                               [](const analyze::StampedPose& p, int64_t s) { return p.stamp_ns < s; });
    const Eigen::Isometry3d T_world_body =
        it == truth.begin() ? it->pose() : analyze::interpolate_pose(*(it - 1), *it, stamp);
    const Eigen::Isometry3d T_world_cam = T_world_body * T_body_cam;
    const Eigen::Matrix3f R = T_world_cam.rotation().cast<float>();
    const Eigen::Vector3f origin = T_world_cam.translation().cast<float>();
    for (std::size_t i = 0; i < rays_cam.size(); ++i) dirs[i] = R * rays_cam[i];
    world.caster().intersect(origin, dirs, hits, 60.0f);
    const auto snapshot = world.field().at(world.time_of_day_h(tw.run_time_s(stamp)));
    snapshot.sample(hits, samples);
    for (std::size_t i = 0; i < hits.size(); ++i) {
      if (!hits[i].hit()) continue;
      add(hits[i].point, samples[i].temperature_c, stamp);
      if (!c.leak_occluded || !is_occluder(hits[i].surface_id)) continue;
      // Through the occluder to what it hides.
      sim::RayHit behind = hits[i];
      for (int k = 0; k < 4 && behind.hit() && is_occluder(behind.surface_id); ++k)
        behind = world.caster().intersect(sim::Ray{behind.point + 1e-3f * dirs[i], dirs[i]}, 60.0f);
      if (behind.hit() && !is_occluder(behind.surface_id)) add(behind.point, samples[i].temperature_c, stamp);
    }
  }

  std::ofstream out(map_path, std::ios::binary);
  if (!out) throw std::runtime_error(map_path + ": cannot write");
  out << "ply\nformat binary_little_endian 1.0\ncomment synthetic thermal map from " << truth_dir << "\n"
      << "element vertex " << voxels.size() << "\n"
      << "property float x\nproperty float y\nproperty float z\nproperty float temperature\n"
      << "property float temperature_std\nproperty float temperature_min\nproperty float temperature_max\n"
      << "property uint observations\nproperty double first_time\nproperty double last_time\n"
      << "property uint session\nproperty float voxel_size\nend_header\n";
  for (const auto& [key, a] : voxels) {
    const Eigen::Vector3d p = a.sum_p / a.n;
    const double mean = a.sum_t / a.n;
    put(out, float(p.x()));
    put(out, float(p.y()));
    put(out, float(p.z()));
    put(out, float(mean));
    put(out, float(std::sqrt(std::max(0.0, a.sum_t2 / a.n - mean * mean))));
    put(out, a.min_t);
    put(out, a.max_t);
    put(out, a.n);
    put(out, double(a.first_ns) * 1e-9);
    put(out, double(a.last_ns) * 1e-9);
    put(out, uint32_t(0));
    put(out, float(c.voxel_size_m));
  }
  if (!out) throw std::runtime_error(map_path + ": write failed");
}

}  // namespace thermolio::bench
