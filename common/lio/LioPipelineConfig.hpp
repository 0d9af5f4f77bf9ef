#pragma once
// What lio::LioPipeline runs with (common/lio/LioPipeline.hpp): the estimator's keys and the pipeline's own
// (lio.reset_after_gap_s), declared here (common/config/Key.hpp) and read by the daemon as lio.*, and the
// rig's T_imu_lidar, which the daemon sets from the rig file.
#include <Eigen/Geometry>
#include <string>

#include "common/config/Key.hpp"
#include "common/lio/LioConfig.hpp"

namespace thermolio::lio {

struct LioPipelineConfig {
  double reset_after_gap_s = config::key(
      &reset_after_gap_s, "reset_after_gap_s", 0.5, {0.0, 3600.0},
      "An IMU gap (or a host clock step back) longer than this, seconds, re-initialises the LIO; 0: never");
  // The estimator and its scans' period (lio.max_iterations, lio.scan.*, lio.map.*, ...).
  LioConfig lio = config::group(&lio, "");
  // Not keys.
  Eigen::Isometry3d T_imu_lidar = Eigen::Isometry3d::Identity();  // from the rig file
  // Consecutive Diverged results after which the pipeline resets the estimator (which re-initialises by
  // itself after each one: three in a row means that does not help).
  int reset_after_diverged_scans = 3;

  // The keys' checks and the estimator's rules across keys; throws config::KeyRefused naming
  // `where`.<key>, std::invalid_argument for a non-finite T_imu_lidar.
  void validate(const std::string& where = "lio") const;
};

}  // namespace thermolio::lio
