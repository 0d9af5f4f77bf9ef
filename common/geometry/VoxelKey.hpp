#pragma once
// The integer coordinates of a cubic voxel: floor(p / voxel_size) per axis. Keys are kept well inside int32
// (|coordinate| < 2^30) so that a neighbour offset (+-1) never overflows; a point beyond (500 000 km at
// 0.5 m voxels) has no key.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace thermolio::geometry {

struct VoxelKey {
  int32_t x = 0, y = 0, z = 0;

  friend bool operator==(const VoxelKey&, const VoxelKey&) = default;
  friend VoxelKey operator+(const VoxelKey& a, const VoxelKey& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
  }
};

// Largest |p / voxel_size| (exclusive) that has a key: 2^30.
inline constexpr float kMaxVoxelCoordinate = 1073741824.0f;

// True when p / voxel_size (`scaled`) has a key: every axis finite and below kMaxVoxelCoordinate.
template <typename Scalar>
bool has_voxel_key(const Eigen::Matrix<Scalar, 3, 1>& scaled) {
  const Scalar limit = static_cast<Scalar>(kMaxVoxelCoordinate);
  return std::abs(scaled.x()) < limit && std::abs(scaled.y()) < limit && std::abs(scaled.z()) < limit;
}

// floor(scaled) per axis; only for a `scaled` that has_voxel_key().
template <typename Scalar>
VoxelKey voxel_key_of_scaled(const Eigen::Matrix<Scalar, 3, 1>& scaled) {
  return {static_cast<int32_t>(std::floor(scaled.x())), static_cast<int32_t>(std::floor(scaled.y())),
          static_cast<int32_t>(std::floor(scaled.z()))};
}

// The centre of the voxel `key` of edge voxel_size_m.
inline Eigen::Vector3d voxel_centre(const VoxelKey& key, double voxel_size_m) {
  return {(key.x + 0.5) * voxel_size_m, (key.y + 0.5) * voxel_size_m, (key.z + 0.5) * voxel_size_m};
}

}  // namespace thermolio::geometry
