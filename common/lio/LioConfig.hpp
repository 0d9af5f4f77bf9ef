#pragma once
// Every tunable of the LIO estimator, with units in the names and documented defaults. The defaults are
// those of lio_defaults_for("avia"); lio_defaults_for("mid70") changes what differs for a Mid-70 with an
// external IMU of the same (BMI088) class.
#include <string>
#include <string_view>

#include "common/lio/ScanAssemblerConfig.hpp"
#include "common/lio/VoxelMap.hpp"

namespace thermolio::lio {

struct LioConfig {
  ScanAssemblerConfig scan;  // packets -> 10 Hz scans
  VoxelMapConfig map;        // the iVox-like local map

  // ---- scan preprocessing
  double downsample_leaf_m = 0.5;      // voxel filter of the scan before the update (FAST-LIO's 0.5 m)
  int min_points_per_scan = 50;        // fewer downsampled points: the scan is not used for an update
  // The map takes the scan through a finer filter than the update (0: every point): local planes then come
  // from points a few cm apart instead of a leaf apart, which matters on small structure (window reveals,
  // steps) and for the first scan, which alone makes the map. The map's own density bound still applies.
  double map_insert_leaf_m = 0.2;

  // ---- IMU model (continuous densities; the BMI088's datasheet values times ~5 for unmodelled effects:
  // vibration, the constant-input step, scale errors). Gyro 0.014 deg/s/sqrt(Hz), acc 175 ug/sqrt(Hz) typ.
  double gyro_noise_density_rad_s_sqrt_hz = 1.2e-3;
  double acc_noise_density_m_s2_sqrt_hz = 1.0e-2;
  double gyro_bias_walk_rad_s2_sqrt_hz = 1.0e-4;
  double acc_bias_walk_m_s3_sqrt_hz = 1.0e-3;
  double imu_max_gap_s = 0.1;          // a longer gap between IMU samples is reported (propagation bridges it)

  // ---- initialisation from a static period
  double init_duration_s = 1.0;        // static IMU needed before tracking starts
  double init_max_gyro_std_rad_s = 0.05;  // per-axis std of the rate above this: moving, keep waiting
  double init_max_acc_std_m_s2 = 0.3;     // per-axis std of the specific force above this: moving
  // A rig that starts moving smoothly (a walk accelerating from rest) stays under the std limits; the change
  // of the mean between the window's two halves shows it. At the defaults' IMU noise a half-window mean
  // has a std of ~0.0012 rad/s and ~0.01 m/s^2, so these are > 10 sigma of noise and below a walk's start.
  double init_max_gyro_change_rad_s = 0.02;  // per-axis |mean(second half) - mean(first half)| of the rate
  double init_max_acc_change_m_s2 = 0.1;     // the same for the specific force
  double init_gravity_min_m_s2 = 9.0;     // a mean specific force outside this range: not at rest / bad IMU
  double init_gravity_max_m_s2 = 10.6;
  // Initial 1-sigma of the error state after initialisation.
  double init_rotation_sigma_rad = 0.01;
  double init_velocity_sigma_m_s = 0.05;
  double init_gyro_bias_sigma_rad_s = 0.01;
  double init_acc_bias_sigma_m_s2 = 0.05;
  // Loose on purpose: a hand-held "static" start is rarely static (a walk that starts at once, a wobble), so
  // the initial gravity direction can be off by a degree or two; the filter re-tilts gravity (world roll and
  // pitch) from the LiDAR instead of explaining the tilt with a wrong accelerometer bias.
  double init_gravity_sigma_m_s2 = 0.2;

  // ---- LiDAR-IMU extrinsic online (off: T_imu_lidar is taken as exact)
  bool estimate_extrinsic = false;
  double extrinsic_rotation_sigma_rad = 0.02;
  double extrinsic_translation_sigma_m = 0.02;

  // ---- iterated update (point-to-plane)
  int plane_neighbours = 5;                 // k nearest map points per scan point
  double plane_max_neighbour_distance_m = 1.5;  // the k-th neighbour farther than this: no plane
  double plane_fit_max_distance_m = 0.1;    // a neighbour farther than this from the fitted plane: not planar
  double plane_min_score = 0.9;             // FAST-LIO's s = 1 - 0.9 |r| / sqrt(|p|) must exceed this
  double point_to_plane_sigma_m = 0.03;     // measurement noise of one residual (range noise + plane fit)
  int max_iterations = 4;                   // IEKF iterations per scan (FAST-LIO's 4)
  double convergence_rotation_rad = 1e-4;   // increment below both: converged
  double convergence_translation_m = 1e-3;
  double reassociate_rotation_rad = 0.005;  // iterate moved more than this since the last neighbour search:
  double reassociate_translation_m = 0.05;  //   search again (else planes are kept, residuals recomputed)

  // ---- degeneracy: eigenvalues of the pose information (rotation scaled by the mean range, per residual)
  // Below: that direction is not updated, status Degenerate. A single plane gives ~1e-5 (noise only); a view
  // of a deck underside with a pier edge ~5e-4 and that pier still fixes the yaw: remapping it away costs
  // accuracy (fast-turns drift 0.22 -> 0.35 % at 1e-3), hence this low value.
  double degenerate_min_eigenvalue = 0.0003;

  // ---- divergence -> Diverged and re-initialisation
  double diverge_max_speed_m_s = 10;       // a handheld rig does not move faster
  double diverge_max_gyro_bias_rad_s = 0.2;
  double diverge_max_acc_bias_m_s2 = 2.0;
  int diverge_min_residuals = 30;          // fewer valid residuals than this in a scan is a poor scan ...
  int diverge_max_poor_scans = 20;         // ... and this many in a row is divergence (2 s at 10 Hz)

  // ---- zero-velocity (stationary) flag, with hysteresis
  double stationary_window_s = 0.5;          // IMU window of the test
  double stationary_max_gyro_std_rad_s = 0.01;
  double stationary_max_acc_std_m_s2 = 0.05;
  double stationary_max_speed_m_s = 0.05;    // estimated speed
  double stationary_max_rate_rad_s = 0.02;   // mean rate minus the gyro bias (a turn on the spot moves)
  double stationary_exit_factor = 2.0;       // leave only once a measure exceeds its threshold times this

  int max_queued_scans = 20;   // scans waiting for IMU beyond this are dropped (oldest first), counted

  // Throws std::invalid_argument naming `where`.<key>, its value and what is allowed.
  void validate(const std::string& where) const;
};

// The defaults for a Livox model: "avia" (240 000 pts/s, built-in BMI088 at 200 Hz), "mid70" (100 000 pts/s,
// circular 70.4 deg FoV, external IMU of the same class) or "horizon" (as the Avia). Throws
// std::invalid_argument for another name.
LioConfig lio_defaults_for(std::string_view lidar_model);

}  // namespace thermolio::lio
