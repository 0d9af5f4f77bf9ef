#include "clients/analyze/segment/VoxelCells.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/geometry/VoxelNeighbours.hpp"

namespace thermolio::analyze::segment {

namespace {
// Fewest voxels a normal is fitted to.
constexpr std::size_t kMinNormalVoxels = 8;
}  // namespace

VoxelCells::VoxelCells(std::span<const fusion::VoxelRecord> voxels, double cell_size_m, int normal_radius_cells)
    : cell_size_m_(cell_size_m), offsets_(geometry::neighbour_offsets(27)) {
  if (!(cell_size_m > 0) || !std::isfinite(cell_size_m))
    throw std::invalid_argument("VoxelCells: cell_size_m = " + std::to_string(cell_size_m) +
                                " must be positive and finite");
  if (normal_radius_cells < 1 || normal_radius_cells > 4)
    throw std::invalid_argument("VoxelCells: normal_radius_cells = " + std::to_string(normal_radius_cells) +
                                " must be 1 .. 4");
  const double inv = 1.0 / cell_size_m;
  cell_of_voxel_.assign(voxels.size(), kNoCell);
  std::vector<uint32_t> count;
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const Eigen::Vector3d s = voxels[i].position_m.cast<double>() * inv;
    if (!s.allFinite() || !geometry::has_voxel_key(s)) continue;
    const auto [cell, created] = grid_.insert(geometry::voxel_key_of_scaled(s));
    if (created) count.push_back(0);
    ++count[cell];
    cell_of_voxel_[i] = cell;
  }
  const std::size_t n = count.size();
  first_voxel_.assign(n + 1, 0);
  for (std::size_t c = 0; c < n; ++c) first_voxel_[c + 1] = first_voxel_[c] + count[c];
  voxel_order_.resize(first_voxel_[n]);
  std::vector<uint32_t> fill(first_voxel_.begin(), first_voxel_.end() - 1);
  centroid_m_.assign(n, Eigen::Vector3d::Zero());
  temperature_c_.assign(n, 0.0f);
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const uint32_t c = cell_of_voxel_[i];
    if (c == kNoCell) continue;
    voxel_order_[fill[c]++] = static_cast<uint32_t>(i);
    centroid_m_[c] += voxels[i].position_m.cast<double>();
    temperature_c_[c] += voxels[i].temperature_c;
  }
  for (std::size_t c = 0; c < n; ++c) {
    centroid_m_[c] /= double(count[c]);
    temperature_c_[c] /= float(count[c]);
  }
  // Normals from the voxels of a (2 r + 1)^3-cell neighbourhood, summed from per-cell moments: a map's
  // surface is a centimetre or two thick, so the neighbourhood must be several times wider than that for
  // the thickness to stand out as the smallest direction.
  const Eigen::Vector3d reference = n ? centroid_m_[0] : Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> sum(n, Eigen::Vector3d::Zero());
  std::vector<Eigen::Matrix3d> outer(n, Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const uint32_t c = cell_of_voxel_[i];
    if (c == kNoCell) continue;
    const Eigen::Vector3d d = voxels[i].position_m.cast<double>() - reference;
    sum[c] += d;
    outer[c].noalias() += d * d.transpose();
  }
  normal_.assign(n, Eigen::Vector3f::Zero());
  curvature_.assign(n, 1.0f);
  const int r = normal_radius_cells;
  for (uint32_t c = 0; c < n; ++c) {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    std::size_t m = 0;
    const geometry::VoxelKey k = grid_.key(c);
    for (int dx = -r; dx <= r; ++dx)
      for (int dy = -r; dy <= r; ++dy)
        for (int dz = -r; dz <= r; ++dz)
          if (const uint32_t o = find({k.x + dx, k.y + dy, k.z + dz}); o != kNoCell) {
            s += sum[o];
            S += outer[o];
            m += count[o];
          }
    if (m < kMinNormalVoxels) continue;
    const Eigen::Vector3d mean = s / double(m);
    const Eigen::Matrix3d cov = S / double(m) - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
    const double total = lambda.sum();
    if (!(total > 0) || !(lambda.y() > 0)) continue;
    normal_[c] = eig.eigenvectors().col(0).normalized().cast<float>();
    curvature_[c] = static_cast<float>(std::max(lambda.x(), 0.0) / total);
  }
}

void VoxelCells::neighbours(uint32_t cell, std::vector<uint32_t>& out) const {
  out.clear();
  for (std::size_t k = 1; k < offsets_.size(); ++k)
    if (const uint32_t m = find(grid_.key(cell) + offsets_[k]); m != kNoCell) out.push_back(m);
}

}  // namespace thermolio::analyze::segment
