#pragma once
// The LIO's recent output as the online extrinsic refinement needs it: the world points of the last tracked
// scans (already deskewed, lio::ScanResult::world_points_m) and the IMU-rate body poses across them
// (fusion::PoseTrack), so that the points about a thermal frame's exposure can be moved into the LiDAR frame
// at that exposure - what a rig standing still accumulates for the offline solver, gathered on the move.
// A scan that seeds a new LIO map, or one that is not tracked, starts over: the world frame changed.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "common/fusion/PoseTrack.hpp"
#include "common/lio/LioState.hpp"

namespace thermolio::calib {

class LioCloudWindow {
 public:
  // Scans ending more than keep_s before the newest are dropped. Throws std::invalid_argument when keep_s is
  // not positive.
  explicit LioCloudWindow(double keep_s);

  // Copies the scan's finite world points and its body track; returns false (and clears) when the scan
  // starts a new world frame or is not tracked.
  bool add_scan(const lio::ScanResult& scan);

  // Whether scans cover [t - half_window_s, t + half_window_s] and the pose track covers t.
  bool covers(int64_t stamp_ns, double half_window_s) const;
  // Whether every scan overlapping that window was tracked with a well-constrained pose (LioStatus Tracking,
  // not Degenerate): a view built across a degenerate stretch mixes points placed by an uncertain pose.
  bool well_constrained(int64_t stamp_ns, double half_window_s) const;
  // The body pose at stamp_ns (interpolated), nullopt outside the track.
  std::optional<Eigen::Isometry3d> T_world_body(int64_t stamp_ns) const {
    return track_.T_world_body(stamp_ns);
  }

  // The points of the scans that overlap [t - half_window_s, t + half_window_s], in the frame `T_frame_world`
  // maps the world into (e.g. the LiDAR at the exposure: T_lidar_body * T_world_body(t)^-1).
  std::vector<Eigen::Vector3f> points_in(const Eigen::Isometry3d& T_frame_world, int64_t stamp_ns,
                                         double half_window_s) const;

  int64_t newest_end_ns() const { return scans_.empty() ? 0 : scans_.back().end_ns; }
  std::size_t scans() const { return scans_.size(); }
  void clear();

 private:
  struct Scan {
    int64_t start_ns = 0, end_ns = 0;
    bool well_constrained = false;        // LioStatus::Tracking
    std::vector<Eigen::Vector3f> points;  // world
  };
  double keep_s_;
  std::deque<Scan> scans_;
  fusion::PoseTrack track_;
};

}  // namespace thermolio::calib
