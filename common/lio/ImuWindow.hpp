#pragma once
// The IMU samples of the last few tenths of a second and their statistics: what the static initialisation
// and the stationary flag both judge "at rest" by.
#include <cstdint>
#include <deque>

#include "common/lio/LioTypes.hpp"

namespace thermolio::lio {

struct ImuWindowStats {
  Eigen::Vector3d mean_gyro_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_acc_m_s2 = Eigen::Vector3d::Zero();
  double gyro_std_rad_s = 0;  // largest per-axis standard deviation
  double acc_std_m_s2 = 0;
  double gyro_half_change_rad_s = 0;  // largest per-axis |mean of the newer half - mean of the older half|
  double acc_half_change_m_s2 = 0;
  std::size_t samples = 0;
  double span_s = 0;          // newest minus oldest stamp
};

class ImuWindow {
 public:
  explicit ImuWindow(double length_s) : length_ns_(int64_t(length_s * 1e9)) {}
  // Adds the sample and forgets those older than the window length before it.
  void add(const ImuSample& s);
  ImuWindowStats stats() const;
  double span_s() const;
  void clear() { samples_.clear(); }

 private:
  int64_t length_ns_;
  std::deque<ImuSample> samples_;
};

}  // namespace thermolio::lio
