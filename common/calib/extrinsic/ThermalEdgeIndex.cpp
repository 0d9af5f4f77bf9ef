#include "common/calib/extrinsic/ThermalEdgeIndex.hpp"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <algorithm>

namespace thermolio::calib {

// PCL's FLANN k-d tree (a single exact tree); the pixels are points on the z = 0 plane.
struct ThermalEdgeIndex::Impl {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
};

ThermalEdgeIndex::ThermalEdgeIndex(const ThermalEdges& edges) : pixels_(edges.pixels) {
  if (pixels_.empty()) return;
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(pixels_.size());
  for (const auto& p : pixels_) cloud->emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0F);
  impl_ = std::make_unique<Impl>();
  impl_->tree.setSortedResults(true);
  impl_->tree.setInputCloud(cloud);
}

ThermalEdgeIndex::~ThermalEdgeIndex() = default;

std::vector<EdgeNeighbour> ThermalEdgeIndex::nearest(const Eigen::Vector2d& query, int k,
                                                     double radius_px) const {
  std::vector<EdgeNeighbour> out;
  if (!impl_ || k <= 0 || !query.allFinite()) return out;
  const pcl::PointXYZ q(static_cast<float>(query.x()), static_cast<float>(query.y()), 0.0F);
  std::vector<int> indices;
  std::vector<float> squared;
  impl_->tree.nearestKSearch(q, k, indices, squared);
  out.reserve(indices.size());
  for (const int i : indices) {
    if (i < 0) continue;
    // Distances again in double from the stored pixels (the tree works in float).
    const double distance = (pixels_[static_cast<std::size_t>(i)] - query).norm();
    if (distance <= radius_px) out.push_back({static_cast<std::size_t>(i), distance});
  }
  std::sort(out.begin(), out.end(),
            [](const EdgeNeighbour& a, const EdgeNeighbour& b) { return a.distance_px < b.distance_px; });
  return out;
}

}  // namespace thermolio::calib
