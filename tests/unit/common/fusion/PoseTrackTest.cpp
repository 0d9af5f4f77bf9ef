// PoseTrack against an analytic motion: constant body rate about a fixed axis (slerp is exact for it),
// constant velocity (lerp is exact), linearly changing angular rate; bounds, ordering, ageing, clear().
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "common/fusion/PoseTrack.hpp"

namespace thermolio::fusion {
namespace {

const Eigen::Vector3d kOmega(0.3, -0.8, 1.1);  // rad/s, body frame
const Eigen::Vector3d kVelocity(1.5, -0.4, 0.2);
const Eigen::Quaterniond kQ0(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
const Eigen::Vector3d kP0(10, -3, 1.5);
constexpr int64_t kT0 = 1'700'000'000'000'000'000;

// q(t) = q0 Exp(omega t), p(t) = p0 + v t, omega_body(t) = omega + t * (0.1, 0.2, -0.3).
lio::TimedBodyPose truth(int64_t stamp_ns) {
  const double t = static_cast<double>(stamp_ns - kT0) * 1e-9;
  lio::TimedBodyPose p;
  p.stamp_ns = stamp_ns;
  const Eigen::Vector3d rot = kOmega * t;
  p.q_world_body = kQ0 * Eigen::Quaterniond(Eigen::AngleAxisd(rot.norm(), rot.normalized()));
  p.p_world_body_m = kP0 + kVelocity * t;
  p.omega_body_rad_s = kOmega + t * Eigen::Vector3d(0.1, 0.2, -0.3);
  return p;
}

std::vector<lio::TimedBodyPose> track(int64_t from_ns, int64_t to_ns, int64_t step_ns) {
  std::vector<lio::TimedBodyPose> poses;
  for (int64_t t = from_ns; t <= to_ns; t += step_ns) poses.push_back(truth(t));
  return poses;
}

TEST(PoseTrack, InterpolatesConstantRateMotionExactly) {
  PoseTrack pt;
  const auto poses = track(kT0 + 1'000'000, kT0 + 2'000'000'000, 5'000'000);  // 200 Hz, 2 s
  pt.add(poses);
  ASSERT_EQ(pt.size(), poses.size());
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int64_t> stamp(pt.first_ns(), pt.last_ns());
  double worst_angle = 0, worst_position = 0, worst_omega = 0;
  for (int k = 0; k < 2000; ++k) {
    const int64_t t = stamp(rng);
    const auto T = pt.T_world_body(t);
    const auto w = pt.omega_body_rad_s(t);
    ASSERT_TRUE(T && w);
    const auto expected = truth(t);
    const Eigen::Quaterniond q(T->linear());
    worst_angle = std::max(worst_angle, q.angularDistance(expected.q_world_body));
    worst_position = std::max(worst_position, (T->translation() - expected.p_world_body_m).norm());
    worst_omega = std::max(worst_omega, (*w - expected.omega_body_rad_s).norm());
  }
  EXPECT_LT(worst_angle, 1e-9);
  EXPECT_LT(worst_position, 1e-9);
  EXPECT_LT(worst_omega, 1e-9);
  // At the samples themselves.
  for (const auto& p : {poses.front(), poses[17], poses.back()}) {
    const auto T = pt.T_world_body(p.stamp_ns);
    ASSERT_TRUE(T);
    EXPECT_LT(Eigen::Quaterniond(T->linear()).angularDistance(p.q_world_body), 1e-12);
    EXPECT_LT((T->translation() - p.p_world_body_m).norm(), 1e-12);
  }
}

TEST(PoseTrack, ShortestArcAcrossQuaternionSignFlip) {
  PoseTrack pt;
  auto a = truth(kT0), b = truth(kT0 + 10'000'000);
  b.q_world_body.coeffs() *= -1.0;  // same rotation, opposite sign
  pt.add(a);
  pt.add(b);
  const auto T = pt.T_world_body(kT0 + 5'000'000);
  ASSERT_TRUE(T);
  EXPECT_LT(Eigen::Quaterniond(T->linear()).angularDistance(truth(kT0 + 5'000'000).q_world_body), 1e-9);
}

TEST(PoseTrack, OutsideTheTrackIsNullopt) {
  PoseTrack pt;
  EXPECT_FALSE(pt.T_world_body(kT0));
  EXPECT_FALSE(pt.omega_body_rad_s(kT0));
  EXPECT_TRUE(pt.empty());
  pt.add(track(kT0, kT0 + 100'000'000, 5'000'000));
  EXPECT_FALSE(pt.T_world_body(kT0 - 1));
  EXPECT_FALSE(pt.T_world_body(kT0 + 100'000'001));
  EXPECT_FALSE(pt.omega_body_rad_s(kT0 + 100'000'001));
  EXPECT_TRUE(pt.T_world_body(kT0));
  EXPECT_TRUE(pt.T_world_body(kT0 + 100'000'000));
}

TEST(PoseTrack, IgnoresOlderOrEqualStampsAndAgesOut) {
  PoseTrack pt(1.0);
  pt.add(track(kT0, kT0 + 500'000'000, 5'000'000));
  const std::size_t n = pt.size();
  // An overlapping track (the LIO's scans share their boundary pose) adds only the newer poses.
  pt.add(track(kT0 + 400'000'000, kT0 + 600'000'000, 5'000'000));
  EXPECT_EQ(pt.size(), n + 20);
  EXPECT_EQ(pt.last_ns(), kT0 + 600'000'000);
  // A different pose at an already-covered stamp must not replace the stored one.
  auto wrong = truth(kT0 + 300'000'000);
  wrong.p_world_body_m += Eigen::Vector3d(5, 5, 5);
  pt.add(wrong);
  EXPECT_LT(
      (pt.T_world_body(kT0 + 300'000'000)->translation() - truth(kT0 + 300'000'000).p_world_body_m).norm(),
      1e-12);
  // Ageing: after 3 s of poses only the last 1 s remains.
  pt.add(track(kT0 + 605'000'000, kT0 + 3'000'000'000, 5'000'000));
  EXPECT_EQ(pt.last_ns(), kT0 + 3'000'000'000);
  EXPECT_GE(pt.first_ns(), kT0 + 2'000'000'000);
  EXPECT_LE(pt.first_ns(), kT0 + 2'005'000'000);
  EXPECT_FALSE(pt.T_world_body(kT0 + 1'000'000'000));
  pt.clear();
  EXPECT_TRUE(pt.empty());
  EXPECT_EQ(pt.size(), 0u);
  // After clear() (new world frame) an older stamp is accepted again.
  pt.add(truth(kT0));
  EXPECT_EQ(pt.size(), 1u);
  EXPECT_TRUE(pt.T_world_body(kT0));
  EXPECT_FALSE(pt.T_world_body(kT0 + 1));
}

TEST(PoseTrack, RejectsBadInput) {
  EXPECT_THROW(PoseTrack(0.0), std::invalid_argument);
  EXPECT_THROW(PoseTrack(std::nan("")), std::invalid_argument);
  PoseTrack pt;
  auto bad = truth(kT0);
  bad.p_world_body_m.x() = std::nan("");
  EXPECT_THROW(pt.add(bad), std::invalid_argument);
  bad = truth(kT0);
  bad.q_world_body.coeffs().setZero();
  EXPECT_THROW(pt.add(bad), std::invalid_argument);
  EXPECT_TRUE(pt.empty());
  // A non-unit quaternion is normalised.
  auto scaled = truth(kT0);
  scaled.q_world_body.coeffs() *= 3.0;
  pt.add(scaled);
  EXPECT_NEAR(Eigen::Quaterniond(pt.T_world_body(kT0)->linear()).angularDistance(truth(kT0).q_world_body),
              0.0, 1e-12);
}

}  // namespace
}  // namespace thermolio::fusion
