#pragma once
// Every tunable of the LIO estimator, with units in the names and documented defaults. The defaults are
// those of lio_defaults_for("avia"); lio_defaults_for("mid70") changes what differs for a Mid-70 with an
// external IMU of the same (BMI088) class.
#include <string>
#include <string_view>

#include "common/config/Key.hpp"
#include "common/lio/ScanAssemblerConfig.hpp"
#include "common/lio/VoxelMap.hpp"

namespace thermolio::lio {

// What drives the filter's prediction (and the deskew) between scans.
//   imu: the IMU (LiDAR-inertial; waits for a static IMU period, waits for IMU samples for ever);
//   constant_velocity: no IMU (a Livox Mid-70 on its own): the body keeps its velocity and angular rate, both
//     random walks the LiDAR updates (ConstantVelocity.hpp); IMU samples are ignored;
//   auto: the IMU once a sample arrives; constant velocity when none did within lio.no_imu_after_s of the
//     first scan (the paper's Mid-70 rig has no IMU).
enum class MotionModel { kAuto, kImu, kConstantVelocity };

struct LioConfig {
  ScanAssemblerConfig scan = config::group(&scan, "scan");  // packets -> 10 Hz scans
  VoxelMapConfig map = config::group(&map, "map");          // the iVox-like local map

  // ---- scan preprocessing
  // voxel filter of the scan before the update (FAST-LIO's 0.5 m)
  double downsample_leaf_m =
      config::key(&downsample_leaf_m, "downsample_leaf_m", 0.5, {0.0, 100.0},
                  "Voxel-grid leaf (m) the scan is downsampled with before the update; 0: no downsampling");
  int min_points_per_scan = config::key(&min_points_per_scan, "min_points_per_scan", 50, {3, 1'000'000},
                                        "A scan with fewer downsampled points is not used for an update");
  // The map takes the scan through a finer filter than the update (0: every point): local planes then come
  // from points a few cm apart instead of a leaf apart, which matters on small structure (window reveals,
  // steps) and for the first scan, which alone makes the map. The map's own density bound still applies.
  double map_insert_leaf_m =
      config::key(&map_insert_leaf_m, "map_insert_leaf_m", 0.2, config::non_negative,
                  "Voxel-grid leaf (m) the scan is filtered with before it is inserted into the map (finer "
                  "than lio.downsample_leaf_m); 0: every point");

  // ---- IMU model (continuous densities; the BMI088's datasheet values times ~5 for unmodelled effects:
  // vibration, the constant-input step, scale errors). Gyro 0.014 deg/s/sqrt(Hz), acc 175 ug/sqrt(Hz) typ.
  double gyro_noise_density_rad_s_sqrt_hz =
      config::key(&gyro_noise_density_rad_s_sqrt_hz, "gyro_noise_density_rad_s_sqrt_hz", 1.2e-3,
                  config::positive, "Gyroscope white noise density, rad/s/sqrt(Hz)");
  double acc_noise_density_m_s2_sqrt_hz =
      config::key(&acc_noise_density_m_s2_sqrt_hz, "acc_noise_density_m_s2_sqrt_hz", 1.0e-2, config::positive,
                  "Accelerometer white noise density, m/s^2/sqrt(Hz)");
  double gyro_bias_walk_rad_s2_sqrt_hz =
      config::key(&gyro_bias_walk_rad_s2_sqrt_hz, "gyro_bias_walk_rad_s2_sqrt_hz", 1.0e-4, config::positive,
                  "Gyroscope bias random walk, rad/s^2/sqrt(Hz)");
  double acc_bias_walk_m_s3_sqrt_hz =
      config::key(&acc_bias_walk_m_s3_sqrt_hz, "acc_bias_walk_m_s3_sqrt_hz", 1.0e-3, config::positive,
                  "Accelerometer bias random walk, m/s^3/sqrt(Hz)");
  double imu_max_gap_s =
      config::key(&imu_max_gap_s, "imu_max_gap_s", 0.1, {config::positive, 3600.0},
                  "A longer gap between IMU samples (s) is counted and reported; propagation bridges it");

