#pragma once
// The total-least-squares plane of a set of points: through their mean, the normal the direction of least
// variance (the eigenvector of the covariance's smallest eigenvalue, PCA). The validity tests the callers
// need are options: enough points, a spread in two directions (not collinear, not a sliver), thin (not a
// corner or vegetation), every point close to the plane (FAST-LIO's test that neighbours lie on one plane).
//
// Two eigen solvers: kSmallestNewton (Newton's method on the characteristic polynomial for the smallest
// eigenvalue, the eigenvector from cross products; ~135 ns a 5-point fit against ~235 ns for Eigen's closed
// form, for the LIO's 10^4 fits a scan) and kIterative (Eigen's iterative SelfAdjointEigenSolver, the most
// accurate on thin, well-spread sets; for per-voxel normals and the calibration's planes).
#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>

#include "common/geometry/PointMoments.hpp"

namespace thermolio::geometry {

enum class PlaneEigenSolver { kSmallestNewton, kIterative };

struct PlaneFitOptions {
  std::size_t min_points = 3;  // fewer: no plane (never fewer than 3)
  // Not collinear: lambda_mid >= min_spread_ratio * lambda_max. 0 skips the test (lambda_max > 0, some spread
  // at all, is always required).
  double min_spread_ratio = 1e-4;
  // Enough support: sqrt(lambda_mid) >= min_spread_m. 0 skips the test.
  double min_spread_m = 0;
  // Thin: max(lambda_min, 0) <= max_thickness_ratio * lambda_mid. Infinity skips the test.
  double max_thickness_ratio = std::numeric_limits<double>::infinity();
  // Every point within this distance of the plane (fits from points only). Infinity skips the test; NaN or
  // a negative distance refuses every fit.
  double max_point_distance_m = std::numeric_limits<double>::infinity();
  PlaneEigenSolver solver = PlaneEigenSolver::kIterative;
};

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit; its sign is the solver's (orient it yourself)
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d eigenvalues_m2 = Eigen::Vector3d::Zero();  // of the covariance, ascending
  // normal . x + offset_m() = 0 on the plane.
  double offset_m() const { return -normal.dot(centroid_m); }
  double signed_distance_m(const Eigen::Vector3d& x) const { return normal.dot(x - centroid_m); }
};

// From moments alone (max_point_distance_m is not checked: the points are gone). nullopt when a test fails.
std::optional<Plane> fit_plane(const PointMoments& moments, const PlaneFitOptions& options);
// From the points (moments about the first point); nullopt also for a non-finite point.
std::optional<Plane> fit_plane(std::span<const Eigen::Vector3f> points, const PlaneFitOptions& options);
std::optional<Plane> fit_plane(std::span<const Eigen::Vector3d> points, const PlaneFitOptions& options);

}  // namespace thermolio::geometry
