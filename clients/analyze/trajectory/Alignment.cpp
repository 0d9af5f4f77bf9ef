#include "clients/analyze/trajectory/Alignment.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace thermolio::analyze {

const char* to_string(AlignmentMethod method) {
  switch (method) {
    case AlignmentMethod::Positions: return "positions (Umeyama, SE(3))";
    case AlignmentMethod::Orientations: return "orientations (SE(3))";
  }
  return "?";
}

double rotation_angle_deg(const Eigen::Matrix3d& R) {
  // From the quaternion, not acos((trace-1)/2): accurate for small angles too.
  const Eigen::Quaterniond q(R);
  const double angle = 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
  return angle * 180.0 / std::numbers::pi;
}

namespace {

void require_poses(std::span<const AssociatedPose> poses, const char* what) {
  if (poses.empty()) throw std::invalid_argument(std::string(what) + ": no poses to align");
}

}  // namespace

Alignment align_orientations(std::span<const AssociatedPose> poses) {
  require_poses(poses, "align_orientations");
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const auto& p : poses) sum += p.T_world_truth.linear() * p.T_world_estimate.linear().transpose();
  // Projection of the sum onto SO(3) (the chordal L2 mean of the per-pose rotations).
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
  const Eigen::Matrix3d R = svd.matrixU() * D * svd.matrixV().transpose();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  for (const auto& p : poses) offset += p.T_world_truth.translation() - R * p.T_world_estimate.translation();
  Alignment a;
  a.T_truth_estimate.linear() = R;
  a.T_truth_estimate.translation() = offset / static_cast<double>(poses.size());
  a.method = AlignmentMethod::Orientations;
  return a;
}

Alignment align_positions(std::span<const AssociatedPose> poses, double min_spread_m) {
  require_poses(poses, "align_positions");
  const Eigen::Index n = static_cast<Eigen::Index>(poses.size());
  Eigen::Matrix3Xd estimate(3, n), truth(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    estimate.col(i) = poses[static_cast<std::size_t>(i)].T_world_estimate.translation();
    truth.col(i) = poses[static_cast<std::size_t>(i)].T_world_truth.translation();
  }
  const Eigen::Matrix3Xd centred = truth.colwise() - truth.rowwise().mean();
  const Eigen::Matrix3d covariance = centred * centred.transpose() / static_cast<double>(n);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);   // eigenvalues ascending
  const double second_spread_m = std::sqrt(std::max(0.0, eig.eigenvalues()(1)));
  if (n < 3 || second_spread_m < min_spread_m) return align_orientations(poses);
  Alignment a;
  a.T_truth_estimate.matrix() = Eigen::umeyama(estimate, truth, /*with_scaling=*/false);
  a.method = AlignmentMethod::Positions;
  return a;
}

}  // namespace thermolio::analyze
