#include "clients/analyze/align/CloudNormals.hpp"

#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "clients/analyze/align/PclCloud.hpp"

namespace thermolio::analyze::align {

void estimate_normals(AlignCloud& cloud, double radius_m) {
  if (!(radius_m > 0) || !std::isfinite(radius_m))
    throw std::invalid_argument("estimate_normals: radius_m = " + std::to_string(radius_m) + " must be > 0");
  const auto points = to_pcl(cloud.points_m);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(points);
  estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  estimation.setRadiusSearch(radius_m);
  estimation.setViewPoint(0, 0, 0);  // the frame's origin; turned per point below when viewpoints are known
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);

  const bool per_point = cloud.has_viewpoints();
  cloud.normals.assign(cloud.size(), Eigen::Vector3f::Zero());
  cloud.curvature.assign(cloud.size(), std::numeric_limits<float>::quiet_NaN());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    Eigen::Vector3f n = normals[i].getNormalVector3fMap();
    if (!n.allFinite() || n.squaredNorm() < 0.5f) continue;
    if (per_point && cloud.viewpoints_m[i].allFinite() &&
        n.dot(cloud.viewpoints_m[i] - cloud.points_m[i]) < 0)
      n = -n;
    cloud.normals[i] = n.normalized();
    cloud.curvature[i] = normals[i].curvature;
  }
}

}  // namespace thermolio::analyze::align
