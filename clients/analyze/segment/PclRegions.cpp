#include "clients/analyze/segment/PclRegions.hpp"

#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>

namespace thermolio::analyze::segment {

namespace {
constexpr int kGroundRansacIterations = 500;  // also for the planes of a region
}  // namespace

std::optional<GroundPlane> fit_ground_plane(std::span<const Eigen::Vector3d> points, double max_tilt_deg,
                                            double distance_m) {
  if (points.size() < 3) return std::nullopt;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  // About the first point: float coordinates far from the origin would cost the plane its millimetres.
  const Eigen::Vector3d origin = points[0];
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3f q = (p - origin).cast<float>();
    cloud->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setAxis(Eigen::Vector3f::UnitZ());
  sac.setEpsAngle(max_tilt_deg * kRadPerDeg);
  sac.setDistanceThreshold(distance_m);
  sac.setMaxIterations(kGroundRansacIterations);
  sac.setOptimizeCoefficients(true);
  sac.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  sac.segment(inliers, coefficients);
  if (inliers.indices.empty() || coefficients.values.size() != 4) return std::nullopt;
  Eigen::Vector3d n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  double d = coefficients.values[3];
  const double norm = n.norm();
  if (!(norm > 0)) return std::nullopt;
  n /= norm;
  d /= norm;
  if (n.z() < 0) {
    n = -n;
    d = -d;
  }
  return GroundPlane{n, d - n.dot(origin)};
}

std::vector<std::vector<uint32_t>> grow_regions(const VoxelCells& voxel_cells, std::span<const uint32_t> cells,
                                                const RegionGrowingOptions& options) {
  std::vector<std::vector<uint32_t>> regions;
  if (cells.empty()) return regions;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  cloud->reserve(cells.size());
  normals->reserve(cells.size());
  const Eigen::Vector3d origin = voxel_cells.centroid_m(cells[0]);
  for (const uint32_t c : cells) {
    const Eigen::Vector3f p = (voxel_cells.centroid_m(c) - origin).cast<float>();
    const Eigen::Vector3f& n = voxel_cells.normal(c);
    cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    normals->push_back(pcl::Normal(n.x(), n.y(), n.z(), voxel_cells.curvature(c)));
  }
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  growing.setMinClusterSize(options.min_cells);
  growing.setMaxClusterSize(static_cast<int>(cells.size()));
  growing.setSearchMethod(tree);
  growing.setNumberOfNeighbours(static_cast<unsigned int>(options.neighbours));
  growing.setInputCloud(cloud);
  growing.setInputNormals(normals);
  growing.setSmoothnessThreshold(static_cast<float>(options.smoothness_deg * kRadPerDeg));
  growing.setCurvatureThreshold(static_cast<float>(options.curvature));
  std::vector<pcl::PointIndices> clusters;
  growing.extract(clusters);
  regions.reserve(clusters.size());
  for (const pcl::PointIndices& cluster : clusters) {
    std::vector<uint32_t> region;
    region.reserve(cluster.indices.size());
    for (const int i : cluster.indices) region.push_back(cells[static_cast<std::size_t>(i)]);
    regions.push_back(std::move(region));
  }
  return regions;
}

std::vector<std::vector<uint32_t>> split_planes(const VoxelCells& voxel_cells, const std::vector<uint32_t>& region,
                                                double distance_m, std::size_t min_cells) {
  std::vector<std::vector<uint32_t>> planes;
  std::vector<uint32_t> rest = region;
  while (rest.size() >= min_cells) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    const Eigen::Vector3d origin = voxel_cells.centroid_m(rest[0]);
    for (const uint32_t c : rest) {
      const Eigen::Vector3f p = (voxel_cells.centroid_m(c) - origin).cast<float>();
      cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    }
    pcl::SACSegmentation<pcl::PointXYZ> sac;
    sac.setModelType(pcl::SACMODEL_PLANE);
    sac.setMethodType(pcl::SAC_RANSAC);
    sac.setDistanceThreshold(distance_m);
    sac.setMaxIterations(kGroundRansacIterations);
    sac.setInputCloud(cloud);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coefficients;
    sac.segment(inliers, coefficients);
    if (inliers.indices.size() < min_cells) break;
    std::vector<uint8_t> in(rest.size(), 0);
    for (const int i : inliers.indices) in[static_cast<std::size_t>(i)] = 1;
    std::vector<uint32_t> plane, left;
    for (std::size_t i = 0; i < rest.size(); ++i) (in[i] ? plane : left).push_back(rest[i]);
    planes.push_back(std::move(plane));
    rest = std::move(left);
  }
  if (planes.empty()) return {region};
  // What is left over (fewer than min_cells) goes with the last plane rather than nowhere.
  planes.back().insert(planes.back().end(), rest.begin(), rest.end());
  return planes;
}

}  // namespace thermolio::analyze::segment
