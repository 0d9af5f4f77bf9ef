#include "clients/calib/extrinsic/InitialGuess.hpp"

#include <numbers>

namespace thermolio::calib_cli {
namespace {

Eigen::Vector3d random_unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  } while (v.norm() < 1e-9);
  return v.normalized();
}

}  // namespace

Eigen::Isometry3d perturb_pose(const Eigen::Isometry3d& pose, double rotation_deg, double translation_m,
                               std::mt19937_64& rng) {
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  delta.linear() = Eigen::AngleAxisd(rotation_deg * std::numbers::pi / 180.0, random_unit_vector(rng)).toRotationMatrix();
  delta.translation() = translation_m * random_unit_vector(rng);
  return delta * pose;
}

Eigen::Isometry3d random_initial_guess(const Eigen::Isometry3d& pose, double max_rotation_deg,
                                       double max_translation_m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double rotation_deg = max_rotation_deg * unit(rng);
  const double translation_m = max_translation_m * unit(rng);
  return perturb_pose(pose, rotation_deg, translation_m, rng);
}

}  // namespace thermolio::calib_cli
