#pragma once
// Test support: point sets whose plane is known, and the plain two-pass mean and covariance of a set (the
// independent truth the plane-fit and point-moment tests compare with). Shared by tests/unit/common/geometry
// and tests/unit/common/lio.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <vector>

namespace thermolio::test {

// n points in a square patch of half-side half_m around `centre` on the plane through it with the unit
// `normal`, displaced along the normal by N(0, sigma_m) (none for sigma_m 0).
inline std::vector<Eigen::Vector3d> plane_patch(const Eigen::Vector3d& normal, const Eigen::Vector3d& centre,
                                                double half_m, double sigma_m, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-half_m, half_m);
  std::normal_distribution<double> noise(0, sigma_m);
  const Eigen::Vector3d a = normal.unitOrthogonal();
  const Eigen::Vector3d b = normal.cross(a);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i)
    pts.push_back(centre + u(rng) * a + u(rng) * b + (sigma_m > 0 ? noise(rng) : 0.0) * normal);
  return pts;
}

struct TwoPassMoments {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // population (divided by the count)
};

// The mean, then the covariance about it, in double (float points are widened exactly).
template <typename Point>
TwoPassMoments two_pass_moments(const std::vector<Point>& points) {
  TwoPassMoments m;
  for (const auto& p : points) m.mean += p.template cast<double>();
  m.mean /= double(points.size());
  for (const auto& p : points) {
    const Eigen::Vector3d d = p.template cast<double>() - m.mean;
    m.covariance += d * d.transpose();
  }
  m.covariance /= double(points.size());
  return m;
}

}  // namespace thermolio::test
