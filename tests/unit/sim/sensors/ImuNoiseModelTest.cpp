// The simulated IMU against its own specification: white noise at density * sqrt(rate) (checked as the
// Allan deviation at the sample interval and one decade above, where white noise falls as 1/sqrt(tau)),
// bias walks whose variance grows linearly with time, specific force reported in g, and seeded replay.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <iostream>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "sim/sensors/ImuNoiseModel.hpp"

namespace thermolio::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

ImuNoiseModelConfig white_noise_only() {
  ImuNoiseModelConfig config;
  config.gyro_bias_random_walk_rad_s2_per_sqrt_hz = 0.0;
  config.accel_bias_random_walk_m_s3_per_sqrt_hz = 0.0;
  config.gyro_turn_on_bias_sigma_deg_s = 0.0;
  config.accel_turn_on_bias_sigma_mg = 0.0;
  return config;
}

ImuNoiseModelConfig noiseless() {
  ImuNoiseModelConfig config = white_noise_only();
  config.gyro_noise_density_deg_s_per_sqrt_hz = 0.0;
  config.accel_noise_density_ug_per_sqrt_hz = 0.0;
  return config;
}

// Overlapping Allan deviation of a rate series sampled every tau0, for clusters of m samples (IEEE 952).
double allan_deviation(const std::vector<double>& rate, std::size_t m) {
  std::vector<double> cumulative(rate.size() + 1, 0.0);
  for (std::size_t k = 0; k < rate.size(); ++k) cumulative[k + 1] = cumulative[k] + rate[k];
  double sum = 0.0;
  std::size_t terms = 0;
  for (std::size_t k = 0; k + 2 * m <= rate.size(); ++k) {
    const double first = (cumulative[k + m] - cumulative[k]) / m;
    const double second = (cumulative[k + 2 * m] - cumulative[k + m]) / m;
    sum += (second - first) * (second - first);
    ++terms;
  }
  return std::sqrt(sum / (2.0 * terms));
}

double standard_deviation(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= x.size();
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  return std::sqrt(var / (x.size() - 1));
}

TEST(ImuNoiseModel, WhiteNoiseMatchesDensityTimesSqrtRate) {
  const ImuNoiseModelConfig config = white_noise_only();
  ImuNoiseModel imu(config);
  const Eigen::Vector3d omega(0.1, -0.2, 0.3);
  const Eigen::Vector3d force(0.0, 0.0, kStandardGravity_m_s2);
  constexpr std::size_t kSamples = 200'000;  // 1000 s at 200 Hz
  std::vector<std::vector<double>> gyro(3), accel(3);
  for (std::size_t k = 0; k < kSamples; ++k) {
    const ImuMeasurement m = imu.sample(omega, force);
    for (int a = 0; a < 3; ++a) {
      gyro[a].push_back(m.angular_velocity_rad_s[a] - omega[a]);
      accel[a].push_back(m.acceleration_g[a] - force[a] / kStandardGravity_m_s2);
    }
  }
  const double sqrt_rate = std::sqrt(config.sample_rate_hz);
  const double gyro_expected_rad_s = config.gyro_noise_density_deg_s_per_sqrt_hz * kDegToRad * sqrt_rate;
  const double accel_expected_g = config.accel_noise_density_ug_per_sqrt_hz * 1e-6 * sqrt_rate;
  for (int a = 0; a < 3; ++a) {
    const double gyro_std = standard_deviation(gyro[a]);
    const double accel_std = standard_deviation(accel[a]);
    const double gyro_adev_1 = allan_deviation(gyro[a], 1);
    const double gyro_adev_10 = allan_deviation(gyro[a], 10);
    const double accel_adev_1 = allan_deviation(accel[a], 1);
    const double accel_adev_10 = allan_deviation(accel[a], 10);
    std::cout << "  axis " << a << ": gyro std/expected " << gyro_std / gyro_expected_rad_s << ", adev(tau0) "
              << gyro_adev_1 / gyro_expected_rad_s << ", adev(10 tau0)*sqrt(10) "
              << gyro_adev_10 * std::sqrt(10.0) / gyro_expected_rad_s << "; accel std/expected "
              << accel_std / accel_expected_g << ", adev(tau0) " << accel_adev_1 / accel_expected_g
              << ", adev(10 tau0)*sqrt(10) " << accel_adev_10 * std::sqrt(10.0) / accel_expected_g << "\n";
    EXPECT_NEAR(gyro_std / gyro_expected_rad_s, 1.0, 0.05);
    EXPECT_NEAR(accel_std / accel_expected_g, 1.0, 0.05);
    EXPECT_NEAR(gyro_adev_1 / gyro_expected_rad_s, 1.0, 0.05);
    EXPECT_NEAR(accel_adev_1 / accel_expected_g, 1.0, 0.05);
    // The 1/sqrt(tau) slope of white noise: adev(10 tau0) = adev(tau0) / sqrt(10).
    EXPECT_NEAR(gyro_adev_10 * std::sqrt(10.0) / gyro_expected_rad_s, 1.0, 0.05);
    EXPECT_NEAR(accel_adev_10 * std::sqrt(10.0) / accel_expected_g, 1.0, 0.05);
  }
}

TEST(ImuNoiseModel, DefaultsAreTheBmi088Densities) {
  const ImuNoiseModelConfig config;
  EXPECT_EQ(config.sample_rate_hz, 200.0);
  EXPECT_EQ(config.gyro_noise_density_deg_s_per_sqrt_hz, 0.014);
  EXPECT_EQ(config.accel_noise_density_ug_per_sqrt_hz, 175.0);
}

