#include "common/lio/StaticInitialiser.hpp"

#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

namespace thermolio::lio {

Eigen::Matrix3d gravity_aligned_rotation(const Eigen::Vector3d& f) {
  const double roll = std::atan2(f.y(), f.z());
  const double pitch = std::atan2(-f.x(), std::hypot(f.y(), f.z()));
  return (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

StaticInitialiser::StaticInitialiser(StaticInitialiserConfig config)
    : config_(config), window_(config.duration_s) {}

void StaticInitialiser::reset() {
  window_.clear();
  detail_ = "waiting for IMU";
}

std::optional<StaticInitialisation> StaticInitialiser::add(const ImuSample& s) {
  window_.add(s);
  const ImuWindowStats st = window_.stats();
  char text[200];
  // 2 % short of the length: sample stamps need not land exactly on it.
  if (st.span_s < 0.98 * config_.duration_s) {
    std::snprintf(text, sizeof text, "initialising: collecting static IMU (%.1f of %.1f s); hold the rig still",
                  st.span_s, config_.duration_s);
    detail_ = text;
    return std::nullopt;
  }
  const double g = st.mean_acc_m_s2.norm();
  if (st.gyro_std_rad_s > config_.max_gyro_std_rad_s || st.acc_std_m_s2 > config_.max_acc_std_m_s2) {
    std::snprintf(text, sizeof text,
                  "initialising: rig moving (gyro std %.3f rad/s, limit %.3f; acc std %.3f m/s^2, limit %.3f); "
                  "hold it still for %.1f s",
                  st.gyro_std_rad_s, config_.max_gyro_std_rad_s, st.acc_std_m_s2, config_.max_acc_std_m_s2,
                  config_.duration_s);
    detail_ = text;
    return std::nullopt;
  }
  if (st.gyro_half_change_rad_s > config_.max_gyro_change_rad_s ||
      st.acc_half_change_m_s2 > config_.max_acc_change_m_s2) {
    std::snprintf(text, sizeof text,
                  "initialising: rig starting to move (mean rate changed %.3f rad/s, limit %.3f; mean specific "
                  "force changed %.3f m/s^2, limit %.3f, within %.1f s); hold it still",
                  st.gyro_half_change_rad_s, config_.max_gyro_change_rad_s, st.acc_half_change_m_s2,
                  config_.max_acc_change_m_s2, config_.duration_s);
    detail_ = text;
    return std::nullopt;
  }
  if (g < config_.gravity_min_m_s2 || g > config_.gravity_max_m_s2) {
    std::snprintf(text, sizeof text,
                  "initialising: mean specific force %.2f m/s^2 is not gravity (allowed %.1f .. %.1f); "
                  "accelerating, or the IMU's unit is wrong",
                  g, config_.gravity_min_m_s2, config_.gravity_max_m_s2);
    detail_ = text;
    return std::nullopt;
  }
  StaticInitialisation out;
  out.stamp_ns = s.stamp_ns;
  out.R_world_body = gravity_aligned_rotation(st.mean_acc_m_s2);
  out.gyro_bias_rad_s = st.mean_gyro_rad_s;
  out.gravity_world_m_s2 = Eigen::Vector3d(0, 0, -g);
  detail_ = "initialised";
  return out;
}

}  // namespace thermolio::lio
