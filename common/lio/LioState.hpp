#pragma once
// What the estimator reports: its status (1:1 with the IDL's LioStatus), the state at an instant and the
// result of one scan.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace thermolio::lio {

enum class LioStatus { NotStarted, Initialising, Tracking, Degenerate, Diverged };
const char* to_string(LioStatus status);

// Which motion model predicts the state between scans (LioConfig::motion_model; auto decides once the first
// IMU sample or lio.no_imu_after_s of scans without one arrived).
enum class LioMode { Undecided, LidarInertial, LidarOnlyConstantVelocity };
// "undecided", "LiDAR-inertial", "LiDAR-only (constant velocity)": what the status detail shows.
const char* to_string(LioMode mode);

struct LioState {
  int64_t stamp_ns = 0;
  Eigen::Quaterniond R_world_body{1, 0, 0, 0};
  Eigen::Vector3d p_world_body_m{0, 0, 0};
  Eigen::Vector3d v_world_m_s{0, 0, 0};
  // LiDAR-only: biases 0 and gravity (0, 0, 0): not observed without an IMU.
  Eigen::Vector3d gyro_bias_rad_s{0, 0, 0}, acc_bias_m_s2{0, 0, 0}, gravity_world_m_s2{0, 0, -9.81};
  // [rotation (rad, world-frame tangent: R = Exp(dtheta) R_hat), position (m)]
  Eigen::Matrix<double, 6, 6> covariance_rot_pos = Eigen::Matrix<double, 6, 6>::Identity();
  LioStatus status = LioStatus::NotStarted;
  LioMode mode = LioMode::Undecided;
  bool stationary = false;
  std::string detail;  // human-readable: why initialising / degenerate / diverged
  // The LiDAR -> IMU extrinsic in use (estimated when LioConfig::estimate_extrinsic).
  Eigen::Isometry3d T_imu_lidar = Eigen::Isometry3d::Identity();
};

// One IMU-rate pose of the body over a scan, for consumers that need the pose at another instant than the
// scan end (the fusion interpolates the camera pose at each thermal frame's exposure).
struct TimedBodyPose {
  int64_t stamp_ns = 0;
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_world_body_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_body_rad_s = Eigen::Vector3d::Zero();  // bias-corrected gyro
};

struct ScanResult {
  LioState state;                               // at scan.end_ns, after the update
  std::vector<Eigen::Vector3f> world_points_m;  // every (not downsampled) point deskewed to scan end, world
  std::vector<float> intensity;                 // same length
  std::vector<float> point_time_s;              // point time minus scan end (<= 0)
  int iterations = 0;
  int residuals = 0;                            // valid point-to-plane residuals of the last iteration
  int downsampled_points = 0;
  double processing_ms = 0;
  double min_information_eigenvalue = 0;        // of the pose part of H^T R^-1 H (1/rad^2, 1/m^2 mixed)
  // The smallest eigenvalue of the normalised pose information (per residual, rotation scaled by the mean
  // range: dimensionless, 0 .. 1) that the degeneracy test compares with degenerate_min_eigenvalue.
  double normalised_min_eigenvalue = 0;
  bool map_seeded = false;                      // this scan started the map (first scan after init)
  // The IMU-propagated poses across the scan (previous scan end .. this scan end, IMU rate), moved rigidly so
  // that the last one is the updated state: the trajectory the deskew used, consistent with the update.
  // Empty when the scan was not tracked.
  std::vector<TimedBodyPose> body_track;
};

}  // namespace thermolio::lio
