#include "common/calib/lidar_edges/PlaneFit.hpp"

#include <pcl/features/normal_3d.h>
#include <pcl/octree/octree_pointcloud_voxelcentroid.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <span>

#include "common/geometry/PlaneFit.hpp"

namespace thermolio::calib {
namespace {

// Least-squares plane (PCA, common/geometry) of the points with the given mask, facing the sensor at the
// origin; false when fewer than 3 (or all coincident).
bool least_squares_plane(const std::vector<Eigen::Vector3d>& points, const std::vector<bool>& use,
                         FittedPlane& out) {
  std::vector<Eigen::Vector3d> used;
  used.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (use[i]) used.push_back(points[i]);
  }
  geometry::PlaneFitOptions options;
  options.min_spread_ratio = 0;  // region growing already gave a smooth surface; the inlier passes judge it
  options.solver = geometry::PlaneEigenSolver::kIterative;
  const std::optional<geometry::Plane> plane =
      geometry::fit_plane(std::span<const Eigen::Vector3d>(used), options);
  if (!plane) return false;
  Eigen::Vector3d normal = plane->normal;
  if (normal.dot(plane->centroid_m) > 0) normal = -normal;  // face the sensor at the origin
  out.normal = normal;
  out.offset_m = -normal.dot(plane->centroid_m);
  return true;
}

}  // namespace

std::vector<Eigen::Vector3d> voxel_centroids(const std::vector<Eigen::Vector3f>& points_m,
                                             double voxel_size_m) {
  if (!(voxel_size_m > 0)) throw std::invalid_argument("voxel_centroids: voxel_size_m must be > 0");
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points_m.size());
  for (const Eigen::Vector3f& p : points_m) {
    if (p.allFinite()) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  std::vector<Eigen::Vector3d> out;
  if (cloud->empty()) return out;
  // An octree rather than pcl::VoxelGrid: VoxelGrid refuses grids whose voxel count overflows 32 bits,
  // which a 60 m scan at 3 cm does.
  pcl::octree::OctreePointCloudVoxelCentroid<pcl::PointXYZ> octree(voxel_size_m);
  octree.setInputCloud(cloud);
  octree.addPointsFromInputCloud();
  pcl::PointCloud<pcl::PointXYZ>::VectorType centroids;
  octree.getVoxelCentroids(centroids);
  out.reserve(centroids.size());
  for (const pcl::PointXYZ& c : centroids) out.emplace_back(c.x, c.y, c.z);
  return out;
}

std::vector<FittedPlane> fit_planes(const std::vector<Eigen::Vector3d>& voxels_m,
                                    const LidarEdgeConfig& config) {
  config.validate();
  std::vector<FittedPlane> planes;
  if (voxels_m.size() < std::size_t(config.min_plane_points)) return planes;

  auto all = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  all->reserve(voxels_m.size());
  for (const Eigen::Vector3d& p : voxels_m)
    all->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  auto normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setSearchMethod(tree);
  estimation.setInputCloud(all);
  estimation.setRadiusSearch(config.normal_radius_m);
  estimation.setViewPoint(0, 0, 0);
  estimation.compute(*normals);

  // Region growing needs finite normals everywhere: isolated voxels (too few neighbours) are left out.
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  auto cloud_normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
  for (std::size_t i = 0; i < all->size(); ++i) {
    const pcl::Normal& n = (*normals)[i];
    if (std::isfinite(n.normal_x) && std::isfinite(n.normal_y) && std::isfinite(n.normal_z) &&
        std::isfinite(n.curvature)) {
      cloud->push_back((*all)[i]);
      cloud_normals->push_back(n);
    }
  }
  if (cloud->size() < std::size_t(config.min_plane_points)) return planes;

  auto region_tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  growing.setMinClusterSize(config.min_plane_points);
  growing.setMaxClusterSize(std::numeric_limits<int>::max());
  growing.setSearchMethod(region_tree);
  growing.setNumberOfNeighbours(config.region_neighbours);
  growing.setInputCloud(cloud);
  growing.setInputNormals(cloud_normals);
  growing.setSmoothnessThreshold(float(config.smoothness_threshold_deg * std::numbers::pi / 180.0));
  growing.setCurvatureThreshold(float(config.curvature_threshold));
  std::vector<pcl::PointIndices> regions;
  growing.extract(regions);

  for (const pcl::PointIndices& region : regions) {
    std::vector<Eigen::Vector3d> points;
    points.reserve(region.indices.size());
    for (const int i : region.indices) {
      const pcl::PointXYZ& p = (*cloud)[std::size_t(i)];
      points.emplace_back(p.x, p.y, p.z);
    }
    // Fit, drop the voxels beyond the inlier distance (region growing lets a smooth bend in), fit again.
    std::vector<bool> use(points.size(), true);
    FittedPlane plane;
    bool ok = least_squares_plane(points, use, plane);
    for (int pass = 0; ok && pass < 2; ++pass) {
      for (std::size_t i = 0; i < points.size(); ++i) {
        use[i] = std::abs(plane.signed_distance_m(points[i])) <= config.plane_inlier_distance_m;
      }
      ok = least_squares_plane(points, use, plane);
    }
    if (!ok) continue;
    double sum2 = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double d = plane.signed_distance_m(points[i]);
      if (std::abs(d) <= config.plane_inlier_distance_m) {
        plane.inliers_m.push_back(points[i]);
        sum2 += d * d;
      }
    }
    if (plane.inliers_m.size() < std::size_t(config.min_plane_points)) continue;
    plane.rms_m = std::sqrt(sum2 / double(plane.inliers_m.size()));
    if (plane.rms_m > config.max_plane_rms_m) continue;
    planes.push_back(std::move(plane));
  }
  return planes;
}

}  // namespace thermolio::calib
