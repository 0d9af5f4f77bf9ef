#pragma once
// PCL's side of the alignment, for align/*.cpp only (PCL's headers stay out of every other header; the
// library's PCL include folders are private): our points as a pcl::PointCloud.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <span>

namespace thermolio::analyze::align {

inline pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(std::span<const Eigen::Vector3f> points) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) (*cloud)[i].getVector3fMap() = points[i];
  cloud->is_dense = true;  // AlignCloud holds finite points only
  return cloud;
}

}  // namespace thermolio::analyze::align
