#include "common/lio/PlaneFit.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace thermolio::lio {

std::optional<Plane> fit_plane(std::span<const Eigen::Vector3f> points, float max_distance_m) {
  if (points.size() < 3 || !(max_distance_m >= 0)) return std::nullopt;
  // Accumulate about the first point in double: world coordinates far from the origin would otherwise
  // lose the few-mm spread of a neighbourhood to float cancellation.
  const Eigen::Vector3d origin = points[0].cast<double>();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_outer = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - origin;
    if (!d.allFinite()) return std::nullopt;
    sum += d;
    sum_outer.noalias() += d * d.transpose();
  }
  const double n = static_cast<double>(points.size());
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Matrix3d covariance = sum_outer / n - mean * mean.transpose();
  // The closed-form 3x3 solver: ~10x faster than the iterative one, and exact enough in double for the
  // smallest eigenvector of a well-spread patch (this runs thousands of times per LIO iteration).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(covariance);
  const Eigen::Vector3d& lambda = eig.eigenvalues();  // ascending
  // Degenerate: the points spread in fewer than two directions (coincident or collinear), so no unique
  // plane. 1e-4 = a spread across the line under 1 % of the spread along it.
  if (!(lambda(2) > 0) || lambda(1) < 1e-4 * lambda(2)) return std::nullopt;
  const Eigen::Vector3d normal = eig.eigenvectors().col(0).normalized();
  const Eigen::Vector3d centroid = origin + mean;
  Plane plane;
  plane.normal = normal.cast<float>();
  plane.offset = static_cast<float>(-normal.dot(centroid));
  for (const Eigen::Vector3f& p : points) {
    if (std::abs(normal.dot(p.cast<double>() - centroid)) > max_distance_m) return std::nullopt;
  }
  return plane;
}

}  // namespace thermolio::lio
