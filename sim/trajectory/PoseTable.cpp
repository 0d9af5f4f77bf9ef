#include "sim/trajectory/PoseTable.hpp"

#include <cmath>
#include <stdexcept>

namespace thermolio::sim {

PoseTable::PoseTable(const SimulatedPath& trajectory, double start_s, double end_s, double rate_hz)
    : start_s_(start_s), rate_hz_(rate_hz) {
  if (!std::isfinite(start_s) || !std::isfinite(end_s) || !(end_s > start_s)) {
    throw std::invalid_argument("PoseTable: need finite start_s < end_s");
  }
  if (!(rate_hz >= 1.0 && rate_hz <= 1e6))
    throw std::invalid_argument("PoseTable: rate_hz must be in 1 .. 1e6");
  const double samples = std::ceil((end_s - start_s) * rate_hz) + 1;
  if (samples > 1e8) throw std::invalid_argument("PoseTable: more than 1e8 samples");
  const auto count = static_cast<std::size_t>(samples);
  positions_.reserve(count);
  rotations_.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Isometry3d T = trajectory.pose_at(start_s + static_cast<double>(i) / rate_hz);
    positions_.push_back(T.translation());
    Eigen::Quaterniond q(T.linear());
    // Keep neighbours in the same hemisphere so slerp takes the short way.
    if (!rotations_.empty() && rotations_.back().dot(q) < 0) q.coeffs() = -q.coeffs();
    rotations_.push_back(q);
  }
}

Eigen::Isometry3d PoseTable::pose_at(double t_s) const {
  const double x = (t_s - start_s_) * rate_hz_;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const std::size_t last = positions_.size() - 1;
  if (!(x > 0)) {
    T.linear() = rotations_.front().toRotationMatrix();
    T.translation() = positions_.front();
    return T;
  }
  if (x >= static_cast<double>(last)) {
    T.linear() = rotations_.back().toRotationMatrix();
    T.translation() = positions_.back();
    return T;
  }
  const auto i = static_cast<std::size_t>(x);
  const double f = x - static_cast<double>(i);
  T.translation() = (1.0 - f) * positions_[i] + f * positions_[i + 1];
  T.linear() = rotations_[i].slerp(f, rotations_[i + 1]).toRotationMatrix();
  return T;
}

}  // namespace thermolio::sim
