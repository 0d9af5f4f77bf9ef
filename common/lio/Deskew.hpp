#pragma once
// Motion undistortion (FAST-LIO's back-propagation): each point of a scan was measured from the pose the
// body had at the point's own time; it is moved to the LiDAR frame at the scan end,
//   p_end = T_il^-1 T_wb(end)^-1 T_wb(t) T_il p,
// with T_wb(t) from the IMU-propagated track at t: the step holding t, advanced by its constant rate and
// acceleration (the same motion model as the propagation, so the end pose is the track's last pose).
#include <vector>

#include <Eigen/Core>

#include "common/lio/ImuIntegration.hpp"
#include "common/lio/LioTypes.hpp"

namespace thermolio::lio {

struct BodyPose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

// The body pose at t_ns from the track (non-empty, in time order); times before the first step are
// clamped to it, after the end to the end pose.
BodyPose pose_at(const std::vector<ImuPose>& track, int64_t t_ns);

// Deskews every point (sorted by stamp, as scans are) to the track's end; out is overwritten.
void deskew_to_end(const std::vector<LidarPoint>& points, const std::vector<ImuPose>& track,
                   const Eigen::Matrix3d& R_il, const Eigen::Vector3d& t_il, std::vector<Eigen::Vector3f>& out);

}  // namespace thermolio::lio
