#include "common/geometry/PlaneFit.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace thermolio::geometry {
namespace {

struct Eigen3 {
  Eigen::Vector3d values{0, 0, 0};  // ascending
  Eigen::Vector3d smallest_vector{0, 0, 1};
  bool ok = false;
};

// The smallest eigenvalue of a symmetric positive semi-definite 3x3 matrix and its eigenvector, without a
// general eigen solver (tests/unit/common/geometry/PlaneFitTest.cpp checks it against Eigen's iterative solver).
// Eigenvalues are the roots of p(l) = l^3 - a l^2 + b l - c (a = trace, b = sum of principal 2x2 minors,
// c = det). p has only real roots, so Newton's method started left of all of them climbs monotonically to
// the smallest (quadratically once near it; a patch's normal eigenvalue is far below the other two, so 3-5
// steps). The other two follow from the deflated quadratic, and the eigenvector is the largest cross product
// of two rows of S - l0 I (a rank-2 matrix whose rows span the plane orthogonal to it).
Eigen3 smallest_newton(const Eigen::Matrix3d& S) {
  Eigen3 r;
  const double a = S.trace();
  if (!(a > 0) || !std::isfinite(a)) return r;
  const double b = S(0, 0) * S(1, 1) - S(0, 1) * S(0, 1) + S(0, 0) * S(2, 2) - S(0, 2) * S(0, 2) +
                   S(1, 1) * S(2, 2) - S(1, 2) * S(1, 2);
  const double c = S.determinant();
  double l = -1e-9 * a;  // left of every root, also when rounding made the smallest slightly negative
  for (int i = 0; i < 40; ++i) {
    const double p = ((l - a) * l + b) * l - c;
    const double dp = (3 * l - 2 * a) * l + b;
    if (!(dp > 0)) break;  // at (or past) a double root: l is as good as it gets
    const double step = p / dp;
    l -= step;
    if (std::abs(step) <= 1e-13 * a) break;
  }
  const double l0 = std::max(l, 0.0);
  const double sum = a - l0;
  const double product = std::max(b - l0 * sum, 0.0);
  const double disc = std::max(sum * sum - 4 * product, 0.0);
  const double l2 = 0.5 * (sum + std::sqrt(disc));
  const double l1 = l2 > 0 ? product / l2 : 0;
  r.values = {l0, l1, l2};
  const Eigen::Matrix3d M = S - l0 * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d c01 = M.row(0).transpose().cross(M.row(1).transpose());
  const Eigen::Vector3d c02 = M.row(0).transpose().cross(M.row(2).transpose());
  const Eigen::Vector3d c12 = M.row(1).transpose().cross(M.row(2).transpose());
  const double n01 = c01.squaredNorm(), n02 = c02.squaredNorm(), n12 = c12.squaredNorm();
  const double best = std::max({n01, n02, n12});
  if (!(best > 0)) return r;
  r.smallest_vector = (best == n01 ? c01 : best == n02 ? c02 : c12) / std::sqrt(best);
  r.ok = true;
  return r;
}

Eigen3 iterative(const Eigen::Matrix3d& S) {
  Eigen3 r;
  // Iterative, not computeDirect: the closed form loses the smallest eigenvector's accuracy on thin,
  // well-spread sets.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(S);
  if (solver.info() != Eigen::Success) return r;
  r.values = solver.eigenvalues();
  r.smallest_vector = solver.eigenvectors().col(0).normalized();
  r.ok = true;
  return r;
}

bool shape_passes(const Eigen::Vector3d& l, const PlaneFitOptions& o) {
  if (!(l(2) > 0)) return false;  // coincident points: no direction at all
  if (o.min_spread_ratio > 0 && !(l(1) >= o.min_spread_ratio * l(2))) return false;
  if (o.min_spread_m > 0 && !(l(1) >= o.min_spread_m * o.min_spread_m)) return false;
  if (std::isfinite(o.max_thickness_ratio) && !(std::max(0.0, l(0)) <= o.max_thickness_ratio * l(1)))
    return false;
  return true;
}

template <typename Scalar>
std::optional<Plane> fit_points(std::span<const Eigen::Matrix<Scalar, 3, 1>> points,
                                const PlaneFitOptions& o) {
  if (points.size() < std::max<std::size_t>(o.min_points, 3) || !(o.max_point_distance_m >= 0))
    return std::nullopt;
  PointMoments moments;
  for (const auto& p : points) {
    if (!p.allFinite()) return std::nullopt;
    moments.add(p.template cast<double>());
  }
  const std::optional<Plane> plane = fit_plane(moments, o);
  if (!plane || std::isinf(o.max_point_distance_m)) return plane;
  for (const auto& p : points) {
    if (std::abs(plane->normal.dot(p.template cast<double>() - plane->centroid_m)) > o.max_point_distance_m)
      return std::nullopt;
  }
  return plane;
}

}  // namespace

std::optional<Plane> fit_plane(const PointMoments& moments, const PlaneFitOptions& options) {
  if (moments.count() < std::max<std::size_t>(options.min_points, 3)) return std::nullopt;
  const Eigen::Matrix3d covariance = moments.covariance();
  const Eigen3 eig = options.solver == PlaneEigenSolver::kSmallestNewton ? smallest_newton(covariance)
                                                                         : iterative(covariance);
  if (!eig.ok || !shape_passes(eig.values, options)) return std::nullopt;
  Plane plane;
  plane.normal = eig.smallest_vector;
  plane.centroid_m = moments.mean();
  plane.eigenvalues_m2 = eig.values;
  return plane;
}

std::optional<Plane> fit_plane(std::span<const Eigen::Vector3f> points, const PlaneFitOptions& options) {
  return fit_points(points, options);
}

std::optional<Plane> fit_plane(std::span<const Eigen::Vector3d> points, const PlaneFitOptions& options) {
  return fit_points(points, options);
}

}  // namespace thermolio::geometry
