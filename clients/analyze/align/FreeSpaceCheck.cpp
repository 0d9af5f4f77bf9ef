#include "clients/analyze/align/FreeSpaceCheck.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "common/geometry/SegmentCells.hpp"
#include "common/geometry/VoxelGrid.hpp"
#include "common/geometry/VoxelNeighbours.hpp"

namespace thermolio::analyze::align {

namespace {

struct OtherCell {
  uint32_t rays_through = 0;
  uint32_t last_ray = std::numeric_limits<uint32_t>::max();  // a ray counts once per cell
};

}  // namespace

FreeSpaceConflicts free_space_conflicts(const AlignCloud& viewer, const AlignCloud& other,
                                        const Eigen::Isometry3d& viewer_from_other,
                                        const FreeSpaceConfig& c) {
  FreeSpaceConflicts result;
  const double inv_cell = 1.0 / c.cell_m;
  geometry::VoxelGrid<OtherCell> other_cells;
  for (const Eigen::Vector3f& p : other.points_m) {
    const Eigen::Vector3d s = (viewer_from_other * p.cast<double>()) * inv_cell;
    if (geometry::has_voxel_key(s)) other_cells.insert(geometry::voxel_key_of_scaled(s));
  }
  result.cells = other_cells.size();
  if (!viewer.has_viewpoints() || !viewer.has_normals()) return result;
  geometry::VoxelGrid<geometry::NoContents> viewer_cells;
  for (const Eigen::Vector3f& p : viewer.points_m) {
    const Eigen::Vector3d s = p.cast<double>() * inv_cell;
    if (geometry::has_voxel_key(s)) viewer_cells.insert(geometry::voxel_key_of_scaled(s));
  }

  const double min_cos_incidence = std::cos(c.max_incidence_deg * std::numbers::pi / 180.0);
  const std::size_t stride = std::max<std::size_t>(
      1, (viewer.size() + static_cast<std::size_t>(c.max_rays) - 1) / static_cast<std::size_t>(c.max_rays));
  uint32_t ray = 0;
  for (std::size_t i = 0; i < viewer.size(); i += stride) {
    const Eigen::Vector3d v = viewer.viewpoints_m[i].cast<double>();
    const Eigen::Vector3d p = viewer.points_m[i].cast<double>();
    const Eigen::Vector3d n = viewer.normals[i].cast<double>();
    if (!v.allFinite() || n == Eigen::Vector3d::Zero()) continue;
    const Eigen::Vector3d d = p - v;
    const double length = d.norm();
    if (length <= c.start_margin_m + c.end_margin_m) continue;
    const Eigen::Vector3d dir = d / length;
    if (std::abs(dir.dot(n)) < min_cos_incidence) continue;
    geometry::traverse_segment_cells(v + c.start_margin_m * dir, p - c.end_margin_m * dir, c.cell_m,
                                     [&](const geometry::VoxelKey& key) {
                                       const uint32_t index = other_cells.find(key);
                                       if (index == geometry::VoxelGrid<OtherCell>::kNone) return;
                                       OtherCell& cell = other_cells[index];
                                       if (cell.last_ray == ray) return;
                                       cell.last_ray = ray;
                                       ++cell.rays_through;
                                     });
    ++ray;
  }
  result.rays = ray;

  const std::vector<geometry::VoxelKey> neighbourhood = geometry::neighbour_offsets(27);
  const auto viewer_near = [&](const geometry::VoxelKey& key) {
    for (const geometry::VoxelKey& o : neighbourhood)
      if (viewer_cells.find(key + o) != geometry::VoxelGrid<geometry::NoContents>::kNone) return true;
    return false;
  };
  other_cells.for_each([&](uint32_t, const geometry::VoxelKey& key, const OtherCell& cell) {
    const bool crossed = cell.rays_through >= static_cast<uint32_t>(c.min_rays_through);
    const bool near = viewer_near(key);
    if (crossed || near) ++result.cells_observed;
    if (crossed && !near) ++result.cells_seen_through;
  });
  if (result.cells_observed > 0)
    result.conflict_fraction =
        static_cast<double>(result.cells_seen_through) / static_cast<double>(result.cells_observed);
  return result;
}

}  // namespace thermolio::analyze::align