  // ---- motion model: with the IMU or LiDAR-only (constant velocity)
  MotionModel motion_model = config::key(
      &motion_model, "motion_model", MotionModel::kAuto,
      {{MotionModel::kAuto, "auto"}, {MotionModel::kImu, "imu"}, {MotionModel::kConstantVelocity, "constant_velocity"}},
      "What predicts the motion between scans: imu (LiDAR-inertial), constant_velocity (LiDAR-only, no IMU), "
      "auto (the IMU when samples arrive, constant velocity when none did within lio.no_imu_after_s)");
  // Scans wait for the decision (at most lio.max_queued_scans of them), then the first one starts the map.
  double no_imu_after_s =
      config::key(&no_imu_after_s, "no_imu_after_s", 1.0, {0.0, 60.0},
                  "lio.motion_model auto: LiDAR-only once scans span this long (s, scan time) without an IMU "
                  "sample; below lio.max_queued_scans scan periods");
  // A walk changes its velocity by ~0.1-0.3 m/s and its angular rate by ~0.1-0.5 rad/s within a 0.1 s scan
  // (gait, turns): random walks of 1 per sqrt(s) give a prior sigma of ~0.3 per scan, loose enough that the
  // LiDAR decides and tight enough that the prediction starts the update near the answer.
  double cv_velocity_walk_m_s2_sqrt_hz =
      config::key(&cv_velocity_walk_m_s2_sqrt_hz, "cv_velocity_walk_m_s2_sqrt_hz", 1.0, config::positive,
                  "LiDAR-only: random walk of the velocity, m/s^2/sqrt(Hz) (how fast the rig may change speed)");
  double cv_angular_rate_walk_rad_s2_sqrt_hz =
      config::key(&cv_angular_rate_walk_rad_s2_sqrt_hz, "cv_angular_rate_walk_rad_s2_sqrt_hz", 1.0,
                  config::positive,
                  "LiDAR-only: random walk of the angular rate, rad/s^2/sqrt(Hz) (how fast the rig may change "
                  "its turn rate)");
  // The rig may already move when the LiDAR starts: the first update finds the velocity.
  double cv_init_velocity_sigma_m_s =
      config::key(&cv_init_velocity_sigma_m_s, "cv_init_velocity_sigma_m_s", 0.5, config::positive,
                  "LiDAR-only: initial 1-sigma of the velocity (m/s; the first scan's motion is unknown)");
  double cv_init_angular_rate_sigma_rad_s =
      config::key(&cv_init_angular_rate_sigma_rad_s, "cv_init_angular_rate_sigma_rad_s", 0.5, config::positive,
                  "LiDAR-only: initial 1-sigma of the angular rate, rad/s");
  // The deskew used the predicted twist; the update corrects it, and a scan deskewed with a wrong twist pulls
  // the update towards that twist (an oscillation at the gait's frequency on a walk). Each further pass
  // deskews with the updated twist and updates again from the same prediction (Point-LIO avoids it by
  // updating per point).
  int cv_deskew_passes = config::key(&cv_deskew_passes, "cv_deskew_passes", 2, {1, 4},
                                     "LiDAR-only: deskew-and-update passes per scan (each further pass deskews "
                                     "with the twist the previous one estimated); 1: the prediction's only");
  double cv_step_s = config::key(&cv_step_s, "cv_step_s", 0.01, {1e-4, 1.0},
                                 "LiDAR-only: step (s) of the predicted pose track the deskew and the fusion read");

  // ---- initialisation from a static period
  double init_duration_s =
      config::key(&init_duration_s, "init_duration_s", 1.0, {0.05, 60.0},
                  "Static IMU time (s) needed to initialise gravity and gyro bias before tracking starts");
  double init_max_gyro_std_rad_s = config::key(
      &init_max_gyro_std_rad_s, "init_max_gyro_std_rad_s", 0.05, config::positive,
      "Initialisation waits while the per-axis std of the angular rate (rad/s) is above this (moving)");
  double init_max_acc_std_m_s2 = config::key(
      &init_max_acc_std_m_s2, "init_max_acc_std_m_s2", 0.3, config::positive,
      "Initialisation waits while the per-axis std of the specific force (m/s^2) is above this (moving)");
  // A rig that starts moving smoothly (a walk accelerating from rest) stays under the std limits; the change
  // of the mean between the window's two halves shows it. At the defaults' IMU noise a half-window mean
  // has a std of ~0.0012 rad/s and ~0.01 m/s^2, so these are > 10 sigma of noise and below a walk's start.
  double init_max_gyro_change_rad_s =
      config::key(&init_max_gyro_change_rad_s, "init_max_gyro_change_rad_s", 0.02, config::positive,
                  "Initialisation waits while the mean angular rate (rad/s) of the window's newer half "
                  "differs from the older half's by more than this on an axis (a smooth start of motion)");
  double init_max_acc_change_m_s2 =
      config::key(&init_max_acc_change_m_s2, "init_max_acc_change_m_s2", 0.1, config::positive,
                  "Initialisation waits while the mean specific force (m/s^2) of the window's newer half "
                  "differs from the older half's by more than this on an axis");
  double init_gravity_min_m_s2 =
      config::key(&init_gravity_min_m_s2, "init_gravity_min_m_s2", 9.0, {1.0, 20.0},
                  "A mean specific force below this (m/s^2) during initialisation: not at rest or a bad IMU");
  double init_gravity_max_m_s2 =
      config::key(&init_gravity_max_m_s2, "init_gravity_max_m_s2", 10.6, {1.0, 20.0},
                  "A mean specific force above this (m/s^2) during initialisation: not at rest or a bad IMU");
  // Initial 1-sigma of the error state after initialisation.
  double init_rotation_sigma_rad =
      config::key(&init_rotation_sigma_rad, "init_rotation_sigma_rad", 0.01, config::positive,
                  "Initial 1-sigma of the rotation error after initialisation, rad");
  double init_velocity_sigma_m_s =
      config::key(&init_velocity_sigma_m_s, "init_velocity_sigma_m_s", 0.05, config::positive,
                  "Initial 1-sigma of the velocity error, m/s");
  double init_gyro_bias_sigma_rad_s =
      config::key(&init_gyro_bias_sigma_rad_s, "init_gyro_bias_sigma_rad_s", 0.01, config::positive,
                  "Initial 1-sigma of the gyroscope bias, rad/s");
  double init_acc_bias_sigma_m_s2 =
      config::key(&init_acc_bias_sigma_m_s2, "init_acc_bias_sigma_m_s2", 0.05, config::positive,
                  "Initial 1-sigma of the accelerometer bias, m/s^2");
  // Loose on purpose: a hand-held "static" start is rarely static (a walk that starts at once, a wobble), so
  // the initial gravity direction can be off by a degree or two; the filter re-tilts gravity (world roll and
  // pitch) from the LiDAR instead of explaining the tilt with a wrong accelerometer bias.
  double init_gravity_sigma_m_s2 =
      config::key(&init_gravity_sigma_m_s2, "init_gravity_sigma_m_s2", 0.2, config::positive,
                  "Initial 1-sigma of the gravity vector, m/s^2");

