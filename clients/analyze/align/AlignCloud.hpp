#pragma once
// What the alignment works on: a session's map thinned to one point per cube of side leaf_m
// (geometry::VoxelDownsampler: real voxel positions, not centroids) and, when the session has its trajectory,
// where the rig was when it first observed each kept voxel (the free-space check casts its ray from there).
// Frame: the session's LIO world (gravity-aligned, z up). Plain data; no PCL here.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "clients/analyze/trajectory/TumTrajectory.hpp"
#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze::align {

struct AlignCloud {
  std::vector<Eigen::Vector3f> points_m;
  // Empty (no trajectory), or one per point: the body's position at the voxel's first observation; NaN for
  // a voxel first seen outside the trajectory's span (more than max_viewpoint_gap_s away from it).
  std::vector<Eigen::Vector3f> viewpoints_m;
  // Empty until estimate_normals() (CloudNormals.hpp), then one per point: the unit surface normal, turned
  // towards the point's viewpoint (towards the frame's origin, where the session started, without one); zero
  // where the neighbourhood gave none. curvature: the surface variation lambda_min / (sum of lambdas) of the
  // neighbourhood, 0 on a plane, 1/3 at most; NaN where there is no normal.
  std::vector<Eigen::Vector3f> normals;
  std::vector<float> curvature;

  std::size_t size() const { return points_m.size(); }
  bool has_viewpoints() const { return !points_m.empty() && viewpoints_m.size() == points_m.size(); }
  bool has_normals() const { return !points_m.empty() && normals.size() == points_m.size(); }
};

// The voxels thinned to leaf_m; with `trajectory` (may be null), each kept voxel's viewpoint. Voxels with a
// non-finite position are dropped. Throws std::invalid_argument unless leaf_m is positive and finite.
AlignCloud thin_voxels(std::span<const fusion::VoxelRecord> voxels, float leaf_m,
                       const Trajectory* trajectory, double max_viewpoint_gap_s = 1.0);
// A coarser level of a cloud (its viewpoints kept with their points; normals are not: a coarser level needs
// its own, over a larger neighbourhood).
AlignCloud thin_cloud(const AlignCloud& cloud, float leaf_m);

// The body's position at stamp_ns, linear between the two poses around it; NaN when the stamp lies more than
// max_gap_s before the first or after the last pose. `trajectory` is sorted by stamp (read_tum_trajectory's
// guarantee) and not empty.
Eigen::Vector3f position_at(const Trajectory& trajectory, int64_t stamp_ns, double max_gap_s);

}  // namespace thermolio::analyze::align
