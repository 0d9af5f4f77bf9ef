#include "common/lio/StationaryDetector.hpp"

#include <algorithm>

namespace thermolio::lio {

bool StationaryDetector::update(double speed_m_s, const Eigen::Vector3d& gyro_bias_rad_s) {
  const ImuWindowStats st = window_.stats();
  if (st.span_s < 0.9 * config_.window_s) {
    stationary_ = false;  // not enough IMU to tell
    return stationary_;
  }
  // Each measure over its threshold: < 1 all under, the flag is entered; > exit_factor one over, it is left.
  const double worst = std::max({st.gyro_std_rad_s / config_.max_gyro_std_rad_s,
                                 st.acc_std_m_s2 / config_.max_acc_std_m_s2, speed_m_s / config_.max_speed_m_s,
                                 (st.mean_gyro_rad_s - gyro_bias_rad_s).norm() / config_.max_rate_rad_s});
  if (!stationary_ && worst < 1.0) stationary_ = true;
  else if (stationary_ && worst > config_.exit_factor) stationary_ = false;
  return stationary_;
}

}  // namespace thermolio::lio
