#pragma once
// The plain data the LIO stages pass between them: IMU samples in SI units, LiDAR points with their host
// time, and scans (a fixed period of points). Stamps are int64 ns on the host clock (UTC), exactly the
// stamp_ns of the raw topics. No sensor's wire types here: the driver side converts (common/livox/scan).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace thermolio::lio {

// One IMU measurement in the IMU (body) frame, SI units.
struct ImuSample {
  int64_t stamp_ns = 0;
  Eigen::Vector3d gyro_rad_s{0, 0, 0};
  Eigen::Vector3d acc_m_s2{0, 0, 0};
};

// The standard gravity that defines the unit 'g' (CGPM 1901), in which IMUs such as Livox's report
// acceleration.
inline constexpr double kStandardGravityMS2 = 9.80665;

// One LiDAR return in the LiDAR frame.
struct LidarPoint {
  Eigen::Vector3f position_m{0, 0, 0};
  float intensity = 0;   // reflectivity 0..255 (Livox)
  int64_t stamp_ns = 0;  // host time of the shot
};

// The points of one scan period [start_ns, end_ns), sorted by stamp_ns (ties keep arrival order).
struct Scan {
  int64_t start_ns = 0;
  int64_t end_ns = 0;
  std::vector<LidarPoint> points;
};

}  // namespace thermolio::lio
