#include "common/lio/ImuPropagation.hpp"

namespace thermolio::lio {

NavState propagate_state(const NavState& x, const ImuInput& u, double dt_s) {
  const Eigen::Vector3d w = u.gyro_rad_s - x.bg;
  const Eigen::Vector3d a_world = x.R * (so3_exp(0.5 * dt_s * w) * (u.acc_m_s2 - x.ba)) + x.g;
  NavState y = x;
  y.R = x.R * so3_exp(w * dt_s);
  y.p = x.p + x.v * dt_s + 0.5 * a_world * dt_s * dt_s;
  y.v = x.v + a_world * dt_s;
  return y;
}

void propagation_jacobians(const NavState& x, const ImuInput& u, double dt_s, ErrorCovariance& F_x,
                           NoiseJacobian& F_w) {
  using namespace err;
  const Eigen::Vector3d w = u.gyro_rad_s - x.bg;
  const Eigen::Vector3d a = u.acc_m_s2 - x.ba;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d Jr = so3_right_jacobian(w * dt_s);
  const Eigen::Matrix3d M = so3_exp(0.5 * dt_s * w);  // the step's mid-point attitude, relative to R
  const Eigen::Matrix3d RM = x.R * M;
  const Eigen::Matrix3d dv_dtheta = -x.R * hat(M * a);  // d(R Exp(dtheta) M a)/d dtheta
  const Eigen::Matrix3d dv_dbg = RM * hat(a) * so3_right_jacobian(0.5 * dt_s * w) * (0.5 * dt_s);
  const double half_dt2 = 0.5 * dt_s * dt_s;
  F_x.setIdentity();
  F_x.block<3, 3>(kRot, kRot) = so3_exp(-w * dt_s);
  F_x.block<3, 3>(kRot, kBg) = -Jr * dt_s;
  F_x.block<3, 3>(kPos, kRot) = dv_dtheta * half_dt2;
  F_x.block<3, 3>(kPos, kVel) = I * dt_s;
  F_x.block<3, 3>(kPos, kBg) = dv_dbg * half_dt2;
  F_x.block<3, 3>(kPos, kBa) = -RM * half_dt2;
  F_x.block<3, 3>(kPos, kGrav) = I * half_dt2;
  F_x.block<3, 3>(kVel, kRot) = dv_dtheta * dt_s;
  F_x.block<3, 3>(kVel, kBg) = dv_dbg * dt_s;
  F_x.block<3, 3>(kVel, kBa) = -RM * dt_s;
  F_x.block<3, 3>(kVel, kGrav) = I * dt_s;
  F_w.setZero();
  F_w.block<3, 3>(kRot, 0) = -Jr * dt_s;
  F_w.block<3, 3>(kPos, 0) = dv_dbg * half_dt2;
  F_w.block<3, 3>(kVel, 0) = dv_dbg * dt_s;
  F_w.block<3, 3>(kPos, 3) = -RM * half_dt2;
  F_w.block<3, 3>(kVel, 3) = -RM * dt_s;
  F_w.block<3, 3>(kBg, 6) = I;
  F_w.block<3, 3>(kBa, 9) = I;
}

Eigen::Matrix<double, 12, 1> discrete_noise_variances(const ImuNoise& n, double dt_s) {
  Eigen::Matrix<double, 12, 1> q;
  const double gw = n.gyro_noise_density_rad_s_sqrt_hz, aw = n.acc_noise_density_m_s2_sqrt_hz;
  const double gb = n.gyro_bias_walk_rad_s2_sqrt_hz, ab = n.acc_bias_walk_m_s3_sqrt_hz;
  q.segment<3>(0).setConstant(gw * gw / dt_s);
  q.segment<3>(3).setConstant(aw * aw / dt_s);
  q.segment<3>(6).setConstant(gb * gb * dt_s);
  q.segment<3>(9).setConstant(ab * ab * dt_s);
  return q;
}

void propagate_covariance(ErrorCovariance& P, const NavState& x, const ImuInput& u, double dt_s,
                          const ImuNoise& noise) {
  ErrorCovariance F;
  NoiseJacobian G;
  propagation_jacobians(x, u, dt_s, F, G);
  // Only the first 9 rows of F differ from the identity: P' = F P F^T computed as rows [0, 9) of F P, then
  // (F P) F^T with the same structure on the right. The remaining rows/columns are P's.
  constexpr int n = kErrorDim;
  const Eigen::Matrix<double, 9, n> FP = F.topRows<9>() * P;  // rows 0..8 of F P
  ErrorCovariance FPFt = P;
  FPFt.topRows<9>() = FP;                                      // F P (rows 9.. are P's rows)
  const Eigen::Matrix<double, n, 9> FPFt_left = FPFt * F.topRows<9>().transpose();  // columns 0..8
  FPFt.leftCols<9>() = FPFt_left;  // columns 9.. are F P's: F's rows there are the identity's
  const Eigen::Matrix<double, 12, 1> q = discrete_noise_variances(noise, dt_s);
  P = FPFt + G * q.asDiagonal() * G.transpose();
  P = 0.5 * (P + P.transpose()).eval();
}

}  // namespace thermolio::lio
