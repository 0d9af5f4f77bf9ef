#include "clients/analyze/segment/SurfaceSegmenter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "clients/analyze/segment/ComponentStats.hpp"
#include "clients/analyze/segment/PclRegions.hpp"
#include "clients/analyze/segment/StructureRules.hpp"
#include "clients/analyze/segment/VoxelCells.hpp"
#include "clients/analyze/segment/WindowFinder.hpp"

namespace thermolio::analyze::segment {

namespace {

// The ground level is looked for in a histogram of cell heights with bins this tall; the plane is fitted
// to the near-horizontal cells within kGroundBandM of that level.
constexpr double kGroundBinM = 0.05, kGroundBandM = 0.3;
// Near the foot of a wall a cell's neighbourhood spans both faces: within half the ground distance, a
// cell tilted up to this from vertical is ground as well.
constexpr double kGroundFootTiltDeg = 45.0;

void check(const SegmenterConfig& c) {
  const auto refuse = [](const std::string& what) { throw std::invalid_argument("segment config: " + what); };
  if (c.step_min_rise_m > c.step_max_rise_m) refuse("step_min_rise_m exceeds step_max_rise_m");
  if (c.stair_min_slope_deg > c.stair_max_slope_deg) refuse("stair_min_slope_deg exceeds stair_max_slope_deg");
  if (c.horizontal_max_tilt_deg >= c.vertical_min_tilt_deg)
    refuse("horizontal_max_tilt_deg must be below vertical_min_tilt_deg");
  if (c.ramp_max_slope_deg <= c.horizontal_max_tilt_deg)
    refuse("ramp_max_slope_deg must exceed horizontal_max_tilt_deg");
}

struct Ground {
  GroundPlane plane;
  bool found = false;
  std::vector<uint8_t> cells;  // 1: on the ground
};

Ground find_ground(const VoxelCells& cells, const SegmenterConfig& config) {
  Ground g;
  g.cells.assign(cells.size(), 0);
  const double min_nz = std::cos(config.ground_max_tilt_deg * kRadPerDeg);
  std::vector<uint32_t> flat;
  double z_min = 1e300, z_max = -1e300;
  for (uint32_t c = 0; c < cells.size(); ++c) {
    z_min = std::min(z_min, cells.centroid_m(c).z());
    if (!cells.has_normal(c) || std::abs(cells.normal(c).z()) < min_nz) continue;
    flat.push_back(c);
    z_max = std::max(z_max, cells.centroid_m(c).z());
  }
  g.plane = GroundPlane{Eigen::Vector3d::UnitZ(), cells.size() ? -z_min : 0.0};
  if (flat.empty()) return g;
  double flat_min = 1e300;
  for (const uint32_t c : flat) flat_min = std::min(flat_min, cells.centroid_m(c).z());
  std::vector<std::size_t> bins(static_cast<std::size_t>((z_max - flat_min) / kGroundBinM) + 1, 0);
  for (const uint32_t c : flat) ++bins[static_cast<std::size_t>((cells.centroid_m(c).z() - flat_min) / kGroundBinM)];
  const std::size_t fullest = *std::max_element(bins.begin(), bins.end());
  std::size_t level = 0;
  while (double(bins[level]) < config.ground_level_share * double(fullest)) ++level;
  const double level_z = flat_min + (double(level) + 0.5) * kGroundBinM;
  std::vector<Eigen::Vector3d> band;
  for (const uint32_t c : flat)
    if (std::abs(cells.centroid_m(c).z() - level_z) <= kGroundBandM) band.push_back(cells.centroid_m(c));
  const auto plane = fit_ground_plane(band, config.ground_max_tilt_deg, 0.5 * config.ground_distance_m);
  if (!plane) return g;
  g.plane = *plane;
  g.found = true;
  const double foot_nz = std::cos(kGroundFootTiltDeg * kRadPerDeg);
  for (uint32_t c = 0; c < cells.size(); ++c) {
    const double h = std::abs(g.plane.height_m(cells.centroid_m(c)));
    const double nz = cells.has_normal(c) ? std::abs(cells.normal(c).z()) : 1.0;
    if ((h <= config.ground_distance_m && nz >= min_nz) || (h <= 0.5 * config.ground_distance_m && nz >= foot_nz))
      g.cells[c] = 1;
  }
  return g;
}

}  // namespace

Segmentation SurfaceSegmenter::segment(std::span<const fusion::VoxelRecord> voxels) const {
  check(config_);
  Segmentation out;
  const VoxelCells cells(voxels, config_.cell_size_m, config_.normal_radius_cells);
  out.cells = cells.size();
  const Ground ground = find_ground(cells, config_);
  out.ground_found = ground.found;
  out.ground_normal = ground.plane.normal;
  out.ground_offset_m = ground.plane.offset_m;
  if (!ground.found) out.notes.push_back("no ground plane found: heights count from the lowest voxel");

  std::vector<uint32_t> to_grow;
  for (uint32_t c = 0; c < cells.size(); ++c)
    if (!ground.cells[c] && cells.has_normal(c)) to_grow.push_back(c);
  const RegionGrowingOptions growing{config_.region_neighbours, config_.region_smoothness_deg,
                                     config_.region_curvature, config_.region_min_cells};
  std::vector<std::vector<uint32_t>> regions;
  const double cell_area_m2 = config_.cell_size_m * config_.cell_size_m;
  const std::size_t plane_min_cells = std::max<std::size_t>(
      static_cast<std::size_t>(config_.region_min_cells),
      static_cast<std::size_t>(config_.plane_min_area_m2 / cell_area_m2));
  const double vertical_nz = std::cos(config_.vertical_min_tilt_deg * kRadPerDeg);
  for (std::vector<uint32_t>& region : grow_regions(cells, to_grow, growing)) {
    double nz = 0;
    for (const uint32_t c : region) nz += std::abs(cells.normal(c).z());
    if (nz / double(region.size()) <= vertical_nz || region.size() < 2 * plane_min_cells) {
      regions.push_back(std::move(region));
      continue;
    }
    for (std::vector<uint32_t>& plane : split_planes(cells, region, config_.plane_distance_m, plane_min_cells))
      regions.push_back(std::move(plane));
  }
  out.regions = regions.size();

  CellGroups groups = label_structures(cells, voxels, ground.plane, ground.cells, regions, config_);
  std::vector<SurfaceClass> classes;
  for (const CellGroup& g : groups.groups) classes.push_back(g.surface_class);
  out.voxel_component.assign(voxels.size(), Segmentation::kNoComponent);
  std::vector<std::vector<uint32_t>> wall_voxels(groups.groups.size());
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const uint32_t cell = cells.cell_of_voxel(i);
    if (cell == VoxelCells::kNoCell) continue;
    const uint32_t g = groups.group_of_cell[cell];
    out.voxel_component[i] = g;
    if (classes[g] == SurfaceClass::kWall) wall_voxels[g].push_back(static_cast<uint32_t>(i));
  }
  bool any_wall = false;
  for (uint32_t g = 0; g < groups.groups.size(); ++g) {
    if (classes[g] != SurfaceClass::kWall) continue;
    any_wall = true;
    for (const WallPlane& plane : groups.groups[g].wall_planes)
      for (const std::vector<uint32_t>& window : find_windows(voxels, wall_voxels[g], plane, config_)) {
        const uint32_t w = static_cast<uint32_t>(classes.size());
        classes.push_back(SurfaceClass::kWindow);
        for (const uint32_t i : window)
          if (out.voxel_component[i] == g) out.voxel_component[i] = w;
      }
  }
  if (!any_wall) out.notes.push_back("no wall found: no windows either");
  out.components = component_statistics(voxels, cells, out.voxel_component, classes);
  return out;
}

}  // namespace thermolio::analyze::segment
