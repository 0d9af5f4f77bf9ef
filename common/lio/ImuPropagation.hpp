#pragma once
// IMU forward propagation of the state and its covariance (the paper's Eq. 14 and 15; FAST-LIO2 Sec. IV-B).
// One step of dt with the measured rate w_m and specific force a_m (biases not removed), held constant over
// the step:
//   w = w_m - b_g,  a = a_m - b_a
//   R' = R Exp(w dt),  a_w = R M a + g with M = Exp(w dt / 2),  v' = v + a_w dt,  p' = p + v dt + a_w dt^2 / 2
// (biases, g, extrinsic held). The specific force is rotated with the step's mid-point attitude R M, not R:
// with R alone (FAST-LIO's choice) a body turning at w sees a false acceleration |w| dt |g| / 2 (0.025 m/s^2
// at 60 deg/s and 200 Hz), which integrates into metres of drift where the LiDAR constrains little.
// The error state (right perturbation, NavState.hpp) moves as d' = F_x d + F_w w with the noise
// w = [n_g, n_a, n_bg, n_ba]:
//   dtheta' = Exp(-w dt) dtheta - Jr(w dt) dt (db_g + n_g)
//   dv'     = dv + dt (-R [M a]x dtheta + D (db_g + n_g) - R M db_a + dg - R M n_a),
//             D = R M [a]x Jr(w dt / 2) dt / 2
//   dp'     = dp + dt dv + dt^2/2 (the same bracket)
//   db_g'   = db_g + n_bg,  db_a' = db_a + n_ba
// The white noises of one step have covariance density^2 / dt (a per-sample measurement noise), the bias
// walks density^2 * dt (Kalibr's IMU noise model, as the simulator's ImuNoiseModel draws them).
#include <Eigen/Core>

#include "common/lio/NavState.hpp"

namespace thermolio::lio {

struct ImuInput {
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();  // measured, bias included
  Eigen::Vector3d acc_m_s2 = Eigen::Vector3d::Zero();    // measured specific force, bias included
};

// Continuous-time noise densities of the IMU model (LioConfig holds the tuned values).
struct ImuNoise {
  double gyro_noise_density_rad_s_sqrt_hz = 0;
  double acc_noise_density_m_s2_sqrt_hz = 0;
  double gyro_bias_walk_rad_s2_sqrt_hz = 0;
  double acc_bias_walk_m_s3_sqrt_hz = 0;
};

using NoiseJacobian = Eigen::Matrix<double, kErrorDim, 12>;

// Eq. 14: x ⊞ (dt f(x, u)).
NavState propagate_state(const NavState& x, const ImuInput& u, double dt_s);

// F_x (error-state transition) and F_w (noise input) of that step, evaluated at x (the state before it).
void propagation_jacobians(const NavState& x, const ImuInput& u, double dt_s, ErrorCovariance& F_x,
                           NoiseJacobian& F_w);

// Eq. 15: P' = F_x P F_x^T + F_w Q F_w^T for one step of dt_s (exploits F_x's sparsity: ~4x faster than
// the dense products, which the unit test checks it against).
void propagate_covariance(ErrorCovariance& P, const NavState& x, const ImuInput& u, double dt_s,
                          const ImuNoise& noise);

// The per-step noise covariance Q (12x12 diagonal) for dt_s.
Eigen::Matrix<double, 12, 1> discrete_noise_variances(const ImuNoise& noise, double dt_s);

}  // namespace thermolio::lio
