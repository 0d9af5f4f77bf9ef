#pragma once
// Propagation over an interval of IMU samples (Eq. 14-15 applied step by step), keeping the pose at the
// start of every step: the track that motion undistortion (Deskew.hpp) reads point poses from.
#include <cstdint>
#include <vector>

#include "common/lio/ImuBuffer.hpp"
#include "common/lio/ImuPropagation.hpp"

namespace thermolio::lio {

// The body at the start of one propagation step and the motion held over the step (biases removed).
struct ImuPose {
  int64_t stamp_ns = 0;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_body_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc_world_m_s2 = Eigen::Vector3d::Zero();  // R (a_m - b_a) + g
};

// Propagates x and P from from_ns to to_ns in steps that end at every IMU sample between them (and at
// to_ns), each step with the mean of the interpolated measurements at its two ends (a trapezoid rule:
// second-order in the step). When `track` is given, one ImuPose per step start is appended, then the end
// pose (its motion that of the last step). from_ns >= to_ns leaves x and P unchanged (and appends x).
void propagate_through(NavState& x, ErrorCovariance& P, int64_t from_ns, int64_t to_ns, const ImuBuffer& imu,
                       const ImuNoise& noise, std::vector<ImuPose>* track);

}  // namespace thermolio::lio
