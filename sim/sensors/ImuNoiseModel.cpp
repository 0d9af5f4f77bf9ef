#include "sim/sensors/ImuNoiseModel.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/util/Angles.hpp"

namespace thermolio::sim {
namespace {

using util::kRadPerDeg;
constexpr double kMicroG_m_s2 = 1e-6 * kStandardGravity_m_s2;
constexpr double kMilliG_m_s2 = 1e-3 * kStandardGravity_m_s2;

void require_finite(const Eigen::Vector3d& value, const char* name) {
  if (!value.allFinite()) {
    throw std::invalid_argument(std::string("ImuNoiseModel::sample: ") + name + " is not finite: [" +
                                std::to_string(value.x()) + ", " + std::to_string(value.y()) + ", " +
                                std::to_string(value.z()) + "]");
  }
}

}  // namespace

ImuNoiseModel::ImuNoiseModel(const ImuNoiseModelConfig& config) : config_(config), gaussian_(config.seed) {
  config::validate_keys(config_, "ImuNoiseModelConfig");
  gyro_bias_rad_s_ = config_.gyro_turn_on_bias_sigma_deg_s * kRadPerDeg * gaussian_vector();
  accel_bias_m_s2_ = config_.accel_turn_on_bias_sigma_mg * kMilliG_m_s2 * gaussian_vector();
}

Eigen::Vector3d ImuNoiseModel::gaussian_vector() {
  // Drawn one by one, in x, y, z order: Eigen's evaluation order for a NullaryExpr is not promised.
  const double x = gaussian_.next();
  const double y = gaussian_.next();
  const double z = gaussian_.next();
  return {x, y, z};
}

ImuMeasurement ImuNoiseModel::sample(const Eigen::Vector3d& true_angular_velocity_rad_s,
                                     const Eigen::Vector3d& true_specific_force_m_s2, double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    throw std::invalid_argument("ImuNoiseModel::sample: dt_s must be positive and finite, got " +
                                std::to_string(dt_s));
  }
  require_finite(true_angular_velocity_rad_s, "true_angular_velocity_rad_s");
  require_finite(true_specific_force_m_s2, "true_specific_force_m_s2");

  const double sqrt_dt = std::sqrt(dt_s);
  gyro_bias_rad_s_ += config_.gyro_bias_random_walk_rad_s2_per_sqrt_hz * sqrt_dt * gaussian_vector();
  accel_bias_m_s2_ += config_.accel_bias_random_walk_m_s3_per_sqrt_hz * sqrt_dt * gaussian_vector();

  // White noise of density D averaged over a step dt has sigma = D / sqrt(dt) (Kalibr's discretisation).
  const double gyro_white_sigma_rad_s = config_.gyro_noise_density_deg_s_per_sqrt_hz * kRadPerDeg / sqrt_dt;
  const double accel_white_sigma_m_s2 = config_.accel_noise_density_ug_per_sqrt_hz * kMicroG_m_s2 / sqrt_dt;

  ImuMeasurement measurement;
  measurement.angular_velocity_rad_s =
      true_angular_velocity_rad_s + gyro_bias_rad_s_ + gyro_white_sigma_rad_s * gaussian_vector();
  const Eigen::Vector3d accel_m_s2 =
      true_specific_force_m_s2 + accel_bias_m_s2_ + accel_white_sigma_m_s2 * gaussian_vector();
  measurement.acceleration_g = accel_m_s2 / kStandardGravity_m_s2;
  return measurement;
}

ImuMeasurement ImuNoiseModel::sample(const Eigen::Vector3d& true_angular_velocity_rad_s,
                                     const Eigen::Vector3d& true_specific_force_m_s2) {
  return sample(true_angular_velocity_rad_s, true_specific_force_m_s2, 1.0 / config_.sample_rate_hz);
}

}  // namespace thermolio::sim
