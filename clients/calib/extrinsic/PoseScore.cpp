#include "clients/calib/extrinsic/PoseScore.hpp"

#include <numbers>

namespace thermolio::calib_cli {

PoseScore score_pose(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  const Eigen::AngleAxisd error(estimate.linear() * truth.linear().transpose());
  PoseScore s;
  s.rotation_deg = error.angle() * kDeg;
  s.rotation_axis_deg = error.axis() * error.angle() * kDeg;
  s.translation_axis_m = estimate.translation() - truth.translation();
  s.translation_m = s.translation_axis_m.norm();
  return s;
}

bool within_tolerance(const PoseScore& score, const ConvergenceTolerance& tolerance) {
  return score.rotation_deg <= tolerance.max_rotation_deg &&
         score.translation_axis_m.cwiseAbs().maxCoeff() <= tolerance.max_translation_axis_m;
}

}  // namespace thermolio::calib_cli
