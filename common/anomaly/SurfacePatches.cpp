#include "common/anomaly/SurfacePatches.hpp"

#include <cmath>
#include <optional>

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

}  // namespace

geometry::VoxelKey surface_cell_of(const Eigen::Vector3f& position_m, double cell_size_m) {
  return geometry::voxel_key_of_scaled(Eigen::Vector3d(position_m.cast<double>() / cell_size_m));
}

std::vector<CellPlane> fit_cell_planes(const geometry::VoxelKey& key, std::span<const Eigen::Vector3f> positions,
                                       const AnomalyConfig& config) {
  std::vector<CellPlane> result;
  const std::size_t min_voxels = static_cast<std::size_t>(config.min_plane_voxels);
  const double tolerance = config.plane_tolerance_m;
  std::vector<std::uint32_t> remaining(positions.size());
  for (std::uint32_t i = 0; i < remaining.size(); ++i) remaining[i] = i;
  SampleSequence samples{geometry::voxel_hash(key)};
  geometry::PlaneFitOptions fit_options;
  fit_options.min_points = 3;
  fit_options.min_spread_ratio = 0.01;
  std::vector<Eigen::Vector3d> points;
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
    CellPlane patch;
    patch.plane = *plane;
    std::vector<std::uint32_t> rest;
    for (std::uint32_t v : remaining) {
      if (std::abs(plane->signed_distance_m(positions[v].cast<double>())) <= tolerance)
        patch.members.push_back(v);
      else
        rest.push_back(v);
    }
    if (plane_number == 0) {
      // A surface the LIO's noise has thickened (two passes a couple of centimetres apart) leaves a second
      // layer behind: it is the same surface, not a second plane, so it joins the first.
      std::vector<std::uint32_t> beyond;
      for (std::uint32_t v : rest) {
        if (std::abs(plane->signed_distance_m(positions[v].cast<double>())) <= kThickSurfaceFactor * tolerance)
          patch.members.push_back(v);
        else
          beyond.push_back(v);
      }
      rest.swap(beyond);
    }
    if (patch.members.size() < min_voxels) break;  // the refit moved off its support: the voxels stay unfitted
    result.push_back(std::move(patch));
    remaining.swap(rest);
  }
  return result;
}

}  // namespace thermolio::anomaly
