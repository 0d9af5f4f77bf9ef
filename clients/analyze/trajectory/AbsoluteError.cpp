#include "clients/analyze/trajectory/AbsoluteError.hpp"

namespace thermolio::analyze {

AbsoluteError absolute_error(std::span<const AssociatedPose> poses, const Alignment& alignment) {
  AbsoluteError out;
  out.alignment = alignment;
  std::vector<double> rotation_deg;
  out.position_error_m.reserve(poses.size());
  rotation_deg.reserve(poses.size());
  for (const auto& p : poses) {
    const Eigen::Isometry3d aligned = alignment.T_truth_estimate * p.T_world_estimate;
    out.position_error_m.push_back((aligned.translation() - p.T_world_truth.translation()).norm());
    rotation_deg.push_back(rotation_angle_deg(p.T_world_truth.linear().transpose() * aligned.linear()));
  }
  out.position_m = error_statistics(out.position_error_m);
  out.rotation_deg = error_statistics(std::move(rotation_deg));
  return out;
}

AbsoluteError absolute_error(std::span<const AssociatedPose> poses, double min_alignment_spread_m) {
  return absolute_error(poses, align_positions(poses, min_alignment_spread_m));
}

}  // namespace thermolio::analyze
