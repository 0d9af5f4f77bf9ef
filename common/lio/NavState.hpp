#pragma once
// The filter's state on its manifold and the error state it is linearised in (FAST-LIO2's IESKF, the
// paper's Eq. 14-15): x = (R, p, v, b_g, b_a, g, R_il, t_il) with
//   R   SO(3) body -> world          p, v   world position (m) and velocity (m/s)
//   b_g gyro bias (rad/s)            b_a    accelerometer bias (m/s^2)
//   g   gravity in the world (m/s^2): R^3, renormalised to the initialisation's magnitude after each update
//   R_il, t_il  the LiDAR -> IMU extrinsic (estimated online only when LioConfig::estimate_extrinsic)
// LiDAR-only (no IMU, ConstantVelocity.hpp) the same state runs on a virtual IMU that reads zero: -b_g is then
// the body's angular rate, b_a and g are pinned at zero.
// Error state (24): [dtheta(3) dp(3) dv(3) db_g(3) db_a(3) dg(3) dphi_il(3) dt_il(3)], rotations perturbed on
// the right: R = R_hat Exp(dtheta), R_il = R_il_hat Exp(dphi_il); the rest additive.
#include <Eigen/Core>

#include "common/lio/So3.hpp"

namespace thermolio::lio {

inline constexpr int kErrorDim = 24;
inline constexpr int kFilterDimNoExtrinsic = 18;  // the extrinsic blocks are left out of the update
using ErrorVector = Eigen::Matrix<double, kErrorDim, 1>;
using ErrorCovariance = Eigen::Matrix<double, kErrorDim, kErrorDim>;

// Offsets of the blocks in the error state.
namespace err {
inline constexpr int kRot = 0, kPos = 3, kVel = 6, kBg = 9, kBa = 12, kGrav = 15, kExtRot = 18, kExtPos = 21;
}

struct NavState {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d bg = Eigen::Vector3d::Zero();
  Eigen::Vector3d ba = Eigen::Vector3d::Zero();
  Eigen::Vector3d g{0, 0, -9.81};
  Eigen::Matrix3d R_il = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t_il = Eigen::Vector3d::Zero();

  // x ⊞ d
  NavState boxplus(const ErrorVector& d) const {
    NavState x = *this;
    x.R = R * so3_exp(d.segment<3>(err::kRot));
    x.p += d.segment<3>(err::kPos);
    x.v += d.segment<3>(err::kVel);
    x.bg += d.segment<3>(err::kBg);
    x.ba += d.segment<3>(err::kBa);
    x.g += d.segment<3>(err::kGrav);
    x.R_il = R_il * so3_exp(d.segment<3>(err::kExtRot));
    x.t_il += d.segment<3>(err::kExtPos);
    return x;
  }
  // x ⊟ y: the d with y ⊞ d = x.
  ErrorVector boxminus(const NavState& y) const {
    ErrorVector d;
    d.segment<3>(err::kRot) = so3_log(y.R.transpose() * R);
    d.segment<3>(err::kPos) = p - y.p;
    d.segment<3>(err::kVel) = v - y.v;
    d.segment<3>(err::kBg) = bg - y.bg;
    d.segment<3>(err::kBa) = ba - y.ba;
    d.segment<3>(err::kGrav) = g - y.g;
    d.segment<3>(err::kExtRot) = so3_log(y.R_il.transpose() * R_il);
    d.segment<3>(err::kExtPos) = t_il - y.t_il;
    return d;
  }
  bool all_finite() const {
    return R.allFinite() && p.allFinite() && v.allFinite() && bg.allFinite() && ba.allFinite() && g.allFinite() &&
           R_il.allFinite() && t_il.allFinite();
  }
};

}  // namespace thermolio::lio
