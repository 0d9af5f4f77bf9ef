#pragma once
// Per-point surface normals for the incidence weight of the fusion (ObservationWeight): one plane per coarse
// voxel (FusionConfig::normal_voxel_m, 0.25 m), fitted to the voxel's points by their covariance, the
// normal being the eigenvector of the smallest eigenvalue (common/geometry's plane fit). O(N): one pass into
// a voxel grid of point moments, one eigen-solve per voxel, one pass out. A voxel yields no normal (zero
// vector for all its points) when it holds too few points or is not planar (see SurfaceNormalParameters):
// edges, corners, vegetation; the fusion then uses incidence weight 1.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

namespace thermolio::fusion {

struct SurfaceNormalParameters {
  // Fewer points than this give no normal (a 0.25 m voxel on a wall at 10 m holds ~30 points of an Avia
  // scan).
  std::size_t min_points = 5;
  // Planar when lambda_min <= max_thickness_ratio * lambda_mid: thickness std at most 0.45 of the in-plane
  // spread std. Range noise of 2 cm on a 0.25 m voxel gives a ratio ~0.08; a corner of two perpendicular
  // planes sharing a voxel half and half gives 0.5 (rejected).
  double max_thickness_ratio = 0.2;
  // Not collinear: lambda_mid >= min_spread_ratio * lambda_max (a single scan line gives no plane).
  double min_spread_ratio = 0.01;
  // Enough support: the in-plane spread (sqrt(lambda_mid)) at least this fraction of the voxel edge. A full
  // voxel has 0.29; a sliver the surface only clips would fit its few points' noise, not the surface.
  double min_spread_fraction = 0.08;
};

// normals_out is resized to points.size(): unit normals oriented towards `viewpoint` (n . (viewpoint -
// voxel centroid) >= 0), or zero. Non-finite points get zero and do not take part. Throws
// std::invalid_argument when voxel_m is not positive and finite.
void estimate_normals(std::span<const Eigen::Vector3f> points, double voxel_m,
                      const Eigen::Vector3f& viewpoint, std::vector<Eigen::Vector3f>& normals_out);
void estimate_normals(std::span<const Eigen::Vector3f> points, double voxel_m,
                      const Eigen::Vector3f& viewpoint, std::vector<Eigen::Vector3f>& normals_out,
                      const SurfaceNormalParameters& parameters);

}  // namespace thermolio::fusion
