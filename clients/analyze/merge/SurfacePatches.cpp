#include "clients/analyze/merge/SurfacePatches.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

namespace thermolio::analyze::merge {

SurfacePatches::SurfacePatches(double patch_size_m) : patch_size_m_(patch_size_m) {
  if (!(std::isfinite(patch_size_m) && patch_size_m > 0))
    throw std::invalid_argument("patch_size_m " + std::to_string(patch_size_m) + ": want a positive size");
}

geometry::VoxelKey SurfacePatches::key_of(const Eigen::Vector3f& p) const {
  return geometry::voxel_key_of_scaled(Eigen::Vector3d(p.cast<double>() / patch_size_m_));
}

void SurfacePatches::add(const Eigen::Vector3f& p, float weight_sum, uint32_t observations) {
  const Eigen::Vector3d scaled = p.cast<double>() / patch_size_m_;
  if (!p.allFinite() || !geometry::has_voxel_key(scaled)) return;
  const geometry::VoxelKey key = geometry::voxel_key_of_scaled(scaled);
  Patch& patch = grid_[grid_.insert(key).first];
  const Eigen::Vector3d d = p.cast<double>() - Eigen::Vector3d(key.x, key.y, key.z) * patch_size_m_;
  patch.sum += d;
  patch.sum_outer.noalias() += d * d.transpose();
  ++patch.count;
  patch.weight_sum += weight_sum;
  patch.observations += observations;
}

bool SurfacePatches::near(const geometry::VoxelKey& key, int tolerance) const {
  for (int dx = -tolerance; dx <= tolerance; ++dx)
    for (int dy = -tolerance; dy <= tolerance; ++dy)
      for (int dz = -tolerance; dz <= tolerance; ++dz)
        if (contains(key + geometry::VoxelKey{dx, dy, dz})) return true;
  return false;
}

double SurfacePatches::quality(const geometry::VoxelKey& key) const {
  const auto index = grid_.find(key);
  if (index == grid_.kNone) return 0;
  const Patch& p = grid_[index];
  return p.observations > 0 ? p.weight_sum / static_cast<double>(p.observations) : 0.0;
}

void SurfacePatches::for_each_key(const std::function<void(const geometry::VoxelKey&)>& visit) const {
  grid_.for_each(
      [&](geometry::VoxelGrid<Patch>::Index, const geometry::VoxelKey& key, const Patch&) { visit(key); });
}

Eigen::Vector3d SurfacePatches::normal_of(geometry::VoxelGrid<Patch>::Index index) const {
  const geometry::VoxelKey centre = grid_.key(index);
  // The neighbours' moments moved to the centre patch's corner: for points q relative to corner c1, relative
  // to c0 they are q + delta (delta = c1 - c0).
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  double n = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto i = grid_.find(centre + geometry::VoxelKey{dx, dy, dz});
        if (i == grid_.kNone) continue;
        const Patch& p = grid_[i];
        const Eigen::Vector3d delta = Eigen::Vector3d(dx, dy, dz) * patch_size_m_;
        const double c = static_cast<double>(p.count);
        outer += p.sum_outer + p.sum * delta.transpose() + delta * p.sum.transpose() +
                 c * delta * delta.transpose();
        sum += p.sum + c * delta;
        n += c;
      }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Matrix3d covariance = outer / n - mean * mean.transpose();
  if (n >= 3) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(covariance);
    const Eigen::Vector3d lambda = eigen.eigenvalues();  // ascending
    // A plane: spread in two directions (not a line of voxels along a rail's edge).
    if (eigen.info() == Eigen::Success && lambda(1) > 1e-3 * lambda(2) && lambda(2) > 0)
      return eigen.eigenvectors().col(0).normalized();
  }
  int axis = 0;
  covariance.diagonal().minCoeff(&axis);
  return Eigen::Vector3d::Unit(axis);
}

double SurfacePatches::area_m2(const std::function<bool(const geometry::VoxelKey&)>& keep) const {
  // (axis, u, v, w along the axis) per kept patch, with |n_axis|; runs of consecutive w in one column.
  struct ColumnCell {
    int axis;
    int32_t u, v, w;
    float dominant;
    bool operator<(const ColumnCell& o) const {
      return std::tie(axis, u, v, w) < std::tie(o.axis, o.u, o.v, o.w);
    }
  };
  std::vector<ColumnCell> cells;
  cells.reserve(grid_.size());
  grid_.for_each([&](geometry::VoxelGrid<Patch>::Index index, const geometry::VoxelKey& key, const Patch&) {
    if (keep && !keep(key)) return;
    const Eigen::Vector3d n = normal_of(index).cwiseAbs();
    int axis = 0;
    const double dominant = n.maxCoeff(&axis);
    const std::array<int32_t, 3> k{key.x, key.y, key.z};
    cells.push_back({axis, k[(axis + 1) % 3], k[(axis + 2) % 3], k[axis], static_cast<float>(dominant)});
  });
  std::sort(cells.begin(), cells.end());
  const double face_m2 = patch_size_m_ * patch_size_m_;
  double area = 0;
  for (std::size_t i = 0; i < cells.size();) {
    std::size_t j = i + 1;
    double dominant_sum = cells[i].dominant;
    while (j < cells.size() && cells[j].axis == cells[i].axis && cells[j].u == cells[i].u &&
           cells[j].v == cells[i].v && cells[j].w == cells[j - 1].w + 1) {
      dominant_sum += cells[j].dominant;
      ++j;
    }
    // |n_axis| >= 1/sqrt(3) for the dominant axis of a unit normal.
    area += face_m2 / (dominant_sum / static_cast<double>(j - i));
    i = j;
  }
  return area;
}

}  // namespace thermolio::analyze::merge
