#include "common/lio/PlaneFit.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace thermolio::lio {
namespace {

// The smallest eigenvalue of a symmetric positive semi-definite 3x3 matrix and its eigenvector, without a
// general eigen solver. This runs for every residual of every LIO iteration (~10^4 per scan): a whole
// 5-point fit took ~235 ns with Eigen's closed-form SelfAdjointEigenSolver::computeDirect (atan2, cos, sin
// and all three vectors), ~135 ns with this (CPU time, this host). tests/unit/lio_map/PlaneFitTest.cpp checks
// it against Eigen's iterative solver.
//
// Eigenvalues are the roots of p(l) = l^3 - a l^2 + b l - c (a = trace, b = sum of principal 2x2 minors,
// c = det). p has only real roots, so Newton's method started left of all of them climbs monotonically to
// the smallest (quadratically once near it; a patch's normal eigenvalue is far below the other two, so 3-5
// steps). The other two follow from the deflated quadratic, and the eigenvector is the largest cross product
// of two rows of S - l0 I (a rank-2 matrix whose rows span the plane orthogonal to it).
struct SmallestEigen {
  double l0 = 0, l1 = 0, l2 = 0;  // ascending
  Eigen::Vector3d vector{0, 0, 1};
  bool ok = false;
};

SmallestEigen smallest_eigen(const Eigen::Matrix3d& S) {
  SmallestEigen r;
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
  r.l0 = std::max(l, 0.0);
  const double sum = a - r.l0;
  const double product = std::max(b - r.l0 * sum, 0.0);
  const double disc = std::max(sum * sum - 4 * product, 0.0);
  r.l2 = 0.5 * (sum + std::sqrt(disc));
  r.l1 = r.l2 > 0 ? product / r.l2 : 0;
  const Eigen::Matrix3d M = S - r.l0 * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d c01 = M.row(0).transpose().cross(M.row(1).transpose());
  const Eigen::Vector3d c02 = M.row(0).transpose().cross(M.row(2).transpose());
  const Eigen::Vector3d c12 = M.row(1).transpose().cross(M.row(2).transpose());
  const double n01 = c01.squaredNorm(), n02 = c02.squaredNorm(), n12 = c12.squaredNorm();
  const double best = std::max({n01, n02, n12});
  if (!(best > 0)) return r;
  r.vector = (best == n01 ? c01 : best == n02 ? c02 : c12) / std::sqrt(best);
  r.ok = true;
  return r;
}

}  // namespace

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
  const SmallestEigen eig = smallest_eigen(covariance);
  // Degenerate: the points spread in fewer than two directions (coincident or collinear), so no unique
  // plane. 1e-4 = a spread across the line under 1 % of the spread along it.
  if (!eig.ok || !(eig.l2 > 0) || eig.l1 < 1e-4 * eig.l2) return std::nullopt;
  const Eigen::Vector3d& normal = eig.vector;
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
