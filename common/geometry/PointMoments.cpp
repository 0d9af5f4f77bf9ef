#include "common/geometry/PointMoments.hpp"

namespace thermolio::geometry {

Eigen::Vector3d PointMoments::mean() const { return reference_ + sum_ / static_cast<double>(count_); }

Eigen::Matrix3d PointMoments::covariance() const {
  const double n = static_cast<double>(count_);
  const Eigen::Vector3d mean_offset = sum_ / n;
  return sum_outer_ / n - mean_offset * mean_offset.transpose();
}

}  // namespace thermolio::geometry
