#pragma once
// The patches of surface one session's voxels occupy: cubes of patch_size_m in the merge's reference frame,
// each with the moments of the voxel positions in it (for its normal) and the quality of the session's view
// of it (the sum of the fusion's observation weights and the number of observations). Plain data, no I/O.
//
// Area (m^2). A patch's normal is the least-variance direction of the voxels in it and its 26 neighbours
// (PCA). A flat surface crossing a column of patches along its normal's dominant axis a holds patch_size^2 /
// |n_a| of surface in that column, however many patches of the column it occupies (a surface 1-2 cm thick,
// or one lying on a patch boundary, occupies two): so the area counts, per axis and column, each run of
// consecutive occupied patches once, at patch_size^2 over the run's mean |n_a|. Two surfaces closer than a
// patch along the same column count once.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "common/geometry/VoxelGrid.hpp"
#include "common/geometry/VoxelKey.hpp"

namespace thermolio::analyze::merge {

class SurfacePatches {
 public:
  // Throws std::invalid_argument unless patch_size_m is positive and finite.
  explicit SurfacePatches(double patch_size_m);

  // One voxel at p (reference frame) with its weight sum and observations; a non-finite p is ignored.
  void add(const Eigen::Vector3f& p, float weight_sum, uint32_t observations);

  double patch_size_m() const { return patch_size_m_; }
  std::size_t size() const { return grid_.size(); }
  geometry::VoxelKey key_of(const Eigen::Vector3f& p) const;
  bool contains(const geometry::VoxelKey& key) const { return grid_.find(key) != grid_.kNone; }
  // A patch within `tolerance` patches (per axis) of `key` is occupied.
  bool near(const geometry::VoxelKey& key, int tolerance) const;
  // The session's view quality of the patch: its observations' mean weight (weight sum / observations); 0
  // for a patch it does not hold.
  double quality(const geometry::VoxelKey& key) const;

  // Every patch, in the order they were first added.
  void for_each_key(const std::function<void(const geometry::VoxelKey&)>& visit) const;

  // The area of the patches `keep` accepts (all without it), as described above. Normals come from all of
  // this session's patches, kept or not.
  double area_m2(const std::function<bool(const geometry::VoxelKey&)>& keep = {}) const;

 private:
  struct Patch {
    // Positions relative to the patch's corner, double: sums of squares of a few cm stay exact.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d sum_outer = Eigen::Matrix3d::Zero();
    std::size_t count = 0;
    double weight_sum = 0;
    uint64_t observations = 0;
  };
  // The unit normal of the patch at `index` (its neighbourhood's least-variance direction); the axis of the
  // least spread when the neighbourhood has fewer than 3 points or no plane.
  Eigen::Vector3d normal_of(geometry::VoxelGrid<Patch>::Index index) const;

  double patch_size_m_;
  geometry::VoxelGrid<Patch> grid_;
};

}  // namespace thermolio::analyze::merge
