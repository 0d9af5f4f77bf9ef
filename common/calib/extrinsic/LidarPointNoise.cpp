#include "common/calib/extrinsic/LidarPointNoise.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/lio/So3.hpp"

namespace thermolio::calib {

void LidarNoiseConfig::validate(const std::string& where) const { config::validate_keys(*this, where); }

Eigen::Matrix<double, 3, 2> tangent_basis(const Eigen::Vector3d& w) {
  // Cross with the coordinate axis least aligned with w: never near-parallel, so N1 is well defined.
  Eigen::Index axis = 0;
  w.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d n1 = w.cross(Eigen::Vector3d::Unit(axis)).normalized();
  const Eigen::Vector3d n2 = w.cross(n1);
  Eigen::Matrix<double, 3, 2> basis;
  basis << n1, n2;
  return basis;
}

Eigen::Matrix3d lidar_point_covariance(const Eigen::Vector3d& point, const LidarNoiseConfig& config) {
  const double d = point.norm();
  const double var_d = config.range_sigma_m * config.range_sigma_m;
  if (!(d > 0)) return var_d * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d w = point / d;
  // Eq. 9: A = [w, -d [w]x N(w)], Sigma = A diag(var_d, var_w, var_w) A^T.
  Eigen::Matrix3d a;
  a.col(0) = w;
  a.rightCols<2>() = -d * lio::hat(w) * tangent_basis(w);
  const double var_w = config.bearing_sigma_rad * config.bearing_sigma_rad;
  const Eigen::Vector3d diag(var_d, var_w, var_w);
  return a * diag.asDiagonal() * a.transpose();
}

}  // namespace thermolio::calib
