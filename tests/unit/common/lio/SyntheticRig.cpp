#include "SyntheticRig.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace thermolio::lio::test {

std::vector<ScenePlane> box_room(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::vector<ScenePlane> p;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n(a) = 1;
    p.push_back({n, -lo(a)});   // x_a = lo_a, normal +a
    p.push_back({-n, hi(a)});   // x_a = hi_a, normal -a
  }
  return p;
}

Eigen::Isometry3d run_T_imu_lidar() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.04, 0.02, -0.03);
  return T;
}

double wander_bump(double t_s, double a, double w) {
  const double s = std::max(0.0, t_s - 1.5);
  return a * std::pow(1 - std::cos(w * s), 2);
}

Eigen::Vector3d wander_position(double t_s) {
  return {wander_bump(t_s, 0.8, 0.6), wander_bump(t_s, -0.5, 0.45), 1.4 + wander_bump(t_s, 0.1, 0.8)};
}

LidarSimConfig run_lidar(double range_noise_m) {
  LidarSimConfig lidar;
  lidar.T_imu_lidar = run_T_imu_lidar();
  lidar.range_noise_m = range_noise_m;
  lidar.half_fov_rad = 1.0;
  return lidar;
}

double cast(const std::vector<ScenePlane>& planes, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
            double max_range_m) {
  double best = std::numeric_limits<double>::infinity();
  for (const ScenePlane& p : planes) {
    const double denom = p.normal.dot(d);
    if (std::abs(denom) < 1e-9) continue;
    const double t = -(p.normal.dot(o) + p.offset) / denom;
    if (t > 1e-6 && t < best) best = t;
  }
  return best <= max_range_m ? best : std::numeric_limits<double>::infinity();
}

ImuSample exact_imu(const PoseFunction& pose, double t, int64_t stamp_ns) {
  const double h = 1e-3;
  const Eigen::Isometry3d a = pose(t - h), b = pose(t), c = pose(t + h);
  const Eigen::Vector3d acc_world = (a.translation() - 2 * b.translation() + c.translation()) / (h * h);
  // omega_body = Log(R(t-h)^T R(t+h)) / 2h (central, second order)
  const Eigen::AngleAxisd aa(a.linear().transpose() * c.linear());
  const Eigen::Vector3d w_mid = aa.angle() * aa.axis() / (2 * h);
  // That rate is in the frame of R(t-h); carry it into the frame at t.
  const Eigen::Vector3d w = b.linear().transpose() * a.linear() * w_mid;
  ImuSample s;
  s.stamp_ns = stamp_ns;
  s.gyro_rad_s = w;
  s.acc_m_s2 = b.linear().transpose() * (acc_world - Eigen::Vector3d(0, 0, -9.81));
  return s;
}

std::vector<Scan> simulate_scans(const std::vector<ScenePlane>& planes, const PoseFunction& pose, double t0_s,
                                 double t1_s, const LidarSimConfig& c) {
  std::mt19937 rng(c.seed);
  std::normal_distribution<double> noise(0, 1);
  std::vector<Scan> scans;
  const int64_t period_ns = 100'000'000;
  const int64_t first = int64_t(std::ceil(t0_s * 10)), last = int64_t(std::floor(t1_s * 10));
  const double dt = 1.0 / c.points_per_s;
  for (int64_t k = first; k < last; ++k) {
    Scan scan;
    scan.start_ns = k * period_ns;
    scan.end_ns = scan.start_ns + period_ns;
    for (double t = double(scan.start_ns) * 1e-9; t < double(scan.end_ns) * 1e-9; t += dt) {
      // A rosette: two incommensurate sinusoids in azimuth and elevation.
      const double az = c.half_fov_rad * std::sin(2 * M_PI * 97.3 * t);
      const double el = c.half_fov_rad * std::sin(2 * M_PI * 131.9 * t + 0.7);
      const Eigen::Vector3d d_lidar(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      const Eigen::Isometry3d T_wl = pose(t) * c.T_imu_lidar;
      const Eigen::Vector3d d = T_wl.linear() * d_lidar;
      double r = cast(planes, T_wl.translation(), d, c.max_range_m);
      if (!std::isfinite(r)) continue;
      r += c.range_noise_m * noise(rng);
      LidarPoint p;
      p.position_m = (d_lidar * r).cast<float>();
      p.intensity = 100;
      p.stamp_ns = int64_t(std::llround(t * 1e9));
      scan.points.push_back(p);
    }
    scans.push_back(std::move(scan));
  }
  return scans;
}

}  // namespace thermolio::lio::test
