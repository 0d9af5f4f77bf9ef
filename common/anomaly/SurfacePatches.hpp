#pragma once
// The model's surfaces, locally: the voxels are binned into cubic cells (AnomalyConfig::cell_size_m) and up to
// two planes are fitted in each (a wall, and the floor or a step where they meet), the second from what the
// first leaves (a small RANSAC, then a least-squares refit on the inliers). Every voxel then belongs to one
// plane patch, or to none (clutter: vegetation, a railing's bars, too few voxels), and voxels close to another
// patch's plane are edges. The background and the anomaly search only ever compare a voxel with voxels of its
// own surface.
//
// Deterministic (the RANSAC's samples come from the cell's key), single-threaded, no I/O.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "common/anomaly/AnomalyConfig.hpp"
#include "common/geometry/PlaneFit.hpp"
#include "common/geometry/VoxelGrid.hpp"

namespace thermolio::anomaly {

struct SurfacePatch {
  geometry::Plane plane;             // through its members' mean
  geometry::VoxelKey cell;           // the cell it was fitted in
  std::uint32_t first_member = 0;    // into SurfacePatches::members()
  std::uint32_t member_count = 0;    // voxels on it, edges included
  float median_c = 0;                // of its non-edge members' temperatures
  float mad_c = 0;                   // their median absolute deviation from median_c
  std::uint32_t examined = 0;        // non-edge members
};

class SurfacePatches {
 public:
  static constexpr std::int32_t kNoPatch = -1;

  // positions and temperatures_c of the same length; positions finite.
  SurfacePatches(std::span<const Eigen::Vector3f> positions, std::span<const float> temperatures_c,
                 const AnomalyConfig& config);

  const std::vector<SurfacePatch>& patches() const { return patches_; }
  // The patch a voxel lies on, kNoPatch for clutter.
  std::int32_t patch_of(std::uint32_t voxel) const { return voxel_patch_[voxel]; }
  bool is_edge(std::uint32_t voxel) const { return edge_[voxel] != 0; }
  // Voxel indices of each patch: members()[first_member .. first_member + member_count).
  const std::vector<std::uint32_t>& members() const { return members_; }
  // Patches fitted in `cell` (0, 1 or 2), their indices.
  std::span<const std::uint32_t> patches_in_cell(const geometry::VoxelKey& cell) const;
  double cell_size_m() const { return cell_size_m_; }
  geometry::VoxelKey cell_of(const Eigen::Vector3f& p) const;

  // Measures every patch's median and MAD again without the voxels `excluded` marks (one byte per voxel,
  // non-zero: left out), e.g. regions set aside as reflections.
  void remeasure(std::span<const float> temperatures_c, std::span<const std::uint8_t> excluded);

  std::size_t edge_voxels() const;
  std::size_t clutter_voxels() const;

 private:
  struct CellPatches {
    std::uint32_t first = 0, count = 0;  // into cell_patch_index_
  };
  void fit_cell(const geometry::VoxelKey& key, std::span<const std::uint32_t> voxels,
                std::span<const Eigen::Vector3f> positions, const AnomalyConfig& config);
  void mark_edges(std::span<const Eigen::Vector3f> positions, const AnomalyConfig& config);

  double cell_size_m_;
  std::vector<SurfacePatch> patches_;
  std::vector<std::uint32_t> members_;
  std::vector<std::int32_t> voxel_patch_;
  std::vector<std::uint8_t> edge_;
  geometry::VoxelGrid<CellPatches> cells_;
  std::vector<std::uint32_t> cell_patch_index_;
};

}  // namespace thermolio::anomaly
