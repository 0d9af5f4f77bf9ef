#pragma once
// A Livox IMU sample (gyro rad/s, acceleration in g) as the estimator's lio::ImuSample (SI units).
#include <cstdint>

#include "common/lio/LioTypes.hpp"
#include "common/livox/DataPacket.hpp"

namespace thermolio::livox {

// acc_m_s2 = acc_g * g_m_s2 (default: the unit 'g' itself, not local gravity; the estimator estimates the
// local gravity vector).
lio::ImuSample imu_from_livox(int64_t stamp_ns, const ImuSample& s, double g_m_s2 = lio::kStandardGravityMS2);

}  // namespace thermolio::livox
