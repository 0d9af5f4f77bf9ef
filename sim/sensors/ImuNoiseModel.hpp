#pragma once
// What a consumer MEMS IMU reports for a known true motion: truth + bias + white noise, with biases that
// drift as random walks (the two terms an Allan-deviation plot of such a part shows, and the two a LIO filter
// models). Output in the units a Livox LiDAR's built-in IMU sends: angular velocity in rad/s, specific force
// in g (1 g = 9.80665 m/s^2).
//
// Discrete model for a step of dt seconds (continuous densities sigma as in Kalibr's IMU noise model):
//   b_{k+1} = b_k + sigma_bias_walk * sqrt(dt) * N(0, 1)
//   y_k     = truth_k + b_k + sigma_white / sqrt(dt) * N(0, 1)
// so the white part has standard deviation density * sqrt(rate) at the nominal rate, and the bias variance
// grows by sigma_bias_walk^2 per second.
#include <Eigen/Core>
#include <cstdint>

#include "common/config/Key.hpp"
#include "sim/sensors/SeededGaussian.hpp"

namespace thermolio::sim {

inline constexpr double kStandardGravity_m_s2 = 9.80665;

// Defaults: a BMI088-class part, the IMU inside the Livox Avia. Noise densities from the BMI088 datasheet;
// the datasheet gives no bias stability, so the walks are typical of consumer MEMS parts of that class.
struct ImuNoiseModelConfig {
  // The Avia streams its IMU at 200 Hz.
  double sample_rate_hz = config::key(&sample_rate_hz, "sample_rate_hz", 200.0, config::positive,
                                      "Nominal rate of the IMU samples, Hz (the Avia's: 200)");
  // BMI088 gyro: 0.014 deg/s/sqrt(Hz), i.e. 0.198 deg/s (3.5e-3 rad/s) per sample at 200 Hz.
  double gyro_noise_density_deg_s_per_sqrt_hz =
      config::key(&gyro_noise_density_deg_s_per_sqrt_hz, "gyro_noise_density_deg_s_per_sqrt_hz", 0.014,
                  config::non_negative, "Gyro white noise density, deg/s/sqrt(Hz) (BMI088: 0.014)");
  // BMI088 accelerometer (+-3 g range): 175 ug/sqrt(Hz), i.e. 2.5 mg per sample at 200 Hz.
  double accel_noise_density_ug_per_sqrt_hz =
      config::key(&accel_noise_density_ug_per_sqrt_hz, "accel_noise_density_ug_per_sqrt_hz", 175.0,
                  config::non_negative, "Accelerometer white noise density, micro-g/sqrt(Hz) (BMI088: 175)");
  // Gyro bias walk: 2e-5 rad/s^2/sqrt(Hz) drifts 1.2e-3 rad/s (0.07 deg/s) 1-sigma in an hour, the bias
  // instability a few deg/h parts show on an Allan plot.
  double gyro_bias_random_walk_rad_s2_per_sqrt_hz =
      config::key(&gyro_bias_random_walk_rad_s2_per_sqrt_hz, "gyro_bias_random_walk_rad_s2_per_sqrt_hz",
                  2.0e-5, config::non_negative, "Gyro bias random walk, rad/s^2/sqrt(Hz)");
  // Accel bias walk: 3e-4 m/s^3/sqrt(Hz) drifts 0.018 m/s^2 (1.8 mg) 1-sigma in an hour.
  double accel_bias_random_walk_m_s3_per_sqrt_hz =
      config::key(&accel_bias_random_walk_m_s3_per_sqrt_hz, "accel_bias_random_walk_m_s3_per_sqrt_hz", 3.0e-4,
                  config::non_negative, "Accelerometer bias random walk, m/s^3/sqrt(Hz)");
  // Turn-on bias, drawn once per model (per power-up), 1-sigma per axis. The BMI088 datasheet's worst cases
  // are +-1 deg/s and +-20 mg after soldering; a typical unit is well inside, hence a third of those.
  double gyro_turn_on_bias_sigma_deg_s =
      config::key(&gyro_turn_on_bias_sigma_deg_s, "gyro_turn_on_bias_sigma_deg_s", 0.3, config::non_negative,
                  "Gyro bias drawn at power-up, 1-sigma per axis, deg/s");
  double accel_turn_on_bias_sigma_mg =
      config::key(&accel_turn_on_bias_sigma_mg, "accel_turn_on_bias_sigma_mg", 7.0, config::non_negative,
                  "Accelerometer bias drawn at power-up, 1-sigma per axis, milli-g");
  // Same seed, same inputs: the same measurements, on any platform (see SeededGaussian).
  std::uint64_t seed =
      config::key(&seed, "seed", std::uint64_t{1}, "Seed of the noise and the turn-on biases");
};

struct ImuMeasurement {
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_g = Eigen::Vector3d::Zero();  // specific force, as Livox sends it
};

class ImuNoiseModel {
 public:
  // Throws config::KeyRefused (an std::invalid_argument) naming the field its key's check refuses.
  explicit ImuNoiseModel(const ImuNoiseModelConfig& config = {});

  const ImuNoiseModelConfig& config() const { return config_; }

  // One measurement dt_s after the previous one: advances the biases by dt_s, then adds them and white noise
  // to the truth. Throws std::invalid_argument when dt_s is not positive and finite or an input is not
  // finite.
  ImuMeasurement sample(const Eigen::Vector3d& true_angular_velocity_rad_s,
                        const Eigen::Vector3d& true_specific_force_m_s2, double dt_s);
  // At the nominal rate: dt = 1 / sample_rate_hz.
  ImuMeasurement sample(const Eigen::Vector3d& true_angular_velocity_rad_s,
                        const Eigen::Vector3d& true_specific_force_m_s2);

  // The biases the next sample starts from (ground truth for estimator tests).
  const Eigen::Vector3d& gyro_bias_rad_s() const { return gyro_bias_rad_s_; }
  const Eigen::Vector3d& accel_bias_m_s2() const { return accel_bias_m_s2_; }

 private:
  Eigen::Vector3d gaussian_vector();

  ImuNoiseModelConfig config_;
  SeededGaussian gaussian_;
  Eigen::Vector3d gyro_bias_rad_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_m_s2_ = Eigen::Vector3d::Zero();
};

}  // namespace thermolio::sim
