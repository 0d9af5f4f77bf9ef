#pragma once
// Checks shared by the trajectory tests: derivatives against finite differences of the pose, and limits.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "sim/trajectory/SimulatedPath.hpp"

namespace thermolio::sim::test {

constexpr double kGravity = 9.80665;

// A walk through four waypoints (a look-at, a dwell, a turn with pitch): the base the tests add keys or
// waypoints to.
inline const std::string kFourWaypointWalkYaml = R"(
kind: walk
start_time_of_day: "09:00"
seed: 3
waypoints:
  - {position: [0, 0], look_at: [10, 5, 5]}
  - {position: [6, 1]}
  - {position: [10, 6], dwell_s: 0.5}
  - {position: [4, 6], yaw_deg: 200, pitch_deg: 10}
)";

// Central differences of the pose (step h) against the analytic derivatives at time t.
inline void expect_consistent_derivatives(const SimulatedPath& trajectory, double t, double h = 1e-5) {
  const TrajectorySample s = trajectory.at(t);
  const TrajectorySample p = trajectory.at(t + h), m = trajectory.at(t - h);
  const Eigen::Vector3d v_fd = (p.T_world_body.translation() - m.T_world_body.translation()) / (2 * h);
  EXPECT_LT((v_fd - s.velocity_world_m_s).norm(), 1e-6) << "velocity at t = " << t;
  const Eigen::Vector3d a_fd = (p.velocity_world_m_s - m.velocity_world_m_s) / (2 * h);
  EXPECT_LT((a_fd - s.acceleration_world_m_s2).norm(), 2e-4) << "acceleration at t = " << t;
  // Body angular velocity: the rotation from R(t - h) to R(t + h), expressed in the body frame.
  const Eigen::AngleAxisd delta(m.T_world_body.linear().transpose() * p.T_world_body.linear());
  const Eigen::Vector3d w_fd = delta.angle() * delta.axis() / (2 * h);
  EXPECT_LT((w_fd - s.angular_velocity_body_rad_s).norm(), 1e-6) << "angular velocity at t = " << t;
  const Eigen::Vector3d alpha_fd = (p.angular_velocity_body_rad_s - m.angular_velocity_body_rad_s) / (2 * h);
  EXPECT_LT((alpha_fd - s.angular_acceleration_body_rad_s2).norm(), 2e-4)
      << "angular acceleration at t = " << t;
  // The specific force an ideal IMU reads, from the finite-difference acceleration.
  const Eigen::Vector3d f_fd = s.T_world_body.linear().transpose() * (a_fd + Eigen::Vector3d(0, 0, kGravity));
  EXPECT_LT((f_fd - s.specific_force_body_m_s2).norm(), 2e-4) << "specific force at t = " << t;
  EXPECT_TRUE(s.T_world_body.isApprox(trajectory.pose_at(t), 1e-15));
}

struct MotionExtremes {
  double speed_m_s = 0, accel_m_s2 = 0, turn_rate_deg_s = 0;
  Eigen::Vector3d min_position = Eigen::Vector3d::Constant(1e9);
  Eigen::Vector3d max_position = Eigen::Vector3d::Constant(-1e9);
};

inline MotionExtremes extremes(const SimulatedPath& trajectory, double t0, double t1, double step_s = 0.005) {
  MotionExtremes e;
  for (double t = t0; t <= t1; t += step_s) {
    const TrajectorySample s = trajectory.at(t);
    e.speed_m_s = std::max(e.speed_m_s, s.velocity_world_m_s.norm());
    e.accel_m_s2 = std::max(e.accel_m_s2, s.acceleration_world_m_s2.norm());
    e.turn_rate_deg_s = std::max(e.turn_rate_deg_s, s.angular_velocity_body_rad_s.norm() * 180.0 / M_PI);
    e.min_position = e.min_position.cwiseMin(s.T_world_body.translation());
    e.max_position = e.max_position.cwiseMax(s.T_world_body.translation());
  }
  return e;
}

}  // namespace thermolio::sim::test
