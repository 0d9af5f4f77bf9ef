// Static initialisation: gravity magnitude and direction and the gyro bias recovered from a noisy IMU at
// rest on a tilted rig; motion during the window (a hand-held wobble) keeps it waiting, saying why.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "common/lio/StaticInitialiser.hpp"

namespace thermolio::lio {
namespace {

TEST(StaticInitialiser, RecoversGravityAndGyroBiasAtRest) {
  const Eigen::Matrix3d R_true = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Vector3d bias(0.004, -0.006, 0.002);
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  StaticInitialiser init({});
  std::optional<StaticInitialisation> done;
  for (int i = 0; i < 400 && !done; ++i) {
    ImuSample s;
    s.stamp_ns = int64_t(i) * 5'000'000;
    s.gyro_rad_s = bias + 3.5e-3 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    s.acc_m_s2 = R_true.transpose() * Eigen::Vector3d(0, 0, 9.79) + 0.025 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    done = init.add(s);
    if (!done && i == 100) {
      EXPECT_NE(init.detail().find("collecting"), std::string::npos) << init.detail();
    }
  }
  ASSERT_TRUE(done);
  EXPECT_NEAR(double(done->stamp_ns) * 1e-9, 1.0, 0.02);
  // 200 samples: the mean's standard error is 3.5e-3 / sqrt(200) = 2.5e-4 rad/s, 0.025 / 14 m/s^2.
  EXPECT_LT((done->gyro_bias_rad_s - bias).norm(), 1.5e-3);
  EXPECT_NEAR(done->gravity_world_m_s2.z(), -9.79, 0.01);
  // Roll and pitch are the true ones (world z = up), yaw is 0: the world's z axis seen from the body equals
  // the true one; the heading of the body's x axis in the world has no yaw.
  const Eigen::Vector3d up_true = R_true.transpose().col(2), up_est = done->R_world_body.transpose().col(2);
  EXPECT_LT((up_true - up_est).norm(), 2e-3);
  const Eigen::Vector3d x_world = done->R_world_body.col(0);
  EXPECT_NEAR(x_world.y(), 0.0, 1e-9);
}

TEST(StaticInitialiser, MotionDuringTheWindowKeepsItWaiting) {
  StaticInitialiser init({});
  for (int i = 0; i < 600; ++i) {
    const double t = i * 0.005;
    ImuSample s;
    s.stamp_ns = int64_t(i) * 5'000'000;
    s.gyro_rad_s = Eigen::Vector3d(0, 0, 0.6 * std::sin(2 * M_PI * 1.0 * t));  // a hand-held wobble
    s.acc_m_s2 = Eigen::Vector3d(0.5 * std::sin(2 * M_PI * 2.0 * t), 0, 9.81);
    ASSERT_FALSE(init.add(s).has_value()) << "sample " << i;
  }
  EXPECT_NE(init.detail().find("moving"), std::string::npos) << init.detail();
}

TEST(StaticInitialiser, ASmoothStartOfMotionUnderTheStdLimitsIsCaughtByTheChangeOfTheMean) {
  // A walk setting off from rest: forward acceleration ramping up at 0.3 m/s^3 and a slow turn starting,
  // for 1.5 s. Its per-axis std stays under the std limits (0.3 m/s^2, 0.05 rad/s), so only the change of
  // the mean between the window's halves (0.15 m/s^2 over a 1 s window) tells it from rest. (A constant
  // acceleration held for seconds could not be told from a tilt by any IMU test; walks do not do that.)
  StaticInitialiserConfig config;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 1);
  StaticInitialiser init(config);
  for (int i = 0; i < 300; ++i) {
    const double t = i * 0.005;
    ImuSample s;
    s.stamp_ns = int64_t(i) * 5'000'000;
    s.gyro_rad_s = Eigen::Vector3d(0, 0, 0.02 * t) + 1.2e-2 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    s.acc_m_s2 = Eigen::Vector3d(0.3 * t, 0, 9.81) + 0.1 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    ASSERT_FALSE(init.add(s).has_value()) << "sample " << i << ": " << init.detail();
  }
  EXPECT_NE(init.detail().find("starting to move"), std::string::npos) << init.detail();

  // The same noise at rest initialises: the change test does not fire on noise.
  StaticInitialiser rest(config);
  std::optional<StaticInitialisation> done;
  for (int i = 0; i < 400 && !done; ++i) {
    ImuSample s;
    s.stamp_ns = int64_t(i) * 5'000'000;
    s.gyro_rad_s = 1.2e-2 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    s.acc_m_s2 = Eigen::Vector3d(0, 0, 9.81) + 0.1 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    done = rest.add(s);
  }
  EXPECT_TRUE(done.has_value()) << rest.detail();
}

TEST(StaticInitialiser, ASpecificForceThatIsNotGravityIsRefused) {
  StaticInitialiser init({});
  for (int i = 0; i < 400; ++i) {
    ImuSample s;
    s.stamp_ns = int64_t(i) * 5'000'000;
    s.acc_m_s2 = Eigen::Vector3d(0, 0, 1.0);  // the unit left in g
    ASSERT_FALSE(init.add(s).has_value());
  }
  EXPECT_NE(init.detail().find("not gravity"), std::string::npos) << init.detail();
}

TEST(StaticInitialiser, GravityAlignedRotationPutsTheSpecificForceOnZ) {
  const Eigen::Vector3d f(1.2, -2.0, 9.2);
  const Eigen::Vector3d up = gravity_aligned_rotation(f) * f.normalized();
  EXPECT_LT((up - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
}

}  // namespace
}  // namespace thermolio::lio
