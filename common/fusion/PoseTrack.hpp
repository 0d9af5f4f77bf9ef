#pragma once
// A time-ordered buffer of body poses (the LIO's IMU-rate track, lio::ScanResult::body_track) from which the
// fusion takes the body pose at a thermal frame's exposure: rotation by slerp, position and angular rate
// linearly between the two neighbouring samples. At IMU rate (200 Hz, 5 ms apart) the interpolation error
// of a constant-rate motion is zero for the rotation and second order for the position (a ~1 mm chord error
// at 3 m/s^2).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>

#include "common/lio/LioState.hpp"

namespace thermolio::fusion {

class PoseTrack {
 public:
  // Poses older than max_age_s before the newest are dropped (bounded memory: 10 s of 200 Hz = 2000 poses).
  // Throws std::invalid_argument when max_age_s is not positive and finite.
  explicit PoseTrack(double max_age_s = 10.0);

  // Stamps older than or equal to the newest are ignored (the LIO's tracks overlap at scan boundaries).
  // Throws std::invalid_argument naming the stamp when the pose is not finite or the quaternion has no
  // length; the quaternion is normalised.
  void add(const lio::TimedBodyPose& pose);
  void add(std::span<const lio::TimedBodyPose> poses);

  // Interpolated pose; nullopt outside [first_ns(), last_ns()] (or when empty).
  std::optional<Eigen::Isometry3d> T_world_body(int64_t stamp_ns) const;
  // Interpolated bias-corrected angular rate, body frame; nullopt outside [first_ns(), last_ns()].
  std::optional<Eigen::Vector3d> omega_body_rad_s(int64_t stamp_ns) const;

  int64_t first_ns() const;  // 0 when empty
  int64_t last_ns() const;   // 0 when empty
  bool empty() const { return poses_.empty(); }
  std::size_t size() const { return poses_.size(); }
  double max_age_s() const { return max_age_s_; }
  // The LIO was re-initialised: its new world frame has nothing to do with the old one.
  void clear() { poses_.clear(); }

 private:
  // Index i of the sample pair (i, i + 1) around stamp_ns and the fraction in [0, 1]; false outside.
  bool bracket(int64_t stamp_ns, std::size_t& i, double& fraction) const;

  double max_age_s_;
  int64_t max_age_ns_;
  std::deque<lio::TimedBodyPose> poses_;
};

}  // namespace thermolio::fusion
