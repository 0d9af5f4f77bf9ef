#include "common/anomaly/SurfacePatches.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/geometry/VoxelHash.hpp"

namespace thermolio::anomaly {

namespace {

constexpr int kRansacIterations = 48;
// Voxels up to this many plane tolerances off a cell's first plane are a thickened layer of it.
constexpr double kThickSurfaceFactor = 2.0;

// A small deterministic generator for the RANSAC's samples (splitmix64), seeded per cell.
struct SampleSequence {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint32_t below(std::uint32_t n) { return static_cast<std::uint32_t>(next() % n); }
};

float median_of(std::vector<float>& values) {
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

SurfacePatches::SurfacePatches(std::span<const Eigen::Vector3f> positions, std::span<const float> temperatures_c,
                               const AnomalyConfig& config)
    : cell_size_m_(config.cell_size_m),
      voxel_patch_(positions.size(), kNoPatch),
      edge_(positions.size(), 0) {
  if (positions.size() != temperatures_c.size())
    throw std::invalid_argument("SurfacePatches: positions and temperatures differ in length");
  // Bin the voxels into cells (counting sort by cell index).
  geometry::VoxelGrid<geometry::NoContents> bins;
  std::vector<geometry::VoxelGrid<geometry::NoContents>::Index> bin_of(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) bin_of[i] = bins.insert(cell_of(positions[i])).first;
  std::vector<std::uint32_t> start(bins.index_bound() + 1, 0);
  for (auto b : bin_of) ++start[b + 1];
  for (std::size_t b = 0; b < bins.index_bound(); ++b) start[b + 1] += start[b];
  std::vector<std::uint32_t> order(positions.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t i = 0; i < positions.size(); ++i) order[fill[bin_of[i]]++] = i;
  }
  members_.reserve(positions.size());
  for (std::uint32_t b = 0; b < bins.index_bound(); ++b) {
    const std::span<const std::uint32_t> voxels(order.data() + start[b], start[b + 1] - start[b]);
    fit_cell(bins.key(b), voxels, positions, config);
  }
  mark_edges(positions, config);
  remeasure(temperatures_c, {});
}

geometry::VoxelKey SurfacePatches::cell_of(const Eigen::Vector3f& p) const {
  const Eigen::Vector3d scaled = p.cast<double>() / cell_size_m_;
  return geometry::voxel_key_of_scaled(scaled);
}

std::span<const std::uint32_t> SurfacePatches::patches_in_cell(const geometry::VoxelKey& cell) const {
  const auto index = cells_.find(cell);
  if (index == geometry::VoxelGrid<CellPatches>::kNone) return {};
  const CellPatches& c = cells_[index];
  return {cell_patch_index_.data() + c.first, c.count};
}

void SurfacePatches::fit_cell(const geometry::VoxelKey& key, std::span<const std::uint32_t> voxels,
                              std::span<const Eigen::Vector3f> positions, const AnomalyConfig& config) {
  const std::size_t min_voxels = static_cast<std::size_t>(config.min_plane_voxels);
  const double tolerance = config.plane_tolerance_m;
  std::vector<std::uint32_t> remaining(voxels.begin(), voxels.end());
  SampleSequence samples{geometry::voxel_hash(key)};
  geometry::PlaneFitOptions fit_options;
  fit_options.min_points = 3;
  fit_options.min_spread_ratio = 0.01;
  std::vector<Eigen::Vector3d> points;
  CellPatches cell{static_cast<std::uint32_t>(cell_patch_index_.size()), 0};
  for (int plane_number = 0; plane_number < 2 && remaining.size() >= min_voxels; ++plane_number) {
    // RANSAC on three voxels, scored by the voxels within tolerance.
    const auto n = static_cast<std::uint32_t>(remaining.size());
    std::size_t best_inliers = 0;
    Eigen::Vector3d best_normal = Eigen::Vector3d::UnitZ(), best_point = Eigen::Vector3d::Zero();
    for (int iteration = 0; iteration < kRansacIterations; ++iteration) {
      const Eigen::Vector3d a = positions[remaining[samples.below(n)]].cast<double>();
      const Eigen::Vector3d b = positions[remaining[samples.below(n)]].cast<double>();
      const Eigen::Vector3d c = positions[remaining[samples.below(n)]].cast<double>();
      Eigen::Vector3d normal = (b - a).cross(c - a);
      const double norm = normal.norm();
      // Three voxels closer together than a few voxel sizes give a poorly defined plane.
      if (norm < 1e-4) continue;
      normal /= norm;
      std::size_t inliers = 0;
      for (std::uint32_t v : remaining)
        if (std::abs(normal.dot(positions[v].cast<double>() - a)) <= tolerance) ++inliers;
      if (inliers > best_inliers) best_inliers = inliers, best_normal = normal, best_point = a;
    }
    if (best_inliers < min_voxels) break;
    points.clear();
    for (std::uint32_t v : remaining)
      if (std::abs(best_normal.dot(positions[v].cast<double>() - best_point)) <= tolerance)
        points.push_back(positions[v].cast<double>());
    const std::optional<geometry::Plane> plane = geometry::fit_plane(points, fit_options);
    if (!plane) break;
    SurfacePatch patch;
    patch.plane = *plane;
    patch.cell = key;
    patch.first_member = static_cast<std::uint32_t>(members_.size());
    std::vector<std::uint32_t> rest;
    for (std::uint32_t v : remaining) {
      if (std::abs(plane->signed_distance_m(positions[v].cast<double>())) <= tolerance) {
        members_.push_back(v);
        voxel_patch_[v] = static_cast<std::int32_t>(patches_.size());
      } else {
        rest.push_back(v);
      }
    }
    if (plane_number == 0) {
      // A surface the LIO's noise has thickened (two passes a couple of centimetres apart) leaves a second
      // layer behind: it is the same surface, not a second plane, so it joins the first.
      std::vector<std::uint32_t> beyond;
      for (std::uint32_t v : rest) {
        if (std::abs(plane->signed_distance_m(positions[v].cast<double>())) <= kThickSurfaceFactor * tolerance) {
          members_.push_back(v);
          voxel_patch_[v] = static_cast<std::int32_t>(patches_.size());
        } else {
          beyond.push_back(v);
        }
      }
      rest.swap(beyond);
    }
    patch.member_count = static_cast<std::uint32_t>(members_.size()) - patch.first_member;
    if (patch.member_count < min_voxels) {  // the refit moved off its support: give the voxels back
      for (std::uint32_t i = patch.first_member; i < members_.size(); ++i) voxel_patch_[members_[i]] = kNoPatch;
      members_.resize(patch.first_member);
      break;
    }
    cell_patch_index_.push_back(static_cast<std::uint32_t>(patches_.size()));
    ++cell.count;
    patches_.push_back(patch);
    remaining.swap(rest);
  }
  if (cell.count > 0) cells_[cells_.insert(key).first] = cell;
}

void SurfacePatches::mark_edges(std::span<const Eigen::Vector3f> positions, const AnomalyConfig& config) {
  const double margin = config.edge_margin_m;
  if (margin <= 0) return;
  const double cos_same = std::cos(config.same_surface_angle_deg * M_PI / 180.0);
  // A voxel is an edge when another surface's plane (a patch of a different orientation or offset, in its cell
  // or a neighbouring one) passes within the margin, inside that patch's cell grown by the margin.
  // Clutter (a third plane in a cell: the next step of a stair; a railing's bars) is another surface too:
  // voxels near a margin-sized cell holding several clutter voxels (not one stray return) are edges.
  geometry::VoxelGrid<std::uint32_t> clutter_cells;
  const auto margin_cell = [&](const Eigen::Vector3f& x) {
    return geometry::voxel_key_of_scaled(Eigen::Vector3d(x.cast<double>() / margin));
  };
  for (std::size_t v = 0; v < positions.size(); ++v)
    if (voxel_patch_[v] == kNoPatch) ++clutter_cells[clutter_cells.insert(margin_cell(positions[v])).first];
  const auto is_clutter_cell = [&](const geometry::VoxelKey& k) {
    const auto index = clutter_cells.find(k);
    return index != geometry::VoxelGrid<std::uint32_t>::kNone &&
           2 * clutter_cells[index] >= static_cast<std::uint32_t>(config.min_plane_voxels);
  };
  if (!clutter_cells.empty()) {
    for (std::size_t v = 0; v < positions.size(); ++v) {
      if (voxel_patch_[v] == kNoPatch) continue;
      const geometry::VoxelKey k = margin_cell(positions[v]);
      for (int dx = -1; dx <= 1 && !edge_[v]; ++dx)
        for (int dy = -1; dy <= 1 && !edge_[v]; ++dy)
          for (int dz = -1; dz <= 1 && !edge_[v]; ++dz)
            if (is_clutter_cell(k + geometry::VoxelKey{dx, dy, dz})) edge_[v] = 1;
    }
  }
  std::vector<std::uint32_t> others;
  for (std::size_t p = 0; p < patches_.size(); ++p) {
    const SurfacePatch& patch = patches_[p];
    others.clear();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          for (std::uint32_t q : patches_in_cell(patch.cell + geometry::VoxelKey{dx, dy, dz})) {
            if (q == p) continue;
            const geometry::Plane& other = patches_[q].plane;
            const bool same_orientation = std::abs(other.normal.dot(patch.plane.normal)) >= cos_same;
            const bool same_offset =
                std::abs(other.signed_distance_m(patch.plane.centroid_m)) <= config.same_surface_offset_m;
            if (!(same_orientation && same_offset)) others.push_back(q);
          }
    if (others.empty()) continue;
    for (std::uint32_t m = patch.first_member; m < patch.first_member + patch.member_count; ++m) {
      const std::uint32_t v = members_[m];
      const Eigen::Vector3d x = positions[v].cast<double>();
      for (std::uint32_t q : others) {
        const SurfacePatch& other = patches_[q];
        if (std::abs(other.plane.signed_distance_m(x)) > margin) continue;
        const Eigen::Vector3d lo = geometry::voxel_centre(other.cell, cell_size_m_).array() - 0.5 * cell_size_m_ - margin;
        const Eigen::Vector3d hi = lo.array() + cell_size_m_ + 2 * margin;
        if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()) {
          edge_[v] = 1;
          break;
        }
      }
    }
  }
}

void SurfacePatches::remeasure(std::span<const float> temperatures_c, std::span<const std::uint8_t> excluded) {
  std::vector<float> values;
  for (SurfacePatch& patch : patches_) {
    values.clear();
    for (std::uint32_t m = patch.first_member; m < patch.first_member + patch.member_count; ++m) {
      const std::uint32_t v = members_[m];
      if (!edge_[v] && (excluded.empty() || !excluded[v])) values.push_back(temperatures_c[v]);
    }
    patch.examined = static_cast<std::uint32_t>(values.size());
    if (values.empty()) continue;
    patch.median_c = median_of(values);
    for (float& v : values) v = std::abs(v - patch.median_c);
    patch.mad_c = median_of(values);
  }
}

std::size_t SurfacePatches::edge_voxels() const {
  return static_cast<std::size_t>(std::count(edge_.begin(), edge_.end(), std::uint8_t{1}));
}

std::size_t SurfacePatches::clutter_voxels() const {
  return static_cast<std::size_t>(std::count(voxel_patch_.begin(), voxel_patch_.end(), kNoPatch));
}

}  // namespace thermolio::anomaly
