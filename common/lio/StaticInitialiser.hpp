#pragma once
// Initialisation from a short static period (FAST-LIO's IMU_init, with a motion test it lacks): once the IMU
// window spans init_duration_s with the rate and specific force steady (per-axis std under thresholds, and
// the means of the window's two halves within a change limit, which catches a smooth start of motion),
//   gravity magnitude = |mean specific force|, gyro bias = mean rate,
//   R_world_body = Ry(pitch) Rx(roll) from the specific force's direction (yaw 0: the world's x is the body's
//   heading at init), gravity_world = (0, 0, -magnitude), origin at the body.
// The accelerometer bias is left at 0: at rest it cannot be told from a tilt (the filter estimates it once
// the rig turns).
#include <optional>
#include <string>

#include <Eigen/Core>

#include "common/lio/ImuWindow.hpp"
#include "common/lio/LioTypes.hpp"

namespace thermolio::lio {

struct StaticInitialiserConfig {
  double duration_s = 1.0;
  double max_gyro_std_rad_s = 0.05;
  double max_acc_std_m_s2 = 0.3;
  double gravity_min_m_s2 = 9.0;
  double gravity_max_m_s2 = 10.6;
  double max_gyro_change_rad_s = 0.02;  // between the means of the window's two halves
  double max_acc_change_m_s2 = 0.1;
};

struct StaticInitialisation {
  int64_t stamp_ns = 0;  // the newest sample of the static window: the state's time
  Eigen::Matrix3d R_world_body = Eigen::Matrix3d::Identity();
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity_world_m_s2{0, 0, -9.81};
};

// R = Ry(pitch) Rx(roll) with R * specific_force parallel to +z (yaw 0).
Eigen::Matrix3d gravity_aligned_rotation(const Eigen::Vector3d& specific_force_body);

class StaticInitialiser {
 public:
  explicit StaticInitialiser(StaticInitialiserConfig config);
  // Adds a sample; returns the initialisation once the window is complete and static.
  std::optional<StaticInitialisation> add(const ImuSample& s);
  // Why it is still waiting: collecting (how long so far), moving (which measure exceeds what), or a
  // specific force whose magnitude is not gravity's.
  const std::string& detail() const { return detail_; }
  void reset();

 private:
  StaticInitialiserConfig config_;
  ImuWindow window_;
  std::string detail_ = "waiting for IMU";
};

}  // namespace thermolio::lio
