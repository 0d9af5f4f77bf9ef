#include "common/calib/extrinsic/ThermalEdgeIndex.hpp"

#include <algorithm>
#include <opencv2/flann.hpp>

namespace thermolio::calib {

struct ThermalEdgeIndex::Impl {
  cv::Mat1f points;  // N x 2, must outlive the index
  cv::flann::Index index;
};

ThermalEdgeIndex::ThermalEdgeIndex(const ThermalEdges& edges) : pixels_(edges.pixels) {
  if (pixels_.empty()) return;
  impl_ = std::make_unique<Impl>();
  impl_->points.create(static_cast<int>(pixels_.size()), 2);
  for (std::size_t i = 0; i < pixels_.size(); ++i) {
    impl_->points(static_cast<int>(i), 0) = static_cast<float>(pixels_[i].x());
    impl_->points(static_cast<int>(i), 1) = static_cast<float>(pixels_[i].y());
  }
  // One randomised k-d tree searched without a check limit is an exact k-d tree search.
  impl_->index.build(impl_->points, cv::flann::KDTreeIndexParams(1), cvflann::FLANN_DIST_L2);
}

ThermalEdgeIndex::~ThermalEdgeIndex() = default;

std::vector<EdgeNeighbour> ThermalEdgeIndex::nearest(const Eigen::Vector2d& query, int k,
                                                     double radius_px) const {
  std::vector<EdgeNeighbour> out;
  if (!impl_ || k <= 0 || !query.allFinite()) return out;
  const int knn = std::min<int>(k, static_cast<int>(pixels_.size()));
  const cv::Mat1f q = (cv::Mat1f(1, 2) << static_cast<float>(query.x()), static_cast<float>(query.y()));
  cv::Mat1i indices(1, knn);
  cv::Mat1f squared(1, knn);
  impl_->index.knnSearch(q, indices, squared, knn, cv::flann::SearchParams(cvflann::FLANN_CHECKS_UNLIMITED));
  out.reserve(static_cast<std::size_t>(knn));
  for (int j = 0; j < knn; ++j) {
    const int i = indices(0, j);
    if (i < 0) continue;
    // Distances again in double from the stored pixels (FLANN works in float).
    const double distance = (pixels_[static_cast<std::size_t>(i)] - query).norm();
    if (distance <= radius_px) out.push_back({static_cast<std::size_t>(i), distance});
  }
  std::sort(out.begin(), out.end(),
            [](const EdgeNeighbour& a, const EdgeNeighbour& b) { return a.distance_px < b.distance_px; });
  return out;
}

}  // namespace thermolio::calib
