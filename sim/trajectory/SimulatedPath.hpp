#pragma once
// The true motion of the rig in a simulation, as a smooth function of time built from a trajectory file.
// A path (a pose at any instant, with exact derivatives), not a trajectory in the sense of the daemon and
// thermolio-analyze (a list of stamped poses, such as an estimate or the TUM truth written from this path).
//
// The body frame is the IMU frame (x forward, y left, z up): trajectory.tum records it, the IMU measures
// it, and the LiDAR and camera poses follow through the rig's extrinsics:
//   T_world_lidar = T_world_body * T_imu_lidar,   T_world_cam = T_world_lidar * T_cam_lidar^-1.
//
// Construction (see sim/trajectories/README.md for the file format):
//   planned path   quintic Hermite splines (C2) through the waypoints for x, y, z, yaw and pitch; knot
//                  velocities from the neighbouring chords, zero at stops and at both ends; the time of
//                  every piece stretched until the planned speed, acceleration and turn rate keep the
//                  limits of MotionConfig (the turn-rate budget already leaves room for the jitter).
//   gait (walk)    vertical bob at the step frequency and lateral sway at half of it, faded in and out
//                  with the planned horizontal speed v as v^2 / (v^2 + (0.3 m/s)^2).
//   jitter         BandLimitedNoise on x, y, z, roll, pitch, yaw (seeded; goes on past the end), scaled by
//                  start_hold_jitter_scale during the start hold and ramped to full over the first second
//                  of motion (a C2 smootherstep, so the derivatives stay exact).
//   start hold     the splines' time axis starts at start_hold_s; before it the planned pose is the first
//                  waypoint's, with zero derivatives.
//   attitude       R_world_body = Rz(yaw) Ry(pitch) Rx(roll); positive pitch looks down.
// Every derivative is exact (Jet arithmetic), so velocity, acceleration and angular velocity are the time
// derivatives of the pose, and the specific force is what an ideal IMU on the body would measure.
#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "sim/trajectory/BandLimitedNoise.hpp"
#include "sim/trajectory/QuinticSpline.hpp"
#include "sim/trajectory/TrajectoryConfig.hpp"

namespace thermolio::sim {

struct TrajectorySample {
  double t_s = 0.0;
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  Eigen::Vector3d velocity_world_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_world_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_body_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration_body_rad_s2 = Eigen::Vector3d::Zero();
  // What an ideal accelerometer at the body (IMU) origin reads: R_world_body^T (a - g), g = (0, 0, -9.80665).
  // At rest it points up: (0, 0, +9.80665) for a level body.
  Eigen::Vector3d specific_force_body_m_s2 = Eigen::Vector3d::Zero();
};

// The motion of a point rigidly fixed to the body at r_body_m (body axes), e.g. a sensor mounted off the
// IMU: its world position, velocity and acceleration, and the specific force an accelerometer there would
// read in body axes (adds the centripetal and angular-acceleration terms to the body's).
struct RigidPointMotion {
  Eigen::Vector3d position_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_world_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_world_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d specific_force_body_m_s2 = Eigen::Vector3d::Zero();
};
RigidPointMotion motion_of_point(const TrajectorySample& sample, const Eigen::Vector3d& r_body_m);

// Where the shipped trajectory files are: $THERMOLIO_TRAJECTORY_DIR if set, else this source tree's
// sim/trajectories.
std::string default_trajectory_directory();

class SimulatedPath {
 public:
  // Plans the motion. Throws config::ConfigError(config.source, key, why) when the waypoints cannot be
  // followed within the limits (e.g. jitter alone exceeds the turn-rate budget) or a loop does not close.
  explicit SimulatedPath(const TrajectoryConfig& config);
  static SimulatedPath load_file(const std::string& path);
  // <directory>/<name>.yaml (e.g. directory = default_trajectory_directory()); a name holding '/' or ending
  // in ".yaml" is returned as it is (a path).
  static std::string file_for_name(const std::string& name, const std::string& directory);

  // The state at time t_s (seconds since the start of the run; any finite value: before 0 the start pose,
  // past the end per after_end).
  TrajectorySample at(double t_s) const;
  // The pose alone (the same as at(t_s).T_world_body, somewhat cheaper).
  Eigen::Isometry3d pose_at(double t_s) const;

  // End of the planned motion (the last knot, start_hold_s included), and the nominal length: max(path,
  // duration_s of the file).
  double path_duration_s() const { return path_end_s_; }
  double duration_s() const { return duration_s_; }
  double start_time_of_day_h() const { return config_.start_time_of_day_h; }
  // Local time of day at t_s, in hours in [0, 24).
  double time_of_day_h(double t_s) const;
  const TrajectoryConfig& config() const { return config_; }

  // Knot times of the planned path (arrival and departure at each waypoint; the first is start_hold_s), for
  // tests and plots.
  const std::vector<double>& knot_times_s() const { return knot_times_s_; }
  // Upper bound of the jitter's contribution to |angular velocity| (rad/s) and to |acceleration| (m/s^2);
  // the gait's acceleration bound is added to the latter for walk.
  double jitter_turn_rate_bound_rad_s() const { return jitter_turn_rate_bound_rad_s_; }
  double disturbance_accel_bound_m_s2() const { return disturbance_accel_bound_m_s2_; }

 private:
  struct Knot;
  struct Jets {
    Jet x, y, z, roll, pitch, yaw;
  };
  void plan();
  void build_splines(const std::vector<Knot>& knots, const std::vector<double>& durations);
  Jets jets_at(double t_s) const;
  Jet jitter_scale_at(double t_s) const;

  TrajectoryConfig config_;
  QuinticSpline x_, y_, z_, yaw_, pitch_;
  BandLimitedNoise jitter_[6];  // x, y, z, roll, pitch, yaw
  double gait_phase_vertical_rad_ = 0.0;
  double gait_phase_lateral_rad_ = 0.0;
  std::vector<double> knot_times_s_;
  double path_end_s_ = 0.0;  // start_hold_s + plan_end_s_
  double plan_end_s_ = 0.0;  // last knot of the splines (their time axis starts when the hold ends)
  double duration_s_ = 0.0;
  double loop_yaw_advance_rad_ = 0.0;
  double jitter_turn_rate_bound_rad_s_ = 0.0;
  double disturbance_accel_bound_m_s2_ = 0.0;
};

}  // namespace thermolio::sim
