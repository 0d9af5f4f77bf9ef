#pragma once
// SO(3) helpers the filter needs (Sola, "A micro Lie theory", 2018): the hat map, the exponential and
// logarithm maps and the right Jacobian. Rotation perturbations are on the right (body frame):
// R = R_hat * Exp(dtheta), as in FAST-LIO's IESKF.
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace thermolio::lio {

// [v]x: the skew-symmetric matrix with [v]x w = v x w.
inline Eigen::Matrix3d hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// Exp: rotation vector -> rotation matrix (Rodrigues); second-order series near zero.
inline Eigen::Matrix3d so3_exp(const Eigen::Vector3d& phi) {
  const double angle_sq = phi.squaredNorm();
  const Eigen::Matrix3d W = hat(phi);
  if (angle_sq < 1e-12) return Eigen::Matrix3d::Identity() + W + 0.5 * W * W;
  const double angle = std::sqrt(angle_sq);
  return Eigen::Matrix3d::Identity() + (std::sin(angle) / angle) * W + ((1 - std::cos(angle)) / angle_sq) * W * W;
}

// Log: rotation matrix -> rotation vector of angle in [0, pi].
inline Eigen::Vector3d so3_log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// Right Jacobian Jr(phi): Exp(phi + d) ~ Exp(phi) Exp(Jr(phi) d).
inline Eigen::Matrix3d so3_right_jacobian(const Eigen::Vector3d& phi) {
  const double angle_sq = phi.squaredNorm();
  const Eigen::Matrix3d W = hat(phi);
  if (angle_sq < 1e-12) return Eigen::Matrix3d::Identity() - 0.5 * W + W * W / 6.0;
  const double angle = std::sqrt(angle_sq);
  return Eigen::Matrix3d::Identity() - ((1 - std::cos(angle)) / angle_sq) * W +
         ((angle - std::sin(angle)) / (angle_sq * angle)) * W * W;
}

}  // namespace thermolio::lio
