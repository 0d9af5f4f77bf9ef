#include "common/lio/ImuWindow.hpp"

#include <cmath>

namespace thermolio::lio {

void ImuWindow::add(const ImuSample& s) {
  samples_.push_back(s);
  while (!samples_.empty() && samples_.front().stamp_ns < s.stamp_ns - length_ns_) samples_.pop_front();
}

double ImuWindow::span_s() const {
  return samples_.size() < 2 ? 0.0 : double(samples_.back().stamp_ns - samples_.front().stamp_ns) * 1e-9;
}

ImuWindowStats ImuWindow::stats() const {
  ImuWindowStats st;
  st.samples = samples_.size();
  st.span_s = span_s();
  if (samples_.empty()) return st;
  const double n = double(samples_.size());
  for (const ImuSample& s : samples_) {
    st.mean_gyro_rad_s += s.gyro_rad_s / n;
    st.mean_acc_m_s2 += s.acc_m_s2 / n;
  }
  Eigen::Vector3d var_g = Eigen::Vector3d::Zero(), var_a = Eigen::Vector3d::Zero();
  for (const ImuSample& s : samples_) {
    var_g += (s.gyro_rad_s - st.mean_gyro_rad_s).cwiseAbs2() / n;
    var_a += (s.acc_m_s2 - st.mean_acc_m_s2).cwiseAbs2() / n;
  }
  st.gyro_std_rad_s = std::sqrt(var_g.maxCoeff());
  st.acc_std_m_s2 = std::sqrt(var_a.maxCoeff());
  if (samples_.size() >= 4) {
    const std::size_t half = samples_.size() / 2;
    Eigen::Vector3d g_old = Eigen::Vector3d::Zero(), g_new = Eigen::Vector3d::Zero();
    Eigen::Vector3d a_old = Eigen::Vector3d::Zero(), a_new = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      const bool older = i < half;
      (older ? g_old : g_new) += samples_[i].gyro_rad_s;
      (older ? a_old : a_new) += samples_[i].acc_m_s2;
    }
    const double n_old = double(half), n_new = double(samples_.size() - half);
    st.gyro_half_change_rad_s = (g_new / n_new - g_old / n_old).cwiseAbs().maxCoeff();
    st.acc_half_change_m_s2 = (a_new / n_new - a_old / n_old).cwiseAbs().maxCoeff();
  }
  return st;
}

}  // namespace thermolio::lio