  // ---- LiDAR-IMU extrinsic online (off: T_imu_lidar is taken as exact)
  bool estimate_extrinsic = config::key(
      &estimate_extrinsic, "estimate_extrinsic", false,
      "Estimate the LiDAR-IMU extrinsic online (false: the rig file's T_imu_lidar is taken as exact)");
  double extrinsic_rotation_sigma_rad =
      config::key(&extrinsic_rotation_sigma_rad, "extrinsic_rotation_sigma_rad", 0.02, config::positive,
                  "Prior 1-sigma of the extrinsic rotation when estimated, rad");
  double extrinsic_translation_sigma_m =
      config::key(&extrinsic_translation_sigma_m, "extrinsic_translation_sigma_m", 0.02, config::positive,
                  "Prior 1-sigma of the extrinsic translation when estimated, m");

  // ---- iterated update (point-to-plane)
  int plane_neighbours =
      config::key(&plane_neighbours, "plane_neighbours", 5, {3, static_cast<int>(VoxelMap::kMaxNeighbours)},
                  "Nearest map points a plane is fitted to, per scan point");
  double plane_max_neighbour_distance_m =
      config::key(&plane_max_neighbour_distance_m, "plane_max_neighbour_distance_m", 1.5, config::positive,
                  "The farthest of those neighbours beyond this (m): no plane for that point");
  double plane_fit_max_distance_m = config::key(
      &plane_fit_max_distance_m, "plane_fit_max_distance_m", 0.1, config::positive,
      "A neighbour farther than this (m) from the fitted plane: the patch is not planar, no residual");
  // FAST-LIO's s = 1 - 0.9 |r| / sqrt(|p|) must exceed this
  double plane_min_score =
      config::key(&plane_min_score, "plane_min_score", 0.9, {0.0, 1.0},
                  "Outlier rejection: FAST-LIO's score 1 - 0.9 |r| / sqrt(|p|) must exceed this (0 .. 1)");
  double point_to_plane_sigma_m =
      config::key(&point_to_plane_sigma_m, "point_to_plane_sigma_m", 0.03, config::positive,
                  "Measurement noise of one point-to-plane residual, m (range noise + plane fit)");
  // IEKF iterations per scan (FAST-LIO's 4)
  int max_iterations =
      config::key(&max_iterations, "max_iterations", 4, {1, 50}, "Iterated EKF iterations per scan at most");
  double convergence_rotation_rad = config::key(
      &convergence_rotation_rad, "convergence_rotation_rad", 1e-4, config::positive,
      "Converged when the rotation increment (rad) is below this (and the translation's below its own)");
  double convergence_translation_m = config::key(
      &convergence_translation_m, "convergence_translation_m", 1e-3, config::positive,
      "Converged when the translation increment (m) is below this (and the rotation's below its own)");
  // An iterate moved more than these since the last neighbour search: search again (else planes are kept,
  // residuals recomputed).
  double reassociate_rotation_rad = config::key(
      &reassociate_rotation_rad, "reassociate_rotation_rad", 0.005, config::positive,
      "Nearest neighbours are searched again once an iterate rotated this far (rad) since the last search");
  // search again (else planes are kept, residuals recomputed)
  double reassociate_translation_m = config::key(
      &reassociate_translation_m, "reassociate_translation_m", 0.05, config::positive,
      "Nearest neighbours are searched again once an iterate moved this far (m) since the last search");

