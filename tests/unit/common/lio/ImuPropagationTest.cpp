// IMU propagation (Eq. 14-15) against closed-form motions from exact synthetic IMU, and its Jacobians against
// numerical differentiation of the discrete step.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/lio/ImuIntegration.hpp"
#include "common/lio/ImuPropagation.hpp"

namespace thermolio::lio {
namespace {

constexpr int64_t kMs = 1'000'000;

ImuBuffer constant_imu(const Eigen::Vector3d& gyro, const Eigen::Vector3d& acc, int64_t until_ns, int64_t period_ns) {
  ImuBuffer b;
  for (int64_t t = 0; t <= until_ns; t += period_ns) b.add({t, gyro, acc});
  return b;
}

TEST(ImuPropagation, ConstantRateRotationMatchesTheClosedForm) {
  // 30 deg/s about a tilted axis for 2 s, at rest otherwise: R(t) = R0 Exp(w t), p, v stay 0 when the
  // specific force is gravity's reaction seen in the rotating body (computed per sample).
  NavState x;
  x.g = {0, 0, -9.81};
  const Eigen::Vector3d w = Eigen::Vector3d(0.3, -0.2, 0.9).normalized() * (30 * M_PI / 180);
  ImuBuffer imu;
  for (int64_t t = 0; t <= 2000 * kMs; t += 5 * kMs) {
    const Eigen::Matrix3d R = so3_exp(w * double(t) * 1e-9);
    imu.add({t, w, R.transpose() * Eigen::Vector3d(0, 0, 9.81)});
  }
  ErrorCovariance P = ErrorCovariance::Identity() * 1e-4;
  ImuNoise noise{1e-3, 1e-2, 1e-4, 1e-3};
  propagate_through(x, P, 0, 2000 * kMs, imu, noise, nullptr);
  const Eigen::Matrix3d expected = so3_exp(w * 2.0);
  EXPECT_LT(so3_log(expected.transpose() * x.R).norm(), 1e-9);
  // The mid-point attitude keeps the rotating specific force's error O(dt^2): 2 s at 30 deg/s leave < 1 mm/s
  // (rotating with R at the step start instead leaves ~1 cm/s here).
  EXPECT_LT(x.v.norm(), 1e-3);
  EXPECT_LT(x.p.norm(), 1e-3);
}

TEST(ImuPropagation, ConstantAccelerationMatchesTheClosedForm) {
  // Fixed attitude (yawed 40 deg, pitched 10), accelerating at a = (0.5, -0.3, 0.2) m/s^2 in the world from
  // v0 = (1, 0, 0): p(t) = v0 t + a t^2 / 2 exactly (the step's model is exact for constant inputs).
  NavState x;
  x.R = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.17, Eigen::Vector3d::UnitY()))
            .toRotationMatrix();
  x.v = {1, 0, 0};
  x.g = {0, 0, -9.81};
  x.ba = {0.02, -0.01, 0.03};
  x.bg = {0.001, 0.002, -0.003};
  const Eigen::Vector3d a(0.5, -0.3, 0.2);
  const Eigen::Vector3d f_body = x.R.transpose() * (a - x.g) + x.ba;
  const ImuBuffer imu = constant_imu(x.bg, f_body, 3000 * kMs, 5 * kMs);
  const NavState x0 = x;
  ErrorCovariance P = ErrorCovariance::Identity() * 1e-4;
  propagate_through(x, P, 0, 3000 * kMs, imu, ImuNoise{1e-3, 1e-2, 1e-4, 1e-3}, nullptr);
  const double t = 3.0;
  EXPECT_LT((x.p - (x0.v * t + 0.5 * a * t * t)).norm(), 1e-9);
  EXPECT_LT((x.v - (x0.v + a * t)).norm(), 1e-9);
  EXPECT_LT(so3_log(x0.R.transpose() * x.R).norm(), 1e-12);
}

TEST(ImuPropagation, PropagationEndsBetweenSamplesByInterpolation) {
  // Constant rate, stopping at 1.0025 s (between the 5 ms samples): the angle is w * 1.0025 exactly.
  const Eigen::Vector3d w(0, 0, 1.0);
  const ImuBuffer imu = constant_imu(w, Eigen::Vector3d(0, 0, 9.81), 2000 * kMs, 5 * kMs);
  NavState x;
  ErrorCovariance P = ErrorCovariance::Identity() * 1e-4;
  propagate_through(x, P, 2500000, 1002500000, imu, ImuNoise{1e-3, 1e-2, 1e-4, 1e-3}, nullptr);
  EXPECT_NEAR(so3_log(x.R).z(), 1.0, 1e-12);
}

