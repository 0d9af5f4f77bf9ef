#pragma once
// The residual of one match (paper Eq. 10) and its linearisation (Eq. 11-13): with the left perturbation
// T = Exp(dT) * T_bar, dT = [d_theta; d_t] (Eq. 11-12),
//   r = n^T (f(pi(T P)) - q)
//   J_T = n^T Jf Jpi [-[P_c]x, I]        (P_c = T_bar P, the point in the camera frame)
//   J_w = n^T Jf Jpi R                   (the LiDAR point noise w_L, in the LiDAR frame)
// and the pixel noise w_I enters with -n^T, so the residual variance is
//   sigma_r^2 = J_w Sigma_L J_w^T + sigma_I^2   (the J_w Sigma J_w^T of Eq. 13, scalar per match).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "common/camera/PinholeCamera.hpp"

namespace thermolio::calib {

// Jacobian of the distorted pixel f(pi(P)) with respect to the camera-frame point P (OpenCV's model:
// pinhole then k1, k2, k3, p1, p2 on normalised coordinates). nullopt when z <= 0.
std::optional<Eigen::Matrix<double, 2, 3>> projection_jacobian(const camera::CameraIntrinsics& intrinsics,
                                                               const Eigen::Vector3d& point_camera);

struct PointToLineTerm {
  double residual_px = 0;
  Eigen::Matrix<double, 1, 6> jacobian_pose = Eigen::Matrix<double, 1, 6>::Zero();   // d r / d [theta, t]
  Eigen::Matrix<double, 1, 3> jacobian_point = Eigen::Matrix<double, 1, 3>::Zero();  // d r / d w_L
};

// nullopt when the point is not in front of the camera or beyond the distortion's fold (project_unbounded).
std::optional<PointToLineTerm> point_to_line_term(const camera::PinholeCamera& camera,
                                                  const Eigen::Isometry3d& T_cam_lidar,
                                                  const Eigen::Vector3d& point_lidar_m,
                                                  const Eigen::Vector2d& line_point_px,
                                                  const Eigen::Vector2d& line_normal);

// Left perturbation of Eq. 11-12: Exp(dT) * T with Exp(dT) = [exp([d_theta]x), d_t; 0, 1].
Eigen::Isometry3d apply_left_perturbation(const Eigen::Matrix<double, 6, 1>& delta, const Eigen::Isometry3d& T);

}  // namespace thermolio::calib
