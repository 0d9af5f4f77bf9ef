#include "daemon/lio/LioConfigKeys.hpp"

#include <string>

namespace thermolio::daemon {

LioIntegerKeys LioIntegerKeys::of(const lio::LioConfig& c) {
  LioIntegerKeys n;
  n.map_max_points_per_voxel = c.map.max_points_per_voxel;
  n.map_search_neighbourhood = c.map.search_neighbourhood;
  n.min_points_per_scan = c.min_points_per_scan;
  n.plane_neighbours = c.plane_neighbours;
  n.max_iterations = c.max_iterations;
  n.diverge_min_residuals = c.diverge_min_residuals;
  n.diverge_max_poor_scans = c.diverge_max_poor_scans;
  n.max_queued_scans = c.max_queued_scans;
  return n;
}

void LioIntegerKeys::write(lio::LioConfig& c) const {
  // The schema's ranges keep every value inside int.
  c.map.max_points_per_voxel = static_cast<int>(map_max_points_per_voxel);
  c.map.search_neighbourhood = static_cast<int>(map_search_neighbourhood);
  c.min_points_per_scan = static_cast<int>(min_points_per_scan);
  c.plane_neighbours = static_cast<int>(plane_neighbours);
  c.max_iterations = static_cast<int>(max_iterations);
  c.diverge_min_residuals = static_cast<int>(diverge_min_residuals);
  c.diverge_max_poor_scans = static_cast<int>(diverge_max_poor_scans);
  c.max_queued_scans = static_cast<int>(max_queued_scans);
}

void add_lio_estimator_keys(config::ConfigSchema& s, lio::LioConfig& c, LioIntegerKeys& n) {
  constexpr double kTiny = 1e-12;  // "positive" for the schema; LioConfig::validate has the finer rules
  constexpr double kBig = 1e9;

  // ---- scan assembly (common/lio/ScanAssemblerConfig.hpp)
  s.add_double("lio.scan.scan_period_s", &c.scan.scan_period_s, 0.001, 10.0,
               "LiDAR scan period, seconds: packets are cut into scans at multiples of it on the host clock (0.1: "
               "10 Hz scans)");
  s.add_double("lio.scan.min_range_m", &c.scan.min_range_m, 0.0, 1000.0,
               "Returns closer than this, metres, are dropped (the rig itself, the operator)");
  s.add_double("lio.scan.max_range_m", &c.scan.max_range_m, kTiny, 10000.0,
               "Returns farther than this, metres, are dropped; above lio.scan.min_range_m");
  s.add_bool("lio.scan.first_return_only", &c.scan.first_return_only,
             "Dual-return data types: keep only the first (strongest) return");
  s.add_double("lio.scan.backward_jump_reset_s", &c.scan.backward_jump_reset_s, 0.001, 3600.0,
               "A packet this much (s) before the last scan handed out is a host clock step back: the assembler "
               "starts over; at least lio.scan.scan_period_s");

  // ---- map (common/lio/VoxelMap.hpp)
  s.add_double("lio.map.voxel_size_m", &c.map.voxel_size_m, 0.01, 100.0, "Cell size of the voxel-hash map, metres");
  s.add_int("lio.map.max_points_per_voxel", &n.map_max_points_per_voxel, 1, 256,
            "Map points a voxel holds at most (bounded density; each voxel reserves 12 B per point)");
  s.add_double("lio.map.min_point_spacing_m", &c.map.min_point_spacing_m, 0.0, 100.0,
               "A new point closer than this (m) to one already in its voxel is not added; at most voxel_size_m");
  s.add_double("lio.map.window_radius_m", &c.map.window_radius_m, kTiny, 1e6,
               "Voxels farther than this (m) from the rig are dropped: the local map follows the rig (memory bound)");
  s.add_int("lio.map.search_neighbourhood", &n.map_search_neighbourhood, 1, 27,
            "Voxels searched for nearest neighbours: 1 (own), 7 (faces), 19 (edges) or 27 (all)");
  s.add_double("lio.map.recentre_min_travel_m", &c.map.recentre_min_travel_m, 0.0, 1e6,
               "The map window is swept once the rig moved this far (m) since the last sweep; 0: every scan");

  // ---- scan preprocessing
  s.add_double("lio.downsample_leaf_m", &c.downsample_leaf_m, 0.0, 100.0,
               "Voxel-grid leaf (m) the scan is downsampled with before the update; 0: no downsampling");
  s.add_int("lio.min_points_per_scan", &n.min_points_per_scan, 3, 1'000'000,
            "A scan with fewer downsampled points is not used for an update");

  // ---- IMU model
  s.add_double("lio.gyro_noise_density_rad_s_sqrt_hz", &c.gyro_noise_density_rad_s_sqrt_hz, kTiny, kBig,
               "Gyroscope white noise density, rad/s/sqrt(Hz)");
  s.add_double("lio.acc_noise_density_m_s2_sqrt_hz", &c.acc_noise_density_m_s2_sqrt_hz, kTiny, kBig,
               "Accelerometer white noise density, m/s^2/sqrt(Hz)");
  s.add_double("lio.gyro_bias_walk_rad_s2_sqrt_hz", &c.gyro_bias_walk_rad_s2_sqrt_hz, kTiny, kBig,
               "Gyroscope bias random walk, rad/s^2/sqrt(Hz)");
  s.add_double("lio.acc_bias_walk_m_s3_sqrt_hz", &c.acc_bias_walk_m_s3_sqrt_hz, kTiny, kBig,
               "Accelerometer bias random walk, m/s^3/sqrt(Hz)");
  s.add_double("lio.imu_max_gap_s", &c.imu_max_gap_s, kTiny, 3600.0,
               "A longer gap between IMU samples (s) is counted and reported; propagation bridges it");

  // ---- initialisation
  s.add_double("lio.init_duration_s", &c.init_duration_s, 0.05, 60.0,
               "Static IMU time (s) needed to initialise gravity and gyro bias before tracking starts");
  s.add_double("lio.init_max_gyro_std_rad_s", &c.init_max_gyro_std_rad_s, kTiny, kBig,
               "Initialisation waits while the per-axis std of the angular rate (rad/s) is above this (moving)");
  s.add_double("lio.init_max_acc_std_m_s2", &c.init_max_acc_std_m_s2, kTiny, kBig,
               "Initialisation waits while the per-axis std of the specific force (m/s^2) is above this (moving)");
  s.add_double("lio.init_max_gyro_change_rad_s", &c.init_max_gyro_change_rad_s, kTiny, kBig,
               "Initialisation waits while the mean angular rate (rad/s) of the window's newer half differs from "
               "the older half's by more than this on an axis (a smooth start of motion)");
  s.add_double("lio.init_max_acc_change_m_s2", &c.init_max_acc_change_m_s2, kTiny, kBig,
               "Initialisation waits while the mean specific force (m/s^2) of the window's newer half differs "
               "from the older half's by more than this on an axis");
  s.add_double("lio.init_gravity_min_m_s2", &c.init_gravity_min_m_s2, 1.0, 20.0,
               "A mean specific force below this (m/s^2) during initialisation: not at rest or a bad IMU");
  s.add_double("lio.init_gravity_max_m_s2", &c.init_gravity_max_m_s2, 1.0, 20.0,
               "A mean specific force above this (m/s^2) during initialisation: not at rest or a bad IMU");
  s.add_double("lio.init_rotation_sigma_rad", &c.init_rotation_sigma_rad, kTiny, kBig,
               "Initial 1-sigma of the rotation error after initialisation, rad");
  s.add_double("lio.init_velocity_sigma_m_s", &c.init_velocity_sigma_m_s, kTiny, kBig,
               "Initial 1-sigma of the velocity error, m/s");
  s.add_double("lio.init_gyro_bias_sigma_rad_s", &c.init_gyro_bias_sigma_rad_s, kTiny, kBig,
               "Initial 1-sigma of the gyroscope bias, rad/s");
  s.add_double("lio.init_acc_bias_sigma_m_s2", &c.init_acc_bias_sigma_m_s2, kTiny, kBig,
               "Initial 1-sigma of the accelerometer bias, m/s^2");
  s.add_double("lio.init_gravity_sigma_m_s2", &c.init_gravity_sigma_m_s2, kTiny, kBig,
               "Initial 1-sigma of the gravity vector, m/s^2");

  // ---- extrinsic
  s.add_bool("lio.estimate_extrinsic", &c.estimate_extrinsic,
             "Estimate the LiDAR-IMU extrinsic online (false: the rig file's T_imu_lidar is taken as exact)");
  s.add_double("lio.extrinsic_rotation_sigma_rad", &c.extrinsic_rotation_sigma_rad, kTiny, kBig,
               "Prior 1-sigma of the extrinsic rotation when estimated, rad");
  s.add_double("lio.extrinsic_translation_sigma_m", &c.extrinsic_translation_sigma_m, kTiny, kBig,
               "Prior 1-sigma of the extrinsic translation when estimated, m");

  // ---- iterated update
  s.add_int("lio.plane_neighbours", &n.plane_neighbours, 3, 64, "Nearest map points a plane is fitted to, per scan point");
  s.add_double("lio.plane_max_neighbour_distance_m", &c.plane_max_neighbour_distance_m, kTiny, kBig,
               "The farthest of those neighbours beyond this (m): no plane for that point");
  s.add_double("lio.plane_fit_max_distance_m", &c.plane_fit_max_distance_m, kTiny, kBig,
               "A neighbour farther than this (m) from the fitted plane: the patch is not planar, no residual");
  s.add_double("lio.plane_min_score", &c.plane_min_score, 0.0, 1.0,
               "Outlier rejection: FAST-LIO's score 1 - 0.9 |r| / sqrt(|p|) must exceed this (0 .. 1)");
  s.add_double("lio.point_to_plane_sigma_m", &c.point_to_plane_sigma_m, kTiny, kBig,
               "Measurement noise of one point-to-plane residual, m (range noise + plane fit)");
  s.add_int("lio.max_iterations", &n.max_iterations, 1, 50, "Iterated EKF iterations per scan at most");
  s.add_double("lio.convergence_rotation_rad", &c.convergence_rotation_rad, kTiny, kBig,
               "Converged when the rotation increment (rad) is below this (and the translation's below its own)");
  s.add_double("lio.convergence_translation_m", &c.convergence_translation_m, kTiny, kBig,
               "Converged when the translation increment (m) is below this (and the rotation's below its own)");
  s.add_double("lio.reassociate_rotation_rad", &c.reassociate_rotation_rad, kTiny, kBig,
               "Nearest neighbours are searched again once an iterate rotated this far (rad) since the last search");
  s.add_double("lio.reassociate_translation_m", &c.reassociate_translation_m, kTiny, kBig,
               "Nearest neighbours are searched again once an iterate moved this far (m) since the last search");

  // ---- degeneracy and divergence
  s.add_double("lio.degenerate_min_eigenvalue", &c.degenerate_min_eigenvalue, 0.0, 1.0,
               "Smallest normalised eigenvalue (0 .. 1) of the pose information below which a direction is not "
               "updated and the status is DEGENERATE (a wall-only view, a long corridor)");
  s.add_double("lio.diverge_max_speed_m_s", &c.diverge_max_speed_m_s, kTiny, kBig,
               "An estimated speed above this (m/s) is divergence: DIVERGED, then re-initialisation");
  s.add_double("lio.diverge_max_gyro_bias_rad_s", &c.diverge_max_gyro_bias_rad_s, kTiny, kBig,
               "A gyroscope bias estimate above this (rad/s) is divergence");
  s.add_double("lio.diverge_max_acc_bias_m_s2", &c.diverge_max_acc_bias_m_s2, kTiny, kBig,
               "An accelerometer bias estimate above this (m/s^2) is divergence");
  s.add_int("lio.diverge_min_residuals", &n.diverge_min_residuals, 0, 1'000'000,
            "A scan with fewer valid residuals is a poor scan (see lio.diverge_max_poor_scans)");
  s.add_int("lio.diverge_max_poor_scans", &n.diverge_max_poor_scans, 1, 1'000'000,
            "This many poor scans in a row is divergence");

  // ---- stationary flag
  s.add_double("lio.stationary_window_s", &c.stationary_window_s, 0.05, 10.0,
               "IMU window (s) of the zero-velocity (stationary) test");
  s.add_double("lio.stationary_max_gyro_std_rad_s", &c.stationary_max_gyro_std_rad_s, kTiny, kBig,
               "Stationary only while the per-axis std of the angular rate (rad/s) is below this");
  s.add_double("lio.stationary_max_acc_std_m_s2", &c.stationary_max_acc_std_m_s2, kTiny, kBig,
               "Stationary only while the per-axis std of the specific force (m/s^2) is below this");
  s.add_double("lio.stationary_max_speed_m_s", &c.stationary_max_speed_m_s, kTiny, kBig,
               "Stationary only while the estimated speed (m/s) is below this");
  s.add_double("lio.stationary_max_rate_rad_s", &c.stationary_max_rate_rad_s, kTiny, kBig,
               "Stationary only while the bias-corrected mean angular rate (rad/s) is below this (a turn on the spot "
               "is motion)");
  s.add_double("lio.stationary_exit_factor", &c.stationary_exit_factor, 1.0, 100.0,
               "Hysteresis: the flag clears only once a measure exceeds its threshold times this");

  s.add_int("lio.max_queued_scans", &n.max_queued_scans, 1, 10000,
            "Scans waiting for IMU coverage beyond this are dropped, oldest first (counted)");
}

}  // namespace thermolio::daemon
