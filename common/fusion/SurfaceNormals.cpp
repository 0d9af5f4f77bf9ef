#include "common/fusion/SurfaceNormals.hpp"

#include <Eigen/Eigenvalues>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace thermolio::fusion {
namespace {

struct Accumulator {
  Eigen::Vector3d reference =
      Eigen::Vector3d::Zero();  // first point: sums relative to it stay well conditioned
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  std::size_t count = 0;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
};

uint64_t hash_key(int64_t x, int64_t y, int64_t z) {
  // 21 bits per axis covers +-1e6 voxels (+-250 km at 0.25 m); a wrapped key only merges far-apart voxels
  // in the hash, the exact key below separates them.
  const uint64_t k = (static_cast<uint64_t>(x) & 0x1FFFFF) | ((static_cast<uint64_t>(y) & 0x1FFFFF) << 21) |
                     ((static_cast<uint64_t>(z) & 0x1FFFFF) << 42);
  return k * 0x9E3779B97F4A7C15ull;
}

}  // namespace

void estimate_normals(std::span<const Eigen::Vector3f> points, double voxel_m,
                      const Eigen::Vector3f& viewpoint, std::vector<Eigen::Vector3f>& normals_out) {
  estimate_normals(points, voxel_m, viewpoint, normals_out, SurfaceNormalParameters{});
}

void estimate_normals(std::span<const Eigen::Vector3f> points, double voxel_m,
                      const Eigen::Vector3f& viewpoint, std::vector<Eigen::Vector3f>& normals_out,
                      const SurfaceNormalParameters& parameters) {
  if (!std::isfinite(voxel_m) || voxel_m <= 0.0) {
    throw std::invalid_argument("estimate_normals: voxel_m must be positive and finite, got " +
                                std::to_string(voxel_m));
  }
  const std::size_t n = points.size();
  normals_out.assign(n, Eigen::Vector3f::Zero());
  if (n == 0) return;

  // Open addressing, load factor <= 0.5: slot -> index into `voxels` (or -1). keys hold the exact voxel.
  const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(16, 2 * n));
  const std::size_t mask = capacity - 1;
  std::vector<int32_t> slots(capacity, -1);
  std::vector<Eigen::Matrix<int64_t, 3, 1>> keys;
  std::vector<Accumulator> voxels;
  std::vector<int32_t> voxel_of_point(n, -1);
  const double inverse = 1.0 / voxel_m;
  constexpr double kMaxIndex = 4e18;

  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = points[i];
    if (!p.allFinite()) continue;
    const double fx = std::floor(p.x() * inverse), fy = std::floor(p.y() * inverse),
                 fz = std::floor(p.z() * inverse);
    if (std::abs(fx) > kMaxIndex || std::abs(fy) > kMaxIndex || std::abs(fz) > kMaxIndex) continue;
    const Eigen::Matrix<int64_t, 3, 1> key(static_cast<int64_t>(fx), static_cast<int64_t>(fy),
                                           static_cast<int64_t>(fz));
    std::size_t slot = (hash_key(key.x(), key.y(), key.z()) >> 20) & mask;
    int32_t index = -1;
    while (true) {
      const int32_t s = slots[slot];
      if (s < 0) {
        index = static_cast<int32_t>(voxels.size());
        slots[slot] = index;
        keys.push_back(key);
        voxels.emplace_back();
        voxels.back().reference = p.cast<double>();
        break;
      }
      if (keys[static_cast<std::size_t>(s)] == key) {
        index = s;
        break;
      }
      slot = (slot + 1) & mask;
    }
    voxel_of_point[i] = index;
    Accumulator& a = voxels[static_cast<std::size_t>(index)];
    const Eigen::Vector3d d = p.cast<double>() - a.reference;
    a.sum += d;
    a.xx += d.x() * d.x();
    a.xy += d.x() * d.y();
    a.xz += d.x() * d.z();
    a.yy += d.y() * d.y();
    a.yz += d.y() * d.z();
    a.zz += d.z() * d.z();
    ++a.count;
  }

  for (Accumulator& a : voxels) {
    if (a.count < parameters.min_points || a.count < 3) continue;
    const double inv_count = 1.0 / static_cast<double>(a.count);
    const Eigen::Vector3d mean = a.sum * inv_count;
    Eigen::Matrix3d cov;
    cov(0, 0) = a.xx * inv_count - mean.x() * mean.x();
    cov(0, 1) = a.xy * inv_count - mean.x() * mean.y();
    cov(0, 2) = a.xz * inv_count - mean.x() * mean.z();
    cov(1, 1) = a.yy * inv_count - mean.y() * mean.y();
    cov(1, 2) = a.yz * inv_count - mean.y() * mean.z();
    cov(2, 2) = a.zz * inv_count - mean.z() * mean.z();
    cov(1, 0) = cov(0, 1);
    cov(2, 0) = cov(0, 2);
    cov(2, 1) = cov(1, 2);
    // Iterative solver (computeDirect loses the smallest eigenvector's accuracy on thin, well-spread voxels).
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
    if (solver.info() != Eigen::Success) continue;
    const Eigen::Vector3d lambda = solver.eigenvalues();  // ascending
    const double min_spread_m = parameters.min_spread_fraction * voxel_m;
    if (!(lambda(2) > 0.0) || !(lambda(1) >= parameters.min_spread_ratio * lambda(2)) ||
        !(lambda(1) >= min_spread_m * min_spread_m) ||
        !(std::max(0.0, lambda(0)) <= parameters.max_thickness_ratio * lambda(1))) {
      continue;
    }
    Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();
    const Eigen::Vector3d centroid = a.reference + mean;
    if (normal.dot(viewpoint.cast<double>() - centroid) < 0.0) normal = -normal;
    a.normal = normal.cast<float>();
  }

  for (std::size_t i = 0; i < n; ++i) {
    if (voxel_of_point[i] >= 0) normals_out[i] = voxels[static_cast<std::size_t>(voxel_of_point[i])].normal;
  }
}

}  // namespace thermolio::fusion
