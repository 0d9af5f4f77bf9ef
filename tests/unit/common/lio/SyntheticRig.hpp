#pragma once
// An independent, analytic world for the estimator's tests: a scene of infinite planes or a closed box room
// (ray casting in closed form), a smooth body trajectory given as a function of time, the exact IMU it
// implies (angular rate and specific force by central differences of the pose), and LiDAR scans from a
// rosette-like pattern cast from the LiDAR pose at each point's own time.
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Geometry>

#include "common/lio/LioTypes.hpp"

namespace thermolio::lio::test {

struct ScenePlane {
  Eigen::Vector3d normal;  // unit
  double offset;           // normal.dot(x) + offset = 0
};

// The planes of an axis-aligned box [lo, hi] with normals pointing inward, plus optional extra planes.
std::vector<ScenePlane> box_room(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

// Nearest hit (range in metres) of the ray o + t d (|d| = 1) with the planes, if any within max_range_m;
// for a closed room the nearest positive hit is the room's surface.
double cast(const std::vector<ScenePlane>& planes, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
            double max_range_m);

using PoseFunction = std::function<Eigen::Isometry3d(double t_s)>;  // T_world_body(t)

// The exact IMU of the trajectory (gravity -9.81 z): rate and specific force in the body frame.
ImuSample exact_imu(const PoseFunction& pose, double t_s, int64_t stamp_ns);

struct LidarSimConfig {
  double points_per_s = 20000;
  double half_fov_rad = 0.6;        // the rosette's half extent in azimuth and elevation
  double range_noise_m = 0.0;
  double max_range_m = 100;
  Eigen::Isometry3d T_imu_lidar = Eigen::Isometry3d::Identity();
  unsigned seed = 1;
};

// The runs of the estimator's and the pipeline's tests: a 200 Hz IMU, the LiDAR mounted with an offset and
// no rotation, its rosette widened to +-57 deg (the side walls too).
inline constexpr int64_t kImuPeriodNs = 5'000'000;
// Their wander: static for 1.5 s (initialisation), then smooth bumps a (1 - cos(w s))^2 of s = t - 1.5 (zero
// velocity and acceleration where they start). The position of the wander, and one bump (for the tests' own
// rotations).
Eigen::Vector3d wander_position(double t_s);
double wander_bump(double t_s, double a, double w);
Eigen::Isometry3d run_T_imu_lidar();
LidarSimConfig run_lidar(double range_noise_m = 0.01);

// Scans of 100 ms covering [t0, t1), LiDAR frame points with host stamps (ns since 0).
std::vector<Scan> simulate_scans(const std::vector<ScenePlane>& planes, const PoseFunction& pose, double t0_s,
                                 double t1_s, const LidarSimConfig& config);

}  // namespace thermolio::lio::test
