#pragma once
// The rigid transform (rotation + translation, no scale) that puts an estimated trajectory in the truth's
// world frame. The estimator's world is fixed at its initialisation (gravity-aligned, origin at the start)
// and the simulator's is the scene's, so every absolute comparison needs one.
#include <Eigen/Geometry>
#include <span>
#include <string>

#include "clients/analyze/trajectory/Association.hpp"

namespace thermolio::analyze {

enum class AlignmentMethod {
  Positions,      // Umeyama (1991) least squares on the positions, Eigen::umeyama without scaling
  Orientations,   // rotation from the mean of R_truth R_estimate^T, translation from the mean position offset
};
const char* to_string(AlignmentMethod method);

struct Alignment {
  Eigen::Isometry3d T_truth_estimate = Eigen::Isometry3d::Identity();   // p_truth ~ T * p_estimate
  AlignmentMethod method = AlignmentMethod::Positions;
};

// Least-squares SE(3) of the estimate's positions onto the truth's. Positions that lie on a line (or a
// point: a static start) leave the rotation about it undetermined; when the truth's positions spread less
// than min_spread_m across their main direction (second principal standard deviation), the orientations
// fix the rotation instead (align_orientations). Needs at least one pose; throws std::invalid_argument
// on none.
Alignment align_positions(std::span<const AssociatedPose> poses, double min_spread_m);

// The rotation R minimising sum |R R_estimate_i - R_truth_i|_F (chordal mean, via SVD), then the
// translation that zeroes the mean position offset. Well defined for any motion, static included.
Alignment align_orientations(std::span<const AssociatedPose> poses);

// Rotation angle of R in degrees, in [0, 180].
double rotation_angle_deg(const Eigen::Matrix3d& R);

}  // namespace thermolio::analyze
