#pragma once
// The working cells of the segmentation: the map's voxels grouped into cubes of cell_size_m, each with the
// centroid and mean temperature of its voxels and a surface normal: the direction of least variance of the
// voxels of the (2 r + 1)^3 cells around it (PCA). The map's surfaces are 1-2 cm thick (range noise), so a
// 5 cm cell needs r = 2 (25 cm across) for its normal to be steady; a 35 cm tread still has a clean middle.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "common/fusion/VoxelRecord.hpp"
#include "common/geometry/VoxelGrid.hpp"

namespace thermolio::analyze::segment {

class VoxelCells {
 public:
  // Throws std::invalid_argument unless cell_size_m is positive and finite and normal_radius_cells 1 .. 4.
  // Voxels that are not finite are left out (cell_of_voxel() = kNoCell).
  VoxelCells(std::span<const fusion::VoxelRecord> voxels, double cell_size_m, int normal_radius_cells);

  static constexpr uint32_t kNoCell = 0xFFFFFFFFu;

  std::size_t size() const { return centroid_m_.size(); }
  double cell_size_m() const { return cell_size_m_; }
  const Eigen::Vector3d& centroid_m(uint32_t cell) const { return centroid_m_[cell]; }
  float temperature_c(uint32_t cell) const { return temperature_c_[cell]; }
  // Unit normal (sign arbitrary), zero when the neighbourhood is too small or not planar enough to fit.
  const Eigen::Vector3f& normal(uint32_t cell) const { return normal_[cell]; }
  bool has_normal(uint32_t cell) const { return normal_[cell].squaredNorm() > 0.5f; }
  // lambda_min / (lambda_0 + lambda_1 + lambda_2) of the neighbourhood (0 flat, 1/3 isotropic); 1 without
  // a normal.
  float curvature(uint32_t cell) const { return curvature_[cell]; }
  std::span<const uint32_t> voxels_of(uint32_t cell) const {
    return {voxel_order_.data() + first_voxel_[cell], first_voxel_[cell + 1] - first_voxel_[cell]};
  }
  uint32_t cell_of_voxel(std::size_t voxel) const { return cell_of_voxel_[voxel]; }
  const geometry::VoxelKey& key(uint32_t cell) const { return grid_.key(cell); }
  // The cell of a key, kNoCell when none holds a voxel.
  uint32_t find(const geometry::VoxelKey& key) const {
    const auto i = grid_.find(key);
    return i == geometry::VoxelGrid<geometry::NoContents>::kNone ? kNoCell : i;
  }
  // The cells of the 26 neighbours of `cell` (and not itself) that hold voxels.
  void neighbours(uint32_t cell, std::vector<uint32_t>& out) const;

 private:
  double cell_size_m_;
  geometry::VoxelGrid<geometry::NoContents> grid_;  // key -> cell (dense indices, never erased)
  std::vector<Eigen::Vector3d> centroid_m_;
  std::vector<float> temperature_c_;
  std::vector<Eigen::Vector3f> normal_;
  std::vector<float> curvature_;
  std::vector<uint32_t> first_voxel_;  // voxels of cell c: voxel_order_[first_voxel_[c] .. first_voxel_[c+1])
  std::vector<uint32_t> voxel_order_;
  std::vector<uint32_t> cell_of_voxel_;
  std::vector<geometry::VoxelKey> offsets_;  // the 27-cell neighbourhood, own cell first
};

}  // namespace thermolio::analyze::segment
