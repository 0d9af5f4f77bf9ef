#pragma once
// Planes of a static LiDAR scan (paper §3.3 a): voxel centroids (PCL octree), normals, PCL region growing
// into smooth regions, a least-squares plane per region with outlier voxels dropped. No PCL in this
// header.
#include <Eigen/Core>
#include <vector>

#include "common/calib/lidar_edges/LidarEdgeConfig.hpp"

namespace thermolio::calib {

struct FittedPlane {
  // n . p + offset_m = 0, n unit and facing the sensor (n . p < 0 for points of the plane: the LiDAR at
  // the origin sees the face it points to).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset_m = 0;
  std::vector<Eigen::Vector3d> inliers_m;  // voxel centroids within plane_inlier_distance_m
  double rms_m = 0;                        // of the inliers' distances to the plane

  double signed_distance_m(const Eigen::Vector3d& p) const { return normal.dot(p) + offset_m; }
};

// Voxel centroids of a scan (one per occupied voxel_size_m cube).
std::vector<Eigen::Vector3d> voxel_centroids(const std::vector<Eigen::Vector3f>& points_m, double voxel_size_m);

// Planes of the voxelised scan (see LidarEdgeConfig). Empty when nothing planar is found. Throws
// std::invalid_argument for an invalid config.
std::vector<FittedPlane> fit_planes(const std::vector<Eigen::Vector3d>& voxels_m, const LidarEdgeConfig& config);

}  // namespace thermolio::calib