NavState random_state(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  const auto v = [&] { return Eigen::Vector3d(n(rng), n(rng), n(rng)); };
  NavState x;
  x.R = so3_exp(v());
  x.p = v();
  x.v = v();
  x.bg = 0.01 * v();
  x.ba = 0.1 * v();
  x.g = Eigen::Vector3d(0, 0, -9.81) + 0.1 * v();
  x.R_il = so3_exp(0.1 * v());
  x.t_il = 0.1 * v();
  return x;
}

TEST(ImuPropagation, JacobiansMatchNumericalDifferentiation) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 5; ++trial) {
    const NavState x = random_state(rng);
    const ImuInput u{Eigen::Vector3d(n(rng), n(rng), n(rng)), Eigen::Vector3d(n(rng), n(rng), 9.81 + n(rng))};
    const double dt = 0.01;
    ErrorCovariance F;
    NoiseJacobian G;
    propagation_jacobians(x, u, dt, F, G);
    const NavState y = propagate_state(x, u, dt);
    const double h = 1e-6;
    for (int j = 0; j < kErrorDim; ++j) {
      ErrorVector d = ErrorVector::Zero();
      d(j) = h;
      const ErrorVector plus = propagate_state(x.boxplus(d), u, dt).boxminus(y);
      const ErrorVector minus = propagate_state(x.boxplus(-d), u, dt).boxminus(y);
      const ErrorVector column = (plus - minus) / (2 * h);
      EXPECT_LT((column - F.col(j)).norm(), 1e-6) << "trial " << trial << " column " << j;
    }
    // Noise inputs: n_g and n_a enter as measurement errors (u - n), the walks as bias increments.
    for (int j = 0; j < 12; ++j) {
      const auto perturbed = [&](double e) {
        ImuInput v = u;
        NavState z = x;
        if (j < 3) v.gyro_rad_s(j) -= e;
        else if (j < 6) v.acc_m_s2(j - 3) -= e;
        NavState out = propagate_state(z, v, dt);
        if (j >= 6 && j < 9) out.bg(j - 6) += e;
        if (j >= 9) out.ba(j - 9) += e;
        return out.boxminus(y);
      };
      const ErrorVector column = (perturbed(h) - perturbed(-h)) / (2 * h);
      EXPECT_LT((column - G.col(j)).norm(), 1e-6) << "trial " << trial << " noise column " << j;
    }
  }
}

TEST(ImuPropagation, CovarianceStepEqualsTheDenseProducts) {
  std::mt19937 rng(5);
  const NavState x = random_state(rng);
  const ImuInput u{Eigen::Vector3d(0.3, -0.2, 0.5), Eigen::Vector3d(0.1, 0.2, 9.9)};
  Eigen::Matrix<double, kErrorDim, kErrorDim> A = Eigen::Matrix<double, kErrorDim, kErrorDim>::Random();
  ErrorCovariance P = A * A.transpose() + ErrorCovariance::Identity();
  const ImuNoise noise{1e-3, 1e-2, 1e-4, 1e-3};
  ErrorCovariance F;
  NoiseJacobian G;
  propagation_jacobians(x, u, 0.005, F, G);
  const ErrorCovariance expected =
      F * P * F.transpose() + G * discrete_noise_variances(noise, 0.005).asDiagonal() * G.transpose();
  propagate_covariance(P, x, u, 0.005, noise);
  EXPECT_LT((P - expected).norm(), 1e-9 * expected.norm());
}

TEST(ImuPropagation, NoiseGrowsTheCovarianceAsTheDensitiesSay) {
  // At rest, 1 s of gyro white noise of density s gives a rotation variance s^2 * 1 s (a random walk).
  NavState x;
  x.g = {0, 0, -9.81};
  const ImuBuffer imu = constant_imu(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.81), 1000 * kMs, 5 * kMs);
  ErrorCovariance P = ErrorCovariance::Zero();
  propagate_through(x, P, 0, 1000 * kMs, imu, ImuNoise{2e-3, 1e-2, 1e-12, 1e-12}, nullptr);
  EXPECT_NEAR(P(0, 0), 4e-6, 4e-8);
  // Vertical velocity: acc density^2 * t (the tilt's noise moves only the horizontal components).
  EXPECT_NEAR(P(err::kVel + 2, err::kVel + 2), 1e-4, 1e-6);
}

}  // namespace
}  // namespace thermolio::lio
