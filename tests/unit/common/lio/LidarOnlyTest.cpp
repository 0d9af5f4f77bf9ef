// LiDAR-only odometry (no IMU; common/lio/ConstantVelocity.hpp) on synthetic runs in the analytic box room
// (SyntheticRig): a rig moving at a known constant twist is tracked and its twist recovered; the tests'
// wander (accelerating, turning about three axes) is tracked within a bound; the motion model is chosen as
// configured (auto with and without IMU, imu, constant_velocity) and the status says which one runs.
#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticRig.hpp"
#include "common/lio/ConstantVelocity.hpp"
#include "common/lio/Estimator.hpp"
#include "common/lio/LioPipeline.hpp"

// A namespace of its own: the test target is a unity build, and EstimatorTest.cpp has a wander() too.
namespace thermolio::lio::lidar_only_test {
namespace {

using test::kImuPeriodNs;

constexpr const char* kLidarOnlyText = "LiDAR-only (constant velocity)";

LioConfig test_config(MotionModel model) {
  LioConfig c = lio_defaults_for("mid70");
  c.downsample_leaf_m = 0.3;
  c.motion_model = model;
  return c;
}

// Still until kTwistStartS, then R(t) = R0 Exp(w s), p(t) = p0 + v s with s = t - kTwistStartS: the
// constant-velocity model's own motion (world velocity, body rate), switched on at once. (A rig already
// moving in the first scan is tracked too, but that scan seeds the map smeared by its unknown motion, which
// costs a few cm for good: the first scan is deskewed as if still.)
constexpr double kTwistStartS = 0.5;
const Eigen::Vector3d kVelocityWorld(0.6, -0.3, 0.05);
const Eigen::Vector3d kRateBody(0.05, -0.08, 0.35);
Eigen::Isometry3d constant_twist(double t) {
  const double s = std::max(0.0, t - kTwistStartS);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()).toRotationMatrix() * so3_exp(kRateBody * s);
  T.translation() = Eigen::Vector3d(-1.0, 0.5, 1.4) + kVelocityWorld * s;
  return T;
}

Eigen::Isometry3d wander(double t) {
  const auto bump = [t](double a, double w) { return test::wander_bump(t, a, w); };
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = test::wander_position(t);
  T.linear() = (Eigen::AngleAxisd(bump(0.4, 0.5), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.05 + bump(0.05, 0.7), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(bump(-0.05, 0.9), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

// Scans (and, with_imu, a 200 Hz IMU) in time order, as a driver would.
std::vector<ScanResult> run(Estimator& est, const test::PoseFunction& pose, double t1, bool with_imu) {
  const auto planes = test::box_room({-5, -4, 0}, {6, 5, 3.5});
  const std::vector<Scan> scans = test::simulate_scans(planes, pose, 0.0, t1, test::run_lidar(0.01));
  std::vector<ScanResult> out;
  std::size_t next = 0;
  for (int64_t t = 0; t <= int64_t(t1 * 1e9) + 50'000'000; t += kImuPeriodNs) {
    if (with_imu) est.add_imu(test::exact_imu(pose, double(t) * 1e-9, t));
    while (next < scans.size() && scans[next].end_ns <= t) est.add_scan(scans[next++]);
    for (ScanResult& r : est.process()) out.push_back(std::move(r));
  }
  return out;
}

// Without an IMU the world is the body's frame at the end of the first scan (the one that seeds the map,
// deskewed as if still: 0.1 s here).
Eigen::Isometry3d truth_in_lidar_only_world(const test::PoseFunction& pose, double t) {
  return pose(0.1).inverse() * pose(t);
}

struct Errors {
  double worst_p = 0, worst_r = 0;
  int tracked = 0;
};

Errors errors(const std::vector<ScanResult>& results, const test::PoseFunction& pose, double from_s) {
  Errors e;
  for (const ScanResult& r : results) {
    if (r.state.status != LioStatus::Tracking && r.state.status != LioStatus::Degenerate) continue;
    const double t = double(r.state.stamp_ns) * 1e-9;
    if (t < from_s) continue;
    const Eigen::Isometry3d truth = truth_in_lidar_only_world(pose, t);
    if (std::getenv("LIO_DEBUG"))
      std::printf("t %.2f dp %.4f dr %.4f v %s res %d it %d\n", t,
                  (r.state.p_world_body_m - truth.translation()).norm(),
                  so3_log(truth.linear().transpose() * r.state.R_world_body.toRotationMatrix()).norm(),
                  ::testing::PrintToString(r.state.v_world_m_s.transpose().eval()).c_str(), r.residuals,
                  r.iterations);
    e.worst_p = std::max(e.worst_p, (r.state.p_world_body_m - truth.translation()).norm());
    e.worst_r = std::max(
        e.worst_r, so3_log(truth.linear().transpose() * r.state.R_world_body.toRotationMatrix()).norm());
    ++e.tracked;
  }
  return e;
}

TEST(LidarOnly, TracksAKnownConstantTwistAndRecoversIt) {
  Estimator est(test_config(MotionModel::kConstantVelocity), test::run_T_imu_lidar());
  const std::vector<ScanResult> results = run(est, constant_twist, 5.0, false);
  ASSERT_GE(results.size(), 45u);
  EXPECT_EQ(est.mode(), LioMode::LidarOnlyConstantVelocity);
  // The velocity step at 0.5 s (not in the model) costs a few cm for a scan or two; the random walks let
  // the filter learn the new twist within 0.5 s, and from then on it is tracked closely.
  const Errors all = errors(results, constant_twist, 0.0);
  EXPECT_GE(all.tracked, 45);
  EXPECT_LT(all.worst_p, 0.07) << "position error bound across the step";
  const Errors e = errors(results, constant_twist, 1.0);
  EXPECT_LT(e.worst_p, 0.045) << "position error bound (the map keeps the scans smeared at the step)";
  EXPECT_LT(e.worst_r, 0.5 * M_PI / 180) << "rotation error bound";
  // The twist is in the state: the world velocity and the body's angular rate (the deskew's track).
  const ScanResult& last = results.back();
  const Eigen::Matrix3d R0_inv = constant_twist(0.1).linear().transpose();
  EXPECT_LT((last.state.v_world_m_s - R0_inv * kVelocityWorld).norm(), 0.05)
      << last.state.v_world_m_s.transpose();
  ASSERT_FALSE(last.body_track.empty());
  EXPECT_LT((last.body_track.back().omega_body_rad_s - kRateBody).norm(), 0.03)
      << last.body_track.back().omega_body_rad_s.transpose();
  // The deskewed world points lie on the room's walls.
  const auto planes = test::box_room({-5, -4, 0}, {6, 5, 3.5});
  double worst_surface = 0;
  for (const Eigen::Vector3f& w : last.world_points_m) {
    const Eigen::Vector3d p = constant_twist(0.1) * w.cast<double>();
    double d = 1e9;
    for (const auto& pl : planes) d = std::min(d, std::abs(pl.normal.dot(p) + pl.offset));
    worst_surface = std::max(worst_surface, d);
  }
  EXPECT_LT(worst_surface, 0.08);
}

TEST(LidarOnly, TracksTheWanderWithoutImu) {
  // Accelerations up to ~0.5 m/s^2 and turns about three axes: the model's random walks absorb them.
  Estimator est(test_config(MotionModel::kConstantVelocity), test::run_T_imu_lidar());
  const std::vector<ScanResult> results = run(est, wander, 9.0, false);
  const Errors e = errors(results, wander, 0.0);
  EXPECT_GE(e.tracked, 85);
  EXPECT_LT(e.worst_p, 0.03) << "position error bound";
  EXPECT_LT(e.worst_r, 0.5 * M_PI / 180) << "rotation error bound";
  for (const ScanResult& r : results) {
    EXPECT_NE(r.state.status, LioStatus::Diverged) << r.state.detail;
    EXPECT_EQ(r.state.mode, LioMode::LidarOnlyConstantVelocity);
    EXPECT_NE(r.state.detail.find(kLidarOnlyText), std::string::npos) << r.state.detail;
  }
}

TEST(LidarOnly, AutoWithoutImuStartsLidarOnlyAfterTheWait) {
  LioConfig c = test_config(MotionModel::kAuto);
  c.no_imu_after_s = 0.5;
  Estimator est(c, test::run_T_imu_lidar());
  EXPECT_EQ(est.mode(), LioMode::Undecided);
  EXPECT_NE(est.detail().find("waiting for IMU"), std::string::npos) << est.detail();
  const auto planes = test::box_room({-5, -4, 0}, {6, 5, 3.5});
  const std::vector<Scan> scans = test::simulate_scans(planes, wander, 0.0, 3.0, test::run_lidar(0.01));
  std::vector<ScanResult> out;
  std::size_t added = 0;
  for (const Scan& s : scans) {
    est.add_scan(s);
    ++added;
    for (ScanResult& r : est.process()) out.push_back(std::move(r));
    // Undecided for the first 0.5 s of scans (4 scans span 0.4 s), then every scan queued comes back.
    if (added < 5) {
      EXPECT_TRUE(out.empty()) << "after " << added << " scans";
      EXPECT_EQ(est.latest().status, LioStatus::Initialising);
    }
  }
  EXPECT_EQ(out.size(), scans.size()) << "no scan dropped while waiting";
  EXPECT_EQ(est.mode(), LioMode::LidarOnlyConstantVelocity);
  EXPECT_TRUE(out.front().map_seeded);
  EXPECT_EQ(out.back().state.status, LioStatus::Tracking) << out.back().state.detail;
  EXPECT_NE(out.back().state.detail.find(kLidarOnlyText), std::string::npos) << out.back().state.detail;
  EXPECT_EQ(est.latest().mode, LioMode::LidarOnlyConstantVelocity);
  EXPECT_NE(est.latest().detail.find(kLidarOnlyText), std::string::npos);
  EXPECT_EQ(est.stats().scans_dropped, 0u);
}

TEST(LidarOnly, AutoWithImuRunsLidarInertial) {
  Estimator est(test_config(MotionModel::kAuto), test::run_T_imu_lidar());
  const std::vector<ScanResult> results = run(est, wander, 4.0, true);
  EXPECT_EQ(est.mode(), LioMode::LidarInertial);
  ASSERT_FALSE(results.empty());
  EXPECT_EQ(results.back().state.status, LioStatus::Tracking) << results.back().state.detail;
  EXPECT_EQ(results.back().state.mode, LioMode::LidarInertial);
  EXPECT_EQ(results.back().state.detail.find("LiDAR-only"), std::string::npos) << results.back().state.detail;
  EXPECT_LT(std::abs(results.back().state.gravity_world_m_s2.z() + 9.81), 0.05);  // gravity from the IMU
}

TEST(LidarOnly, ImuConfiguredWaitsForItForEver) {
  LioConfig c = test_config(MotionModel::kImu);
  Estimator est(c, test::run_T_imu_lidar());
  EXPECT_EQ(est.mode(), LioMode::LidarInertial);
  const std::vector<ScanResult> results = run(est, wander, 5.0, false);
  ASSERT_FALSE(results.empty());  // dropped once more than max_queued_scans wait
  for (const ScanResult& r : results) EXPECT_EQ(r.state.status, LioStatus::Initialising);
  EXPECT_NE(results.back().state.detail.find("waiting for IMU"), std::string::npos);
  EXPECT_EQ(est.mode(), LioMode::LidarInertial);
}

TEST(LidarOnly, ConstantVelocityConfiguredIgnoresTheImu) {
  Estimator est(test_config(MotionModel::kConstantVelocity), test::run_T_imu_lidar());
  const std::vector<ScanResult> results = run(est, constant_twist, 2.0, true);
  EXPECT_EQ(est.mode(), LioMode::LidarOnlyConstantVelocity);
  EXPECT_GT(est.stats().imu_ignored, 300u);
  EXPECT_EQ(est.stats().imu_samples, 0u);
  ASSERT_FALSE(results.empty());
  EXPECT_EQ(results.back().state.status, LioStatus::Tracking) << results.back().state.detail;
  // No static period: the first scan is tracked (it seeds the map).
  EXPECT_TRUE(results.front().map_seeded);
}

TEST(LidarOnly, PipelineDoesNotResetOnImuGapsItIgnores) {
  LioPipelineConfig pc;
  pc.lio = test_config(MotionModel::kConstantVelocity);
  pc.T_imu_lidar = test::run_T_imu_lidar();
  LioPipeline pipeline(pc);
  pipeline.add_imu(test::exact_imu(constant_twist, 0.0, 0));
  pipeline.add_imu(test::exact_imu(constant_twist, 2.0, 2'000'000'000));  // a 2 s gap
  EXPECT_EQ(pipeline.counters().resets, 0u);
}

TEST(LidarOnly, AnImuThatStartsLateIsTakenUnderAuto) {
  // 2 s of scans without IMU (LiDAR-only from 1 s), then the IMU starts with the rig still: the pipeline
  // re-initialises (a new world frame) and tracks LiDAR-inertial.
  LioPipelineConfig pc;
  pc.lio = test_config(MotionModel::kAuto);
  pc.T_imu_lidar = test::run_T_imu_lidar();
  LioPipeline pipeline(pc);
  const test::PoseFunction still = [](double) { return wander(0); };
  const auto planes = test::box_room({-5, -4, 0}, {6, 5, 3.5});
  const std::vector<Scan> scans = test::simulate_scans(planes, still, 0.0, 6.0, test::run_lidar(0.01));
  std::vector<LioPipelineScan> out;
  std::size_t next = 0;
  for (int64_t t = 0; t <= 6'000'000'000; t += kImuPeriodNs) {
    if (t >= 2'000'000'000) pipeline.add_imu(test::exact_imu(still, double(t) * 1e-9, t));
    while (next < scans.size() && scans[next].end_ns <= t) pipeline.add_scan(Scan(scans[next++]));
    for (LioPipelineScan& s : pipeline.poll()) out.push_back(std::move(s));
  }
  ASSERT_FALSE(out.empty());
  bool lidar_only_seen = false;
  for (const LioPipelineScan& s : out) {
    if (s.result.state.stamp_ns < 2'000'000'000 && s.has_pose()) {
      EXPECT_EQ(s.result.state.mode, LioMode::LidarOnlyConstantVelocity);
      lidar_only_seen = true;
    }
  }
  EXPECT_TRUE(lidar_only_seen);
  EXPECT_EQ(pipeline.estimator().mode(), LioMode::LidarInertial);
  EXPECT_GE(pipeline.counters().resets, 1u);
  const LioPipelineScan& last = out.back();
  EXPECT_EQ(last.result.state.status, LioStatus::Tracking) << last.result.state.detail;
  EXPECT_EQ(last.result.state.mode, LioMode::LidarInertial);
  EXPECT_NE(last.world_frame, out.front().world_frame);
  EXPECT_LT(std::abs(last.result.state.gravity_world_m_s2.z() + 9.81), 0.05);
}

TEST(LidarOnly, ConfigRefusesAWaitLongerThanTheQueue) {
  LioConfig c = test_config(MotionModel::kAuto);
  c.max_queued_scans = 5;
  c.no_imu_after_s = 0.5;  // 5 scans of 0.1 s: the sixth would be dropped before the decision
  try {
    c.validate("lio");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lio.no_imu_after_s"), std::string::npos) << e.what();
  }
  c.motion_model = MotionModel::kConstantVelocity;  // nothing waits
  EXPECT_NO_THROW(c.validate("lio"));
}

}  // namespace
}  // namespace thermolio::lio::lidar_only_test
