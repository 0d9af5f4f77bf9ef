#pragma once
// First and second moments of a set of points, accumulated one point at a time (a voxel's points arrive
// scattered through a scan), in double about the first point: world coordinates far from the origin would
// otherwise lose the few-mm spread of a neighbourhood to cancellation.
#include <Eigen/Core>
#include <cstddef>

namespace thermolio::geometry {

class PointMoments {
 public:
  // p must be finite (a non-finite point would poison every moment).
  void add(const Eigen::Vector3d& p) {
    if (count_ == 0) reference_ = p;
    const Eigen::Vector3d d = p - reference_;
    sum_ += d;
    sum_outer_.noalias() += d * d.transpose();
    ++count_;
  }

  std::size_t count() const { return count_; }
  // Mean of the points; only with count() > 0.
  Eigen::Vector3d mean() const;
  // Covariance (1/n normalised) of the points; only with count() > 0.
  Eigen::Matrix3d covariance() const;

 private:
  Eigen::Vector3d reference_ = Eigen::Vector3d::Zero();  // the first point
  Eigen::Vector3d sum_ = Eigen::Vector3d::Zero();        // of p - reference_
  Eigen::Matrix3d sum_outer_ = Eigen::Matrix3d::Zero();  // of (p - reference_)(p - reference_)^T
  std::size_t count_ = 0;
};

}  // namespace thermolio::geometry
