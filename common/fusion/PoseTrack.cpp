#include "common/fusion/PoseTrack.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace thermolio::fusion {

PoseTrack::PoseTrack(double max_age_s) : max_age_s_(max_age_s) {
  if (!std::isfinite(max_age_s) || max_age_s <= 0.0 || max_age_s > 1e6) {
    throw std::invalid_argument("PoseTrack: max_age_s must be in (0, 1e6] s, got " +
                                std::to_string(max_age_s));
  }
  max_age_ns_ = static_cast<int64_t>(std::llround(max_age_s * 1e9));
}

void PoseTrack::add(const lio::TimedBodyPose& pose) {
  if (!poses_.empty() && pose.stamp_ns <= poses_.back().stamp_ns) return;
  const double norm = pose.q_world_body.norm();
  if (!pose.q_world_body.coeffs().allFinite() || !(norm > 1e-9) || !pose.p_world_body_m.allFinite() ||
      !pose.omega_body_rad_s.allFinite()) {
    throw std::invalid_argument("PoseTrack::add: pose at stamp " + std::to_string(pose.stamp_ns) +
                                " ns is not finite or its quaternion has no length");
  }
  lio::TimedBodyPose normalised = pose;
  normalised.q_world_body.normalize();
  poses_.push_back(normalised);
  const int64_t oldest_kept_ns = poses_.back().stamp_ns - max_age_ns_;
  while (poses_.size() > 1 && poses_.front().stamp_ns < oldest_kept_ns) poses_.pop_front();
}

void PoseTrack::add(std::span<const lio::TimedBodyPose> poses) {
  for (const auto& pose : poses) add(pose);
}

int64_t PoseTrack::first_ns() const { return poses_.empty() ? 0 : poses_.front().stamp_ns; }
int64_t PoseTrack::last_ns() const { return poses_.empty() ? 0 : poses_.back().stamp_ns; }

bool PoseTrack::bracket(int64_t stamp_ns, std::size_t& i, double& fraction) const {
  if (poses_.empty() || stamp_ns < poses_.front().stamp_ns || stamp_ns > poses_.back().stamp_ns) return false;
  if (poses_.size() == 1) {
    i = 0;
    fraction = 0.0;
    return true;
  }
  // First sample strictly after stamp_ns; the pair is (it - 1, it), or the last pair at the end.
  auto it = std::upper_bound(poses_.begin(), poses_.end(), stamp_ns,
                             [](int64_t t, const lio::TimedBodyPose& p) { return t < p.stamp_ns; });
  if (it == poses_.end()) --it;
  i = static_cast<std::size_t>(std::distance(poses_.begin(), it)) - 1;
  const int64_t t0 = poses_[i].stamp_ns, t1 = poses_[i + 1].stamp_ns;
  fraction = static_cast<double>(stamp_ns - t0) / static_cast<double>(t1 - t0);
  return true;
}

std::optional<Eigen::Isometry3d> PoseTrack::T_world_body(int64_t stamp_ns) const {
  std::size_t i = 0;
  double f = 0.0;
  if (!bracket(stamp_ns, i, f)) return std::nullopt;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (poses_.size() == 1) {
    T.linear() = poses_[0].q_world_body.toRotationMatrix();
    T.translation() = poses_[0].p_world_body_m;
    return T;
  }
  const auto& a = poses_[i];
  const auto& b = poses_[i + 1];
  // Eigen's slerp takes the shorter arc (it flips the sign of b when a.dot(b) < 0).
  T.linear() = a.q_world_body.slerp(f, b.q_world_body).toRotationMatrix();
  T.translation() = (1.0 - f) * a.p_world_body_m + f * b.p_world_body_m;
  return T;
}

std::optional<Eigen::Vector3d> PoseTrack::omega_body_rad_s(int64_t stamp_ns) const {
  std::size_t i = 0;
  double f = 0.0;
  if (!bracket(stamp_ns, i, f)) return std::nullopt;
  if (poses_.size() == 1) return poses_[0].omega_body_rad_s;
  return Eigen::Vector3d((1.0 - f) * poses_[i].omega_body_rad_s + f * poses_[i + 1].omega_body_rad_s);
}

}  // namespace thermolio::fusion
