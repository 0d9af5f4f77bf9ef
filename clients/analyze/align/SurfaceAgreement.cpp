#include "clients/analyze/align/SurfaceAgreement.hpp"

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "clients/analyze/align/PclCloud.hpp"

namespace thermolio::analyze::align {

struct SurfaceIndex::Tree {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
};

SurfaceIndex::SurfaceIndex(const AlignCloud& a) : a_(a), tree_(std::make_unique<Tree>()) {
  if (!a.has_normals())
    throw std::invalid_argument("SurfaceIndex: cloud A needs its normals (estimate_normals)");
  tree_->tree.setInputCloud(to_pcl(a.points_m));
}

SurfaceIndex::~SurfaceIndex() = default;

SurfaceAgreement SurfaceIndex::agreement(const AlignCloud& b, const Eigen::Isometry3d& a_from_b,
                                         const AgreementTolerance& tolerance) const {
  SurfaceAgreement s;
  s.points = b.size();
  if (b.size() == 0) return s;
  const Eigen::Isometry3f T = a_from_b.cast<float>();
  const float neighbour_sq =
      static_cast<float>(tolerance.neighbour_distance_m * tolerance.neighbour_distance_m);
  pcl::Indices nearest(1);
  std::vector<float> distance_sq(1);
  // Inliers with a normal, for the constraint: point (in A) and A's normal there.
  std::vector<Eigen::Vector3d> at, normal;
  double sum_sq = 0;
  for (const Eigen::Vector3f& p : b.points_m) {
    pcl::PointXYZ q;
    q.getVector3fMap() = T * p;
    if (tree_->tree.nearestKSearch(q, 1, nearest, distance_sq) < 1 || distance_sq[0] > neighbour_sq) continue;
    const auto j = static_cast<std::size_t>(nearest[0]);
    const Eigen::Vector3f& n = a_.normals[j];
    const Eigen::Vector3f offset = q.getVector3fMap() - a_.points_m[j];
    const bool has_normal = n != Eigen::Vector3f::Zero();
    const double e = has_normal ? std::abs(n.dot(offset)) : offset.norm();
    if (e > tolerance.surface_distance_m) continue;
    ++s.inliers;
    sum_sq += e * e;
    if (has_normal) {
      at.push_back(q.getVector3fMap().cast<double>());
      normal.push_back(n.cast<double>());
    }
  }
  s.overlap_fraction = static_cast<double>(s.inliers) / static_cast<double>(s.points);
  if (s.inliers == 0) return s;
  s.fitness_m2 = sum_sq / static_cast<double>(s.inliers);
  s.rmse_m = std::sqrt(s.fitness_m2);
  if (at.size() < 4) return s;

  // Point-to-plane Jacobian of each inlier in (x, y, z, yaw about the inliers' centroid): n and
  // ((p - c) x n)_z, the latter divided by the RMS horizontal radius r so that a unit yaw step is the
  // displacement of a typical inlier.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : at) centroid += p;
  centroid /= static_cast<double>(at.size());
  double radius_sq = 0;
  for (const Eigen::Vector3d& p : at) radius_sq += (p - centroid).head<2>().squaredNorm();
  const double radius = std::sqrt(radius_sq / static_cast<double>(at.size()));
  Eigen::Matrix4d H = Eigen::Matrix4d::Zero();
  for (std::size_t i = 0; i < at.size(); ++i) {
    const Eigen::Vector3d d = at[i] - centroid;
    Eigen::Vector4d J;
    J.head<3>() = normal[i];
    J(3) = radius > 0 ? (d.x() * normal[i].y() - d.y() * normal[i].x()) / radius : 0.0;
    H.noalias() += J * J.transpose();
  }
  H /= static_cast<double>(at.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(H);
  s.weakest_constraint = std::max(0.0, eigen.eigenvalues()(0));
  const Eigen::Vector4d v = eigen.eigenvectors().col(0).cwiseAbs();
  static const char* const kAxes[] = {"x", "y", "z", "yaw"};
  Eigen::Index axis = 0;
  v.maxCoeff(&axis);
  s.weakest_direction = kAxes[axis];
  return s;
}

}  // namespace thermolio::analyze::align
