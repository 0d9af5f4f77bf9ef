#include "sim/livox/AnalyticSources.hpp"

#include <stdexcept>
#include <string>

namespace thermolio::sim {

SphereSource::SphereSource(const LivoxScanPatternConfig& pattern, const SphereSourceConfig& config)
    : pattern_(pattern), config_(config) {
  config::validate_keys(config_, "SphereSourceConfig");
}

EmulatedReturn SphereSource::truth(std::uint64_t k, std::size_t r) const {
  EmulatedReturn out;
  if (config_.no_return_every_n_shots != 0 && k % config_.no_return_every_n_shots == 0) return out;
  const double range_m = config_.radius_m + static_cast<double>(r) * config_.second_return_extra_m;
  const Eigen::Vector3d p = pattern_.ray_direction(k) * range_m;
  out.hit = true;
  out.x_m = static_cast<float>(p.x());
  out.y_m = static_cast<float>(p.y());
  out.z_m = static_cast<float>(p.z());
  out.reflectivity = static_cast<std::uint8_t>((k * 7 + r) & 0xFF);
  return out;
}

void SphereSource::fill(std::uint64_t first_shot_index, std::size_t returns_per_shot,
                        std::span<EmulatedReturn> out) {
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = truth(first_shot_index + i / returns_per_shot, i % returns_per_shot);
  }
}

StationaryImuSource::StationaryImuSource(const ImuNoiseModelConfig& noise, bool noise_free)
    : model_(noise), noise_free_(noise_free) {}

livox::ImuSample StationaryImuSource::sample(double t_s) {
  const Eigen::Vector3d still = Eigen::Vector3d::Zero();
  const Eigen::Vector3d up(0.0, 0.0, kStandardGravity_m_s2);
  ImuMeasurement m;
  if (noise_free_) {
    m.acceleration_g = up / kStandardGravity_m_s2;
  } else {
    const double dt = last_t_s_ < 0 || t_s <= last_t_s_ ? 1.0 / model_.config().sample_rate_hz : t_s - last_t_s_;
    m = model_.sample(still, up, dt);
  }
  last_t_s_ = t_s;
  return {static_cast<float>(m.angular_velocity_rad_s.x()), static_cast<float>(m.angular_velocity_rad_s.y()),
          static_cast<float>(m.angular_velocity_rad_s.z()), static_cast<float>(m.acceleration_g.x()),
          static_cast<float>(m.acceleration_g.y()), static_cast<float>(m.acceleration_g.z())};
}

}  // namespace thermolio::sim
