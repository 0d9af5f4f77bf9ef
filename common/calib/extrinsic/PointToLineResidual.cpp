#include "common/calib/extrinsic/PointToLineResidual.hpp"

#include <Eigen/Geometry>

#include "common/lio/So3.hpp"

namespace thermolio::calib {

std::optional<Eigen::Matrix<double, 2, 3>> projection_jacobian(const camera::CameraIntrinsics& in,
                                                               const Eigen::Vector3d& p) {
  if (!(p.z() > 0)) return std::nullopt;
  const double iz = 1.0 / p.z();
  const double x = p.x() * iz, y = p.y() * iz;
  // d(x, y) / dP of the perspective division.
  Eigen::Matrix<double, 2, 3> d_norm;
  d_norm << iz, 0, -x * iz, 0, iz, -y * iz;
  // OpenCV's distortion: x_d = x g + 2 p1 x y + p2 (r2 + 2 x^2), y_d = y g + p1 (r2 + 2 y^2) + 2 p2 x y,
  // g = 1 + k1 r2 + k2 r2^2 + k3 r2^3.
  const double r2 = x * x + y * y;
  const double g = 1.0 + r2 * (in.k1 + r2 * (in.k2 + r2 * in.k3));
  const double dg_dr2 = in.k1 + r2 * (2.0 * in.k2 + 3.0 * r2 * in.k3);
  Eigen::Matrix2d d_dist;
  d_dist(0, 0) = g + 2.0 * x * x * dg_dr2 + 2.0 * in.p1 * y + 6.0 * in.p2 * x;
  d_dist(0, 1) = 2.0 * x * y * dg_dr2 + 2.0 * in.p1 * x + 2.0 * in.p2 * y;
  d_dist(1, 0) = 2.0 * x * y * dg_dr2 + 2.0 * in.p1 * x + 2.0 * in.p2 * y;
  d_dist(1, 1) = g + 2.0 * y * y * dg_dr2 + 6.0 * in.p1 * y + 2.0 * in.p2 * x;
  const Eigen::Matrix2d d_pixel = Eigen::Vector2d(in.fx_px, in.fy_px).asDiagonal();
  return Eigen::Matrix<double, 2, 3>(d_pixel * d_dist * d_norm);
}

std::optional<PointToLineTerm> point_to_line_term(const camera::PinholeCamera& camera,
                                                  const Eigen::Isometry3d& T_cam_lidar,
                                                  const Eigen::Vector3d& point_lidar_m,
                                                  const Eigen::Vector2d& line_point_px,
                                                  const Eigen::Vector2d& line_normal) {
  const Eigen::Vector3d pc = T_cam_lidar * point_lidar_m;
  const auto pixel = camera.project_unbounded(pc);
  if (!pixel) return std::nullopt;
  const auto jp = projection_jacobian(camera.intrinsics(), pc);
  if (!jp) return std::nullopt;
  PointToLineTerm term;
  term.residual_px = line_normal.dot(*pixel - line_point_px);  // Eq. 10 without the noise terms
  const Eigen::Matrix<double, 1, 3> n_j = line_normal.transpose() * *jp;
  // d(Exp(dT) P_c) / d dT at 0 = [-[P_c]x, I] (Eq. 11-12).
  term.jacobian_pose.leftCols<3>() = -n_j * lio::hat(pc);
  term.jacobian_pose.rightCols<3>() = n_j;
  term.jacobian_point = n_j * T_cam_lidar.linear();
  return term;
}

Eigen::Isometry3d apply_left_perturbation(const Eigen::Matrix<double, 6, 1>& delta, const Eigen::Isometry3d& T) {
  Eigen::Isometry3d exp_delta = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d theta = delta.head<3>();
  const double angle = theta.norm();
  if (angle > 0) exp_delta.linear() = Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix();
  exp_delta.translation() = delta.tail<3>();
  Eigen::Isometry3d result = exp_delta * T;
  // Keep the rotation orthonormal over many updates.
  result.linear() = Eigen::Quaterniond(result.linear()).normalized().toRotationMatrix();
  return result;
}

}  // namespace thermolio::calib