TEST(ImuNoiseModel, BiasRandomWalkVarianceGrowsLinearly) {
  ImuNoiseModelConfig config;
  config.gyro_turn_on_bias_sigma_deg_s = 0.0;
  config.accel_turn_on_bias_sigma_mg = 0.0;
  constexpr int kRuns = 2000;
  constexpr double kDt_s = 0.05;
  const std::vector<int> checkpoints_steps = {50, 200, 800};  // 2.5 s, 10 s, 40 s
  std::vector<double> gyro_var(checkpoints_steps.size(), 0.0), accel_var(checkpoints_steps.size(), 0.0);
  for (int run = 0; run < kRuns; ++run) {
    config.seed = 1000 + static_cast<std::uint64_t>(run);
    ImuNoiseModel imu(config);
    int step = 0;
    for (std::size_t c = 0; c < checkpoints_steps.size(); ++c) {
      for (; step < checkpoints_steps[c]; ++step)
        imu.sample(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), kDt_s);
      gyro_var[c] += imu.gyro_bias_rad_s().squaredNorm() / (3.0 * kRuns);  // zero mean: E[b^2] per axis
      accel_var[c] += imu.accel_bias_m_s2().squaredNorm() / (3.0 * kRuns);
    }
  }
  const double gyro_q = config.gyro_bias_random_walk_rad_s2_per_sqrt_hz;
  const double accel_q = config.accel_bias_random_walk_m_s3_per_sqrt_hz;
  for (std::size_t c = 0; c < checkpoints_steps.size(); ++c) {
    const double t_s = checkpoints_steps[c] * kDt_s;
    const double gyro_ratio = gyro_var[c] / (gyro_q * gyro_q * t_s);
    const double accel_ratio = accel_var[c] / (accel_q * accel_q * t_s);
    std::cout << "  t = " << t_s << " s: bias variance / (q^2 t): gyro " << gyro_ratio << ", accel "
              << accel_ratio << "\n";
    // 6000 axis-runs: the variance estimate has a relative sd of sqrt(2/6000) = 1.8 %.
    EXPECT_NEAR(gyro_ratio, 1.0, 0.08);
    EXPECT_NEAR(accel_ratio, 1.0, 0.08);
  }
}

TEST(ImuNoiseModel, ReportsSpecificForceInG) {
  ImuNoiseModel imu(noiseless());
  const Eigen::Vector3d omega(0.5, -1.25, 2.0);
  const ImuMeasurement level = imu.sample(omega, Eigen::Vector3d(0.0, 0.0, kStandardGravity_m_s2));
  EXPECT_EQ(level.angular_velocity_rad_s, omega);
  EXPECT_DOUBLE_EQ(level.acceleration_g.z(), 1.0);
  EXPECT_EQ(level.acceleration_g.x(), 0.0);
  const ImuMeasurement braking = imu.sample(omega, Eigen::Vector3d(-4.903325, 19.6133, 0.0));
  EXPECT_DOUBLE_EQ(braking.acceleration_g.x(), -0.5);
  EXPECT_DOUBLE_EQ(braking.acceleration_g.y(), 2.0);
}

TEST(ImuNoiseModel, TurnOnBiasIsDrawnPerSeedAndAdded) {
  ImuNoiseModelConfig config = white_noise_only();
  config.gyro_noise_density_deg_s_per_sqrt_hz = 0.0;
  config.accel_noise_density_ug_per_sqrt_hz = 0.0;
  config.gyro_turn_on_bias_sigma_deg_s = 0.3;
  config.accel_turn_on_bias_sigma_mg = 7.0;
  ImuNoiseModel imu(config);
  const Eigen::Vector3d bias = imu.gyro_bias_rad_s();
  EXPECT_GT(bias.norm(), 0.0);
  EXPECT_LT(bias.cwiseAbs().maxCoeff(), 6.0 * 0.3 * kDegToRad);
  const ImuMeasurement m = imu.sample(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_EQ(m.angular_velocity_rad_s, bias);
  config.seed = 2;
  EXPECT_NE(ImuNoiseModel(config).gyro_bias_rad_s(), bias);
}

TEST(ImuNoiseModel, SameSeedSameMeasurements) {
  ImuNoiseModel a{ImuNoiseModelConfig{}};
  ImuNoiseModel b{ImuNoiseModelConfig{}};
  ImuNoiseModelConfig other_config;
  other_config.seed = 7;
  ImuNoiseModel other(other_config);
  const Eigen::Vector3d omega(0.0, 0.0, 1.0);
  const Eigen::Vector3d force(0.0, 0.0, kStandardGravity_m_s2);
  bool differs = false;
  for (int k = 0; k < 1000; ++k) {
    const ImuMeasurement ma = a.sample(omega, force);
    const ImuMeasurement mb = b.sample(omega, force);
    ASSERT_EQ(ma.angular_velocity_rad_s, mb.angular_velocity_rad_s);
    ASSERT_EQ(ma.acceleration_g, mb.acceleration_g);
    differs |= other.sample(omega, force).acceleration_g != ma.acceleration_g;
  }
  EXPECT_TRUE(differs);
}

TEST(ImuNoiseModel, RejectsBadConfigAndInput) {
  ImuNoiseModelConfig negative;
  negative.gyro_noise_density_deg_s_per_sqrt_hz = -1.0;
  EXPECT_THROW(ImuNoiseModel{negative}, std::invalid_argument);
  ImuNoiseModelConfig no_rate;
  no_rate.sample_rate_hz = 0.0;
  EXPECT_THROW(ImuNoiseModel{no_rate}, std::invalid_argument);
  ImuNoiseModel imu;
  EXPECT_THROW(imu.sample(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0), std::invalid_argument);
  EXPECT_THROW(imu.sample(Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d::Zero()),
               std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::sim
