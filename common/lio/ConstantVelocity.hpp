#pragma once
// The LiDAR-only motion model (no IMU; Point-LIO's LiDAR-only mode): between scans the body keeps its
// velocity v (world) and its angular rate w (body), both random walks, and the LiDAR's update corrects them
// through their correlation with the pose (the same IteratedUpdate as with the IMU).
//
// It runs as the IMU filter fed a virtual IMU that reads zero, in a world without gravity (g = 0, pinned):
// ImuPropagation.hpp's step with w_m = a_m = 0 is
//   R' = R Exp(-b_g dt),  v' = v - R M b_a dt,  p' = p + v dt - R M b_a dt^2 / 2
// so -b_g is the body's angular rate and -b_a its acceleration (body frame), pinned at zero here: constant
// velocity. The noise terms become the model's: the gyro white noise a small rotation random walk, the
// accelerometer white noise the velocity's random walk, the gyro bias walk the angular rate's. The state,
// its Jacobians (tested against numerical ones) and the track the deskew reads are then exactly those of
// the IMU path; only the meaning of b_g and b_a differs (angular_rate() says which is which).
//
// World frame without an IMU: the body's frame at the end of the first scan (origin there, axes the body's;
// that scan seeds the map, deskewed as if still: its motion is not known yet). Gravity is
// not observed, so it is not levelled; the trajectory's scorer aligns frames anyway, and a level map would
// need a ground-plane guess that fails under a deck or indoors on a ramp.
#include <cstdint>
#include <vector>

#include "common/lio/ImuIntegration.hpp"
#include "common/lio/LioConfig.hpp"

namespace thermolio::lio {

// The model's noise as ImuNoise (the virtual IMU's), from the lio.cv_* keys.
ImuNoise constant_velocity_noise(const LioConfig& config);

// The body's angular rate (rad/s, body frame) in LiDAR-only mode.
inline Eigen::Vector3d angular_rate(const NavState& x) { return -x.bg; }

// The LiDAR-only state at rest at the origin (axes the body's) and its covariance: velocity and angular rate
// uncertain (lio.cv_init_*), the pinned blocks (accelerometer "bias", gravity) nearly certain so that they
// stay zero and P stays invertible.
void constant_velocity_start(const LioConfig& config, NavState& x, ErrorCovariance& P);

// Propagates x and P from from_ns to to_ns in steps of at most step_s (the covariance of the random walks
// is exact whatever the step; the steps only set the density of the track). When `track` is given, one
// ImuPose per step start is appended, then the end pose, as propagate_through does. x.g must be zero.
void propagate_constant_velocity(NavState& x, ErrorCovariance& P, int64_t from_ns, int64_t to_ns,
                                 double step_s, const ImuNoise& noise, std::vector<ImuPose>* track);

// The track of x's constant twist over [from_ns, to_ns] that ends at x (a re-deskew with an updated twist):
// one pose per step_s and the end pose, replacing `track`.
void constant_velocity_track_ending_at(const NavState& x, int64_t from_ns, int64_t to_ns, double step_s,
                                       std::vector<ImuPose>& track);

}  // namespace thermolio::lio
