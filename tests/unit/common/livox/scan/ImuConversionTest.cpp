#include <gtest/gtest.h>

#include "common/livox/scan/ImuConversion.hpp"

namespace thermolio::livox {
namespace {

TEST(ImuConversion, ImuFromLivoxConvertsGToMetresPerSecondSquared) {
  ImuSample s;
  s.gyro_x_rad_s = 0.1f;
  s.gyro_y_rad_s = -0.2f;
  s.gyro_z_rad_s = 3.0f;
  s.acc_x_g = 0.0f;
  s.acc_y_g = -0.5f;
  s.acc_z_g = 1.0f;
  const lio::ImuSample a = imu_from_livox(123, s);
  EXPECT_EQ(a.stamp_ns, 123);
  EXPECT_DOUBLE_EQ(a.gyro_rad_s.x(), double(0.1f));
  EXPECT_DOUBLE_EQ(a.gyro_rad_s.y(), double(-0.2f));
  EXPECT_DOUBLE_EQ(a.gyro_rad_s.z(), 3.0);
  EXPECT_DOUBLE_EQ(a.acc_m_s2.z(), 9.80665);  // 1 g is the standard gravity by definition
  EXPECT_DOUBLE_EQ(a.acc_m_s2.y(), -0.5 * 9.80665);
  EXPECT_DOUBLE_EQ(a.acc_m_s2.x(), 0.0);
  EXPECT_DOUBLE_EQ(imu_from_livox(0, s, 9.81).acc_m_s2.z(), 9.81);
}

}  // namespace
}  // namespace thermolio::livox