  // ---- degeneracy: eigenvalues of the pose information (rotation scaled by the mean range, per residual)
  // Below: that direction is not updated, status Degenerate. A single plane gives ~1e-5 (noise only); a view
  // of a deck underside with a pier edge ~5e-4 and that pier still fixes the yaw: remapping it away costs
  // accuracy (fast-turns drift 0.22 -> 0.35 % at 1e-3), hence this low value.
  double degenerate_min_eigenvalue =
      config::key(&degenerate_min_eigenvalue, "degenerate_min_eigenvalue", 0.0003, {0.0, 1.0},
                  "Smallest normalised eigenvalue (0 .. 1) of the pose information below which a direction "
                  "is not updated and the status is DEGENERATE (a wall-only view, a long corridor)");

  // ---- divergence -> Diverged and re-initialisation
  // a handheld rig does not move faster
  double diverge_max_speed_m_s =
      config::key(&diverge_max_speed_m_s, "diverge_max_speed_m_s", 10, config::positive,
                  "An estimated speed above this (m/s) is divergence: DIVERGED, then re-initialisation");
  double diverge_max_gyro_bias_rad_s =
      config::key(&diverge_max_gyro_bias_rad_s, "diverge_max_gyro_bias_rad_s", 0.2, config::positive,
                  "A gyroscope bias estimate above this (rad/s) is divergence");
  double diverge_max_acc_bias_m_s2 =
      config::key(&diverge_max_acc_bias_m_s2, "diverge_max_acc_bias_m_s2", 2.0, config::positive,
                  "An accelerometer bias estimate above this (m/s^2) is divergence");
  int diverge_min_residuals =
      config::key(&diverge_min_residuals, "diverge_min_residuals", 30, {0, 1'000'000},
                  "A scan with fewer valid residuals is a poor scan (see lio.diverge_max_poor_scans)");
  // 20 poor scans in a row: 2 s at 10 Hz.
  int diverge_max_poor_scans = config::key(&diverge_max_poor_scans, "diverge_max_poor_scans", 20,
                                           {1, 1'000'000}, "This many poor scans in a row is divergence");

  // ---- zero-velocity (stationary) flag, with hysteresis
  double stationary_window_s = config::key(&stationary_window_s, "stationary_window_s", 0.5, {0.05, 10.0},
                                           "IMU window (s) of the zero-velocity (stationary) test");
  double stationary_max_gyro_std_rad_s =
      config::key(&stationary_max_gyro_std_rad_s, "stationary_max_gyro_std_rad_s", 0.01, config::positive,
                  "Stationary only while the per-axis std of the angular rate (rad/s) is below this");
  double stationary_max_acc_std_m_s2 =
      config::key(&stationary_max_acc_std_m_s2, "stationary_max_acc_std_m_s2", 0.05, config::positive,
                  "Stationary only while the per-axis std of the specific force (m/s^2) is below this");
  double stationary_max_speed_m_s =
      config::key(&stationary_max_speed_m_s, "stationary_max_speed_m_s", 0.05, config::positive,
                  "Stationary only while the estimated speed (m/s) is below this");
  double stationary_max_rate_rad_s =
      config::key(&stationary_max_rate_rad_s, "stationary_max_rate_rad_s", 0.02, config::positive,
                  "Stationary only while the bias-corrected mean angular rate (rad/s) is below this (a turn "
                  "on the spot is motion)");
  double stationary_exit_factor =
      config::key(&stationary_exit_factor, "stationary_exit_factor", 2.0, {1.0, 100.0},
                  "Hysteresis: the flag clears only once a measure exceeds its threshold times this");

  int max_queued_scans =
      config::key(&max_queued_scans, "max_queued_scans", 20, {1, 10000},
                  "Scans waiting for IMU coverage beyond this are dropped, oldest first (counted)");

  // The keys' own checks (config::validate_keys) and the rules across keys; throws config::KeyRefused
  // (an std::invalid_argument) naming `where`.<key>, its value and what is allowed.
  void validate(const std::string& where) const;
};

// The defaults for a Livox model: "avia" (240 000 pts/s, built-in BMI088 at 200 Hz), "mid70" (100 000 pts/s,
// circular 70.4 deg FoV, external IMU of the same class) or "horizon" (as the Avia). Throws
// std::invalid_argument for another name.
LioConfig lio_defaults_for(std::string_view lidar_model);

}  // namespace thermolio::lio
