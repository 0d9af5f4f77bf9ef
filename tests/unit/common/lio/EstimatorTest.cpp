// The whole estimator on synthetic runs in an analytic box room (SyntheticRig): a known trajectory with a
// static start -> pose error bound; a single-plane scene -> Degenerate with the weak directions named; an
// IMU fault -> Diverged -> re-initialisation -> tracking again; waiting for IMU; the stationary flag.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Eigenvalues>

#include "SyntheticRig.hpp"
#include "common/lio/Estimator.hpp"

namespace thermolio::lio {
namespace {

using test::kImuPeriodNs;

// The runs' wander (SyntheticRig), turning about all three axes and pitched 0.05 rad from the start.
Eigen::Isometry3d wander(double t) {
  const auto bump = [t](double a, double w) { return test::wander_bump(t, a, w); };
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = test::wander_position(t);
  T.linear() = (Eigen::AngleAxisd(bump(0.4, 0.5), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.05 + bump(0.05, 0.7), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(bump(-0.05, 0.9), Eigen::Vector3d::UnitX())).toRotationMatrix();
  return T;
}

LioConfig test_config() {
  LioConfig c = lio_defaults_for("avia");
  c.downsample_leaf_m = 0.3;
  return c;
}

struct RunOutput {
  std::vector<ScanResult> results;
};

// Feeds IMU (with an optional fault) and scans in time order, as a driver would.
RunOutput run(Estimator& est, const test::PoseFunction& pose, const std::vector<test::ScenePlane>& planes, double t1,
              const std::function<void(ImuSample&)>& fault = {}, double range_noise_m = 0.01) {
  const std::vector<Scan> scans = test::simulate_scans(planes, pose, 0.0, t1, test::run_lidar(range_noise_m));
  RunOutput r;
  std::size_t next_scan = 0;
  for (int64_t t = 0; t <= int64_t(t1 * 1e9) + 50'000'000; t += kImuPeriodNs) {
    ImuSample s = test::exact_imu(pose, double(t) * 1e-9, t);
    if (fault) fault(s);
    est.add_imu(s);
    while (next_scan < scans.size() && scans[next_scan].end_ns <= t) est.add_scan(scans[next_scan++]);
    for (ScanResult& res : est.process()) r.results.push_back(std::move(res));
  }
  return r;
}

// The estimator's world is gravity-aligned at initialisation with the body's heading (here: the truth's,
// yaw 0 at rest) and its origin at the body then: the truth's frame translated by the start position.
Eigen::Isometry3d truth_in_estimator_world(const test::PoseFunction& pose, double t) {
  Eigen::Isometry3d T = pose(t);
  T.translation() -= pose(0).translation();
  return T;
}

TEST(Estimator, TracksAKnownTrajectoryInABoxRoom) {
  const auto planes = test::box_room({-5, -4, 0}, {6, 5, 3.5});
  Estimator est(test_config(), test::run_T_imu_lidar());
  EXPECT_EQ(est.status(), LioStatus::NotStarted);
  const RunOutput r = run(est, wander, planes, 9.0);
  ASSERT_GT(r.results.size(), 80u);
  int tracked = 0;
  double worst_p = 0, worst_r = 0, worst_track_p = 0;
  bool seeded = false, saw_initialising = false;
  for (const ScanResult& res : r.results) {
    if (res.state.status == LioStatus::Initialising) {
      saw_initialising = true;
      continue;
    }
    EXPECT_EQ(res.state.status, LioStatus::Tracking) << res.state.detail;
    seeded |= res.map_seeded;
    ++tracked;
    const double t = double(res.state.stamp_ns) * 1e-9;
    const Eigen::Isometry3d truth = truth_in_estimator_world(wander, t);
    worst_p = std::max(worst_p, (res.state.p_world_body_m - truth.translation()).norm());
    if (getenv("LIO_DEBUG")) std::printf("t %.2f err %s  it %d res %d eig %.4f v %s ba %s bg %s\n", t, ::testing::PrintToString((res.state.p_world_body_m - truth.translation()).transpose().eval()).c_str(), res.iterations, res.residuals, res.normalised_min_eigenvalue, ::testing::PrintToString(res.state.v_world_m_s.transpose().eval()).c_str(), ::testing::PrintToString(res.state.acc_bias_m_s2.transpose().eval()).c_str(), ::testing::PrintToString(res.state.gyro_bias_rad_s.transpose().eval()).c_str());
    worst_r = std::max(worst_r, so3_log(truth.linear().transpose() * res.state.R_world_body.toRotationMatrix()).norm());
    ASSERT_EQ(res.world_points_m.size(), res.intensity.size());
    if (!res.point_time_s.empty()) {
      EXPECT_LE(res.point_time_s.back(), 0.0f);
      EXPECT_GE(res.point_time_s.front(), -0.1f);
    }
    // The pose track ends on the updated state and follows the truth inside the scan too.
    if (!res.map_seeded) {
      ASSERT_GE(res.body_track.size(), 10u);  // 200 Hz IMU over a 0.1 s scan
      const lio::TimedBodyPose& end = res.body_track.back();
      EXPECT_EQ(end.stamp_ns, res.state.stamp_ns);
      EXPECT_LT((end.p_world_body_m - res.state.p_world_body_m).norm(), 1e-9);
      EXPECT_LT(end.q_world_body.angularDistance(res.state.R_world_body), 1e-9);
      for (std::size_t k = 0; k + 1 < res.body_track.size(); ++k) {
        EXPECT_LT(res.body_track[k].stamp_ns, res.body_track[k + 1].stamp_ns);
      }
      const lio::TimedBodyPose& mid = res.body_track[res.body_track.size() / 2];
      const Eigen::Isometry3d truth_mid = truth_in_estimator_world(wander, double(mid.stamp_ns) * 1e-9);
      worst_track_p = std::max(worst_track_p, (mid.p_world_body_m - truth_mid.translation()).norm());
    }
  }
  EXPECT_LT(worst_track_p, 0.02) << "pose track inside the scans";
  EXPECT_TRUE(saw_initialising);
  EXPECT_TRUE(seeded);
  EXPECT_GT(tracked, 70);
  EXPECT_LT(worst_p, 0.02) << "position error bound";
  EXPECT_LT(worst_r, 0.3 * M_PI / 180) << "rotation error bound";
  // Deskewed world points lie on the room (the last scan).
  const ScanResult& last = r.results.back();
  double worst_surface = 0;
  for (const Eigen::Vector3f& w : last.world_points_m) {
    const Eigen::Vector3d p = w.cast<double>() + wander(0).translation();
    double d = 1e9;
    for (const auto& pl : planes) d = std::min(d, std::abs(pl.normal.dot(p) + pl.offset));
    worst_surface = std::max(worst_surface, d);
  }
  EXPECT_LT(worst_surface, 0.08);  // 1 cm range noise (4 sigma), pose error
  // The covariance is a covariance.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(last.state.covariance_rot_pos);
  EXPECT_GT(eig.eigenvalues()(0), 0.0);
  EXPECT_LT(eig.eigenvalues()(5), 1e-2);
}

TEST(Estimator, ASingleWallIsDegenerateAndSaysWhichWay) {
  // Only the wall x = 6: translation in y and z and rotation about x are unobserved by the LiDAR.
  const std::vector<test::ScenePlane> wall{{Eigen::Vector3d(-1, 0, 0), 6.0}};
  Estimator est(test_config(), test::run_T_imu_lidar());
  const test::PoseFunction still = [](double) { return wander(0); };
  // Little range noise: the normals of 5-point neighbourhoods 0.1-0.3 m across tilt by noise / spread, and
  // noisy normals would fake some information along the wall.
  const RunOutput r = run(est, still, wall, 4.0, {}, 0.002);
  int degenerate = 0;
  std::string detail;
  for (const ScanResult& res : r.results) {
    if (res.state.status == LioStatus::Degenerate) {
      ++degenerate;
      detail = res.state.detail;
      if (getenv("LIO_DEBUG")) std::printf("%s | %d res\n", detail.c_str(), res.residuals);
      EXPECT_LT(res.normalised_min_eigenvalue, 1e-3);
    }
  }
  EXPECT_GT(degenerate, 10);
  EXPECT_NE(detail.find("translation along world"), std::string::npos) << detail;
  // The IMU carries the weak directions: at rest the pose stays where it was.
  EXPECT_LT(r.results.back().state.p_world_body_m.norm(), 0.02);
}

TEST(Estimator, DivergenceResetsAndTrackingResumes) {
  const auto planes = test::box_room({-5, -4, 0}, {6, 5, 3.5});
  Estimator est(test_config(), test::run_T_imu_lidar());
  const test::PoseFunction still = [](double) { return wander(0); };
  // A broken accelerometer for 0.3 s at t = 3 s: 300 m/s^2 drives the speed far past any hand-held motion.
  const auto fault = [](ImuSample& s) {
    if (s.stamp_ns >= 3'000'000'000 && s.stamp_ns < 3'300'000'000) s.acc_m_s2.x() += 300;
  };
  const RunOutput r = run(est, still, planes, 7.0, fault);
  int diverged_at = -1, tracking_after = 0;
  for (std::size_t i = 0; i < r.results.size(); ++i) {
    const ScanResult& res = r.results[i];
    if (res.state.status == LioStatus::Diverged && diverged_at < 0) {
      diverged_at = int(i);
      EXPECT_NE(res.state.detail.find("diverged"), std::string::npos) << res.state.detail;
    }
    if (diverged_at >= 0 && int(i) > diverged_at && res.state.status == LioStatus::Tracking) ++tracking_after;
  }
  ASSERT_GE(diverged_at, 0) << "no divergence detected";
  EXPECT_GE(est.stats().resets, 1u);
  EXPECT_GT(tracking_after, 10) << "did not track again after re-initialisation";
  EXPECT_EQ(r.results.back().state.status, LioStatus::Tracking);
  EXPECT_LT(r.results.back().state.p_world_body_m.norm(), 0.02);  // re-initialised where the rig stands
  EXPECT_TRUE(r.results.back().state.stationary);
}

TEST(Estimator, WaitsForImuAndSaysSo) {
  LioConfig c = test_config();
  c.motion_model = MotionModel::kImu;  // auto would run LiDAR-only (LidarOnlyTest)
  c.max_queued_scans = 3;
  Estimator est(c, test::run_T_imu_lidar());
  const auto planes = test::box_room({-5, -4, 0}, {6, 5, 3.5});
  test::LidarSimConfig lidar;
  const std::vector<Scan> scans = test::simulate_scans(planes, wander, 0.0, 1.0, lidar);
  std::vector<ScanResult> out;
  for (const Scan& s : scans) {
    est.add_scan(s);
    for (ScanResult& r : est.process()) out.push_back(std::move(r));
  }
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.back().state.status, LioStatus::Initialising);
  EXPECT_NE(out.back().state.detail.find("waiting for IMU"), std::string::npos) << out.back().state.detail;
  EXPECT_EQ(est.latest().status, LioStatus::Initialising);
}

TEST(Estimator, StationaryFlagFollowsTheMotion) {
  const auto planes = test::box_room({-5, -4, 0}, {6, 5, 3.5});
  Estimator est(test_config(), test::run_T_imu_lidar());
  const RunOutput r = run(est, wander, planes, 5.0);
  bool still_seen = false, moving_seen = false;
  for (const ScanResult& res : r.results) {
    const double t = double(res.state.stamp_ns) * 1e-9;
    if (res.state.status != LioStatus::Tracking) continue;
    if (t > 3.0) {
      EXPECT_FALSE(res.state.stationary) << "t = " << t;
      moving_seen = true;
    } else if (t < 1.45) {
      EXPECT_TRUE(res.state.stationary) << "t = " << t;
      still_seen = true;
    }
  }
  EXPECT_TRUE(still_seen);
  EXPECT_TRUE(moving_seen);
}

TEST(LioConfig, DefaultsValidateAndBadValuesAreNamed) {
  for (const char* model : {"avia", "mid70", "horizon"}) EXPECT_NO_THROW(lio_defaults_for(model).validate("lio"));
  EXPECT_THROW(lio_defaults_for("velodyne"), std::invalid_argument);
  LioConfig c;
  c.point_to_plane_sigma_m = -1;
  try {
    c.validate("lio");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lio.point_to_plane_sigma_m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Estimator(c, Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_STREQ(to_string(LioStatus::Degenerate), "degenerate");
}

}  // namespace
}  // namespace thermolio::lio

namespace thermolio::lio {
namespace {

TEST(Estimator, OnlineExtrinsicMovesTowardsTheTrueOne) {
  // Started from an extrinsic 3.6 cm and 1 deg off: the rotation converges (the room's planes see it at every
  // range); the translation needs more rotational excitation than 8 s of this wander give, so it is only
  // required not to run away; the trajectory stays within 5 cm.
  const auto planes = test::box_room({-5, -4, 0}, {6, 5, 3.5});
  LioConfig c = test_config();
  c.estimate_extrinsic = true;
  const Eigen::Isometry3d truth_T_imu_lidar = test::run_T_imu_lidar();
  Eigen::Isometry3d wrong = truth_T_imu_lidar;
  wrong.translation() += Eigen::Vector3d(0.03, -0.02, 0.0);
  wrong.linear() = Eigen::AngleAxisd(M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Estimator est(c, wrong);
  const RunOutput r = run(est, wander, planes, 9.0);
  const LioState last = r.results.back().state;
  ASSERT_EQ(last.status, LioStatus::Tracking) << last.detail;
  const double t_before = (wrong.translation() - truth_T_imu_lidar.translation()).norm();
  const double t_after = (last.T_imu_lidar.translation() - truth_T_imu_lidar.translation()).norm();
  const double r_after =
      Eigen::AngleAxisd(last.T_imu_lidar.linear() * truth_T_imu_lidar.linear().transpose()).angle();
  EXPECT_LT(t_after, 1.5 * t_before) << last.T_imu_lidar.translation().transpose();
  EXPECT_LT(r_after, 0.3 * M_PI / 180);
  const Eigen::Isometry3d truth = truth_in_estimator_world(wander, double(last.stamp_ns) * 1e-9);
  EXPECT_LT((last.p_world_body_m - truth.translation()).norm(), 0.05);
}

}  // namespace
}  // namespace thermolio::lio

namespace thermolio::lio {
namespace {

TEST(Estimator, ImuWithoutLidarKeepsTheBufferBounded) {
  // Initialised and tracking, then the LiDAR stops for 30 s while the IMU goes on: the state coasts on the
  // IMU (the rig is still, so it stays put) and the buffer holds a few seconds, not 30.
  const auto planes = test::box_room({-5, -4, 0}, {6, 5, 3.5});
  Estimator est(test_config(), test::run_T_imu_lidar());
  const test::PoseFunction still = [](double) { return wander(0); };
  const RunOutput r = run(est, still, planes, 3.0);
  ASSERT_EQ(r.results.back().state.status, LioStatus::Tracking);
  for (int64_t t = 3'100'000'000; t <= 33'000'000'000; t += kImuPeriodNs) est.add_imu(test::exact_imu(still, double(t) * 1e-9, t));
  EXPECT_LT(est.stats().imu_buffered, 200u * 4);
  const LioState now = est.latest();
  EXPECT_EQ(now.stamp_ns, 33'000'000'000);
  // 30 s on the IMU alone with the biases 3 s of tracking estimated: an accelerometer bias error e drifts
  // e t^2 / 2 (0.02 m/s^2: 9 m); a gravity or sign error would be kilometres.
  EXPECT_TRUE(now.p_world_body_m.allFinite());
  EXPECT_LT(now.p_world_body_m.norm(), 20.0);
}

}  // namespace
}  // namespace thermolio::lio
