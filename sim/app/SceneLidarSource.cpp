#include "sim/app/SceneLidarSource.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace thermolio::sim {

void counter_gaussians(std::uint64_t seed, std::uint64_t index, double& g0, double& g1) {
  const auto splitmix = [](std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
  };
  const std::uint64_t a = splitmix(seed * 0xD1B54A32D192ED03ull ^ index);
  const std::uint64_t b = splitmix(a);
  // 53-bit uniforms in (0, 1].
  const double u1 = (double(a >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = double(b >> 11) * 0x1.0p-53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  g0 = r * std::cos(2.0 * std::numbers::pi * u2);
  g1 = r * std::sin(2.0 * std::numbers::pi * u2);
}

SceneLidarSource::SceneLidarSource(const SimulatedWorld& world, const LivoxScanPatternConfig& pattern,
                                   const SceneLidarSourceConfig& config)
    : world_(world), pattern_(pattern), config_(config) {}

void SceneLidarSource::fill(std::uint64_t first_shot, std::size_t returns_per_shot, std::span<EmulatedReturn> out) {
  const std::size_t shots = returns_per_shot ? out.size() / returns_per_shot : 0;
  std::fill(out.begin(), out.end(), EmulatedReturn{});
  if (shots == 0) return;
  // The pose at the first and the last shot of the batch, interpolated per shot (a packet spans 0.4 ms
  // for the Avia, 1 ms for the Mid-70: linear in translation and slerp in rotation is exact to well under
  // a micrometre there), instead of evaluating the trajectory's splines 240 000 times a second.
  const double t0 = pattern_.time_of_point_s(first_shot);
  const double t1 = pattern_.time_of_point_s(first_shot + shots - 1);
  const Eigen::Isometry3d p0 = world_.T_world_lidar(t0);
  const Eigen::Isometry3d p1 = shots > 1 ? world_.T_world_lidar(t1) : p0;
  const Eigen::Quaterniond q0(p0.rotation()), q1(p1.rotation());
  rays_.resize(shots);
  hits_.resize(shots);
  directions_lidar_.resize(shots);
  for (std::size_t i = 0; i < shots; ++i) {
    const double f = shots > 1 ? double(i) / double(shots - 1) : 0.0;
    const Eigen::Matrix3d R = q0.slerp(f, q1).toRotationMatrix();
    const Eigen::Vector3d origin = (1.0 - f) * p0.translation() + f * p1.translation();
    const Eigen::Vector3d d_lidar = pattern_.ray_direction(first_shot + i);
    directions_lidar_[i] = d_lidar.cast<float>();
    rays_[i].origin = origin.cast<float>();
    rays_[i].direction = (R * d_lidar).cast<float>();
  }
  world_.caster().intersect(rays_, hits_, static_cast<float>(config_.max_range_m));
  for (std::size_t i = 0; i < shots; ++i) {
    const RayHit& h = hits_[i];
    if (!h.hit() || h.distance_m < config_.min_range_m) continue;
    double g0 = 0, g1 = 0;
    counter_gaussians(config_.seed, first_shot + i, g0, g1);
    const double range = double(h.distance_m) + config_.range_noise_m * g0;
    if (range < config_.min_range_m || range > config_.max_range_m) continue;
    const Eigen::Vector3f p = directions_lidar_[i] * static_cast<float>(range);
    EmulatedReturn& r = out[i * returns_per_shot];
    r.hit = true;
    r.x_m = p.x();
    r.y_m = p.y();
    r.z_m = p.z();
    const double refl = world_.scene().material_of(std::size_t(h.surface_id)).reflectivity;
    r.reflectivity = static_cast<std::uint8_t>(std::clamp(std::lround(refl * config_.reflectivity_full_scale), 0L, 255L));
  }
}

}  // namespace thermolio::sim
