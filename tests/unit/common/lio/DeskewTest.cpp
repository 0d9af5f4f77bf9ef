// Motion undistortion of a synthetic scan of a known scene (a box room) under known motion (1.2 m/s and
// 60 deg/s): every point deskewed to the scan end and put into the world with the end pose lies on the room's
// surface; without deskewing the same points miss it by centimetres (the test can fail).
#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticRig.hpp"
#include "common/lio/Deskew.hpp"
#include "common/lio/ImuIntegration.hpp"

namespace thermolio::lio {
namespace {

double distance_to_room(const std::vector<test::ScenePlane>& planes, const Eigen::Vector3d& w) {
  double best = 1e9;
  for (const auto& p : planes) best = std::min(best, std::abs(p.normal.dot(w) + p.offset));
  return best;
}

TEST(Deskew, PointsDeskewedWithTheImuTrackLieOnTheScene) {
  const auto planes = test::box_room({-6, -5, 0}, {7, 4, 4});
  const test::PoseFunction pose = [](double t) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = (Eigen::AngleAxisd(M_PI / 3 * t, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX())).toRotationMatrix();
    T.translation() = Eigen::Vector3d(1.2 * t, 0.3 * t * t, 1.5);
    return T;
  };
  test::LidarSimConfig lidar;
  lidar.T_imu_lidar.translation() = Eigen::Vector3d(0.05, 0.02, -0.03);
  lidar.T_imu_lidar.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  const std::vector<Scan> scans = test::simulate_scans(planes, pose, 1.0, 1.1, lidar);
  ASSERT_EQ(scans.size(), 1u);
  const Scan& scan = scans[0];
  ASSERT_GT(scan.points.size(), 1500u);

  // The exact IMU at 200 Hz and the state at the scan start (true), propagated through the scan.
  ImuBuffer imu;
  for (int64_t t = 900'000'000; t <= 1'200'000'000; t += 5'000'000) imu.add(test::exact_imu(pose, double(t) * 1e-9, t));
  NavState x;
  const Eigen::Isometry3d T0 = pose(1.0);
  x.R = T0.linear();
  x.p = T0.translation();
  x.v = Eigen::Vector3d(1.2, 0.6 * 1.0, 0);
  x.g = {0, 0, -9.81};
  ErrorCovariance P = ErrorCovariance::Identity();
  std::vector<ImuPose> track;
  propagate_through(x, P, scan.start_ns, scan.end_ns, imu, ImuNoise{1e-3, 1e-2, 1e-4, 1e-3}, &track);
  // The propagated end pose is the true one (exact IMU, trapezoid steps).
  const Eigen::Isometry3d T_end = pose(1.1);
  EXPECT_LT((x.p - T_end.translation()).norm(), 1e-4);
  EXPECT_LT(so3_log(T_end.linear().transpose() * x.R).norm(), 1e-5);

  std::vector<Eigen::Vector3f> deskewed;
  const Eigen::Matrix3d R_il = lidar.T_imu_lidar.linear();
  const Eigen::Vector3d t_il = lidar.T_imu_lidar.translation();
  deskew_to_end(scan.points, track, R_il, t_il, deskewed);
  ASSERT_EQ(deskewed.size(), scan.points.size());
  const Eigen::Isometry3d T_wl_end = T_end * lidar.T_imu_lidar;
  double worst = 0, worst_raw = 0;
  for (std::size_t i = 0; i < deskewed.size(); ++i) {
    worst = std::max(worst, distance_to_room(planes, T_wl_end * deskewed[i].cast<double>()));
    worst_raw = std::max(worst_raw, distance_to_room(planes, T_wl_end * scan.points[i].position_m.cast<double>()));
  }
  EXPECT_LT(worst, 1e-3);      // float storage and the IMU's O(dt^2) steps
  EXPECT_GT(worst_raw, 0.05);  // the distortion deskewing removes: up to 12 cm of travel and 6 deg of turn

  // pose_at agrees with the true trajectory mid-scan.
  const BodyPose mid = pose_at(track, 1'050'000'000);
  EXPECT_LT((mid.p - pose(1.05).translation()).norm(), 1e-4);
}

}  // namespace
}  // namespace thermolio::lio
