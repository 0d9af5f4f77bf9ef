#include "common/lio/ConstantVelocity.hpp"

#include <algorithm>
#include <cmath>

namespace thermolio::lio {
namespace {

// 1-sigma of the pinned blocks: small enough that they stay zero, large enough that P stays well conditioned.
constexpr double kPinnedSigma = 1e-4;
// The first scan defines the world: its pose is exact.
constexpr double kStartPoseSigma = 1e-3;

}  // namespace

ImuNoise constant_velocity_noise(const LioConfig& c) {
  ImuNoise n;
  n.gyro_noise_density_rad_s_sqrt_hz = 0;  // the rotation follows the angular rate alone
  n.acc_noise_density_m_s2_sqrt_hz = c.cv_velocity_walk_m_s2_sqrt_hz;
  n.gyro_bias_walk_rad_s2_sqrt_hz = c.cv_angular_rate_walk_rad_s2_sqrt_hz;
  n.acc_bias_walk_m_s3_sqrt_hz = 0;  // no acceleration: constant velocity
  return n;
}

void constant_velocity_start(const LioConfig& c, NavState& x, ErrorCovariance& P) {
  const Eigen::Matrix3d R_il = x.R_il;
  const Eigen::Vector3d t_il = x.t_il;
  x = NavState{};
  x.g.setZero();
  x.R_il = R_il;
  x.t_il = t_il;
  const auto sq = [](double v) { return v * v; };
  P.setZero();
  P.diagonal().segment<3>(err::kRot).setConstant(sq(kStartPoseSigma));
  P.diagonal().segment<3>(err::kPos).setConstant(sq(kStartPoseSigma));
  P.diagonal().segment<3>(err::kVel).setConstant(sq(c.cv_init_velocity_sigma_m_s));
  P.diagonal().segment<3>(err::kBg).setConstant(sq(c.cv_init_angular_rate_sigma_rad_s));
  P.diagonal().segment<3>(err::kBa).setConstant(sq(kPinnedSigma));
  P.diagonal().segment<3>(err::kGrav).setConstant(sq(kPinnedSigma));
  if (c.estimate_extrinsic) {
    // Without an IMU the "body" is only a frame fixed to the LiDAR: its extrinsic is not observable.
    P.diagonal().segment<3>(err::kExtRot).setConstant(sq(kPinnedSigma));
    P.diagonal().segment<3>(err::kExtPos).setConstant(sq(kPinnedSigma));
  }
}

void propagate_constant_velocity(NavState& x, ErrorCovariance& P, int64_t from_ns, int64_t to_ns,
                                 double step_s, const ImuNoise& noise, std::vector<ImuPose>* track) {
  const ImuInput zero{};  // the virtual IMU
  const auto pose_of = [&x](int64_t t) {
    return ImuPose{t, x.R, x.p, x.v, angular_rate(x), x.R * -x.ba + x.g};
  };
  if (to_ns <= from_ns) {
    if (track) track->push_back(pose_of(from_ns));
    return;
  }
  const int64_t step_ns = std::max<int64_t>(1, std::llround(step_s * 1e9));
  const int64_t steps = (to_ns - from_ns + step_ns - 1) / step_ns;
  int64_t t = from_ns;
  ImuPose pose;
  for (int64_t k = 1; k <= steps; ++k) {
    const int64_t end = k == steps ? to_ns : from_ns + k * step_ns;
    const double dt = double(end - t) * 1e-9;
    pose = pose_of(t);
    if (track) track->push_back(pose);
    propagate_covariance(P, x, zero, dt, noise);
    x = propagate_state(x, zero, dt);
    t = end;
  }
  if (track) track->push_back({to_ns, x.R, x.p, x.v, pose.omega_body_rad_s, pose.acc_world_m_s2});
}

void constant_velocity_track_ending_at(const NavState& x, int64_t from_ns, int64_t to_ns, double step_s,
                                       std::vector<ImuPose>& track) {
  track.clear();
  const Eigen::Vector3d w = angular_rate(x);
  const Eigen::Vector3d a = x.R * -x.ba + x.g;  // zero: pinned
  const auto pose_at = [&](int64_t t) {
    const double back_s = double(to_ns - t) * 1e-9;
    return ImuPose{t, x.R * so3_exp(-w * back_s), x.p - x.v * back_s, x.v, w, a};
  };
  const int64_t step_ns = std::max<int64_t>(1, std::llround(step_s * 1e9));
  for (int64_t t = from_ns; t < to_ns; t += step_ns) track.push_back(pose_at(t));
  track.push_back({to_ns, x.R, x.p, x.v, w, a});
}

}  // namespace thermolio::lio
