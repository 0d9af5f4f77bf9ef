#include "clients/analyze/trajectory/TumTrajectory.hpp"

#include "common/util/TumFormat.hpp"

namespace thermolio::analyze {

Eigen::Isometry3d StampedPose::pose() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = orientation.toRotationMatrix();
  T.translation() = position_m;
  return T;
}

namespace {

Trajectory to_trajectory(const std::vector<util::TumLine>& lines) {
  Trajectory poses;
  poses.reserve(lines.size());
  for (const util::TumLine& l : lines) {
    StampedPose pose;
    pose.stamp_ns = l.stamp_ns;
    pose.position_m = Eigen::Vector3d(l.x_m, l.y_m, l.z_m);
    pose.orientation = Eigen::Quaterniond(l.qw, l.qx, l.qy, l.qz).normalized();
    poses.push_back(pose);
  }
  return poses;
}

}  // namespace

Trajectory parse_tum_trajectory(std::istream& in, const std::string& name) {
  try {
    return to_trajectory(util::parse_tum(in, name));
  } catch (const util::TumFormatError& e) {
    throw InputError(e.what());
  }
}

Trajectory read_tum_trajectory(const std::string& path) {
  try {
    return to_trajectory(util::read_tum_file(path));
  } catch (const util::TumFormatError& e) {
    throw InputError(e.what());
  }
}

}  // namespace thermolio::analyze
