#pragma once
// The measurement noise of one LiDAR point (paper §3.3 b, Eq. 6-9). A point is a range d along a
// measured bearing w on S^2. The bearing noise dw lives on the tangent plane of w (basis N(w) = [N1 N2]),
// the range noise dd along w; to first order
//   P_gt = P + w dd - d [w]x N(w) dw                                  (Eq. 7)
//   Sigma_P = A diag(sigma_d^2, sigma_w^2, sigma_w^2) A^T,  A = [w, -d [w]x N(w)]   (Eq. 8-9)
// i.e. an ellipsoid elongated along the ray by the range noise and widened across it by d * sigma_w.
#include <Eigen/Core>
#include <string>

#include "common/config/Key.hpp"

namespace thermolio::calib {

struct LidarNoiseConfig {
  // ~0.1 deg: Livox Mid-70 angular precision
  double bearing_sigma_rad =
      config::key(&bearing_sigma_rad, "bearing_sigma_rad", 0.0017, config::non_negative,
                  "LiDAR bearing noise, 1 sigma on the unit sphere (Eq. 6), radians");
  // 2 cm: Livox Mid-70 range precision at 20 m
  double range_sigma_m = config::key(&range_sigma_m, "range_sigma_m", 0.02, config::non_negative,
                                     "LiDAR range noise, 1 sigma (Eq. 7), metres");
  // The keys' own checks; throws config::KeyRefused (an std::invalid_argument) naming `where`.<key>.
  void validate(const std::string& where = "extrinsic.solver.noise") const;
};

// An orthonormal basis [N1 N2] of the tangent plane of the unit vector w (any rotation about w is as good:
// the bearing noise is isotropic on the plane).
Eigen::Matrix<double, 3, 2> tangent_basis(const Eigen::Vector3d& unit_bearing);

// Eq. 9 for the point (LiDAR frame). The origin (d = 0) has no bearing: returns the range variance as an
// isotropic covariance.
Eigen::Matrix3d lidar_point_covariance(const Eigen::Vector3d& point_lidar_m, const LidarNoiseConfig& config);

}  // namespace thermolio::calib
