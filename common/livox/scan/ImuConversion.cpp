#include "common/livox/scan/ImuConversion.hpp"

namespace thermolio::livox {

lio::ImuSample imu_from_livox(int64_t stamp_ns, const ImuSample& s, double g_m_s2) {
  lio::ImuSample out;
  out.stamp_ns = stamp_ns;
  out.gyro_rad_s = Eigen::Vector3d(s.gyro_x_rad_s, s.gyro_y_rad_s, s.gyro_z_rad_s);
  out.acc_m_s2 = Eigen::Vector3d(s.acc_x_g, s.acc_y_g, s.acc_z_g) * g_m_s2;
  return out;
}

}  // namespace thermolio::livox
