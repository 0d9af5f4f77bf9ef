#pragma once
// Initial guesses away from the rig's T_cam_lidar (the CAD pose, or in a simulation the truth): a
// rotation about a random axis and a translation in a random direction, applied on the left (in camera
// coordinates), as the solver's perturbation is.
#include <Eigen/Geometry>
#include <random>

namespace thermolio::calib_cli {

// Exactly rotation_deg about a uniformly random axis and translation_m along a uniformly random direction.
Eigen::Isometry3d perturb_pose(const Eigen::Isometry3d& pose, double rotation_deg, double translation_m,
                               std::mt19937_64& rng);

// One of the "random initial errors of up to A deg and D m": magnitudes uniform in [0, A] and
// [0, D], random axis and direction.
Eigen::Isometry3d random_initial_guess(const Eigen::Isometry3d& pose, double max_rotation_deg,
                                       double max_translation_m, std::mt19937_64& rng);

}  // namespace thermolio::calib_cli
