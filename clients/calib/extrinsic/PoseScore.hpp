#pragma once
// How far an estimated T_cam_lidar is from the truth, as the paper's Fig. 5 reports it: the rotation
// vector of R_est R_truth^T (camera axes x right, y down, z forward) and the translation difference of
// the transforms (the LiDAR origin in camera coordinates), per axis and in total.
#include <Eigen/Geometry>

namespace thermolio::calib_cli {

struct PoseScore {
  double rotation_deg = 0;                                       // angle of R_est R_truth^T
  double translation_m = 0;                                      // |t_est - t_truth|
  Eigen::Vector3d rotation_axis_deg = Eigen::Vector3d::Zero();   // its rotation vector, deg per camera axis
  Eigen::Vector3d translation_axis_m = Eigen::Vector3d::Zero();  // t_est - t_truth per camera axis
};

PoseScore score_pose(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth);

// The convergence criterion: the rotation angle within max_rotation_deg and every translation
// component within max_translation_axis_m.
struct ConvergenceTolerance {
  double max_rotation_deg = 0.1;
  double max_translation_axis_m = 0.01;
};
bool within_tolerance(const PoseScore& score, const ConvergenceTolerance& tolerance);

}  // namespace thermolio::calib_cli
