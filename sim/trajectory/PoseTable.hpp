#pragma once
// Fast pose look-up for per-point use. SimulatedPath::at() costs a few microseconds (dozens of sinusoids and
// spline pieces); a LiDAR emitting 240 000 points/s wants a pose per point. A PoseTable samples the
// trajectory at a fixed rate once and interpolates between samples (linear in position, slerp in
// rotation). At the default 1 kHz the interpolation error is below (dt^2 / 8) * |acceleration|, about
// 0.5 um and 0.1 urad for a walk (its fastest content, the 1.8 Hz bob and 3 Hz jitter, is far below 1 kHz).
#include <Eigen/Geometry>
#include <vector>

#include "sim/trajectory/SimulatedPath.hpp"

namespace thermolio::sim {

class PoseTable {
 public:
  // Samples trajectory.pose_at() over [start_s, end_s] at rate_hz. Throws std::invalid_argument unless
  // end_s > start_s and 1 <= rate_hz <= 1e6, or if the span would need more than 1e8 samples.
  PoseTable(const SimulatedPath& trajectory, double start_s, double end_s, double rate_hz = 1000.0);

  // Interpolated T_world_body; outside [start_s, end_s] the first / last sample.
  Eigen::Isometry3d pose_at(double t_s) const;
  double start_s() const { return start_s_; }
  double end_s() const { return start_s_ + (static_cast<double>(positions_.size()) - 1) / rate_hz_; }

 private:
  double start_s_;
  double rate_hz_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<Eigen::Quaterniond> rotations_;
};

}  // namespace thermolio::sim
