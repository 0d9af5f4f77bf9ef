#pragma once
// The zero-velocity flag (for the fixed-view dense mode): stationary when, over the last window_s of IMU,
// the rate and specific force are steady, the mean rate (bias removed) is near zero and the estimated speed
// is low. Hysteresis: it is entered when every measure is under its threshold and left only when one
// exceeds its threshold times exit_factor, so the flag does not flicker on the noise.
#include "common/lio/ImuWindow.hpp"

namespace thermolio::lio {

struct StationaryDetectorConfig {
  double window_s = 0.5;
  double max_gyro_std_rad_s = 0.01;
  double max_acc_std_m_s2 = 0.05;
  double max_speed_m_s = 0.05;
  double max_rate_rad_s = 0.02;
  double exit_factor = 2.0;
};

class StationaryDetector {
 public:
  explicit StationaryDetector(StationaryDetectorConfig config) : config_(config), window_(config.window_s) {}
  void add_imu(const ImuSample& s) { window_.add(s); }
  // Re-evaluates the flag with the current estimates; returns it.
  bool update(double speed_m_s, const Eigen::Vector3d& gyro_bias_rad_s);
  bool stationary() const { return stationary_; }
  void reset() {
    window_.clear();
    stationary_ = false;
  }

 private:
  StationaryDetectorConfig config_;
  ImuWindow window_;
  bool stationary_ = false;
};

}  // namespace thermolio::lio
