#include "common/fusion/SurfaceNormals.hpp"

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/geometry/PlaneFit.hpp"
#include "common/geometry/PointMoments.hpp"
#include "common/geometry/VoxelGrid.hpp"
#include "common/geometry/VoxelKey.hpp"

namespace thermolio::fusion {
namespace {

struct VoxelNormal {
  geometry::PointMoments moments;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
};

}  // namespace

void estimate_normals(std::span<const Eigen::Vector3f> points, double voxel_m,
                      const Eigen::Vector3f& viewpoint, std::vector<Eigen::Vector3f>& normals_out) {
  estimate_normals(points, voxel_m, viewpoint, normals_out, SurfaceNormalParameters{});
}

void estimate_normals(std::span<const Eigen::Vector3f> points, double voxel_m,
                      const Eigen::Vector3f& viewpoint, std::vector<Eigen::Vector3f>& normals_out,
                      const SurfaceNormalParameters& parameters) {
  if (!std::isfinite(voxel_m) || voxel_m <= 0.0) {
    throw std::invalid_argument("estimate_normals: voxel_m must be positive and finite, got " +
                                std::to_string(voxel_m));
  }
  const std::size_t n = points.size();
  normals_out.assign(n, Eigen::Vector3f::Zero());
  if (n == 0) return;

  geometry::VoxelGrid<VoxelNormal> voxels;
  std::vector<uint32_t> voxel_of_point(n, geometry::VoxelGrid<VoxelNormal>::kNone);
  const double inverse = 1.0 / voxel_m;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = points[i];
    if (!p.allFinite()) continue;
    const Eigen::Vector3d scaled = p.cast<double>() * inverse;
    if (!geometry::has_voxel_key(scaled)) continue;  // beyond 2^30 voxels (268 000 km at 0.25 m)
    const uint32_t index = voxels.insert(geometry::voxel_key_of_scaled(scaled)).first;
    voxel_of_point[i] = index;
    voxels[index].moments.add(p.cast<double>());
  }

  geometry::PlaneFitOptions options;
  options.min_points = parameters.min_points;
  options.min_spread_ratio = parameters.min_spread_ratio;
  options.min_spread_m = parameters.min_spread_fraction * voxel_m;
  options.max_thickness_ratio = parameters.max_thickness_ratio;
  options.solver = geometry::PlaneEigenSolver::kIterative;
  voxels.for_each([&](uint32_t, const geometry::VoxelKey&, VoxelNormal& v) {
    const std::optional<geometry::Plane> plane = geometry::fit_plane(v.moments, options);
    if (!plane) return;
    Eigen::Vector3d normal = plane->normal;
    if (normal.dot(viewpoint.cast<double>() - plane->centroid_m) < 0.0) normal = -normal;
    v.normal = normal.cast<float>();
  });

  for (std::size_t i = 0; i < n; ++i) {
    if (voxel_of_point[i] != geometry::VoxelGrid<VoxelNormal>::kNone)
      normals_out[i] = voxels[voxel_of_point[i]].normal;
  }
}

}  // namespace thermolio::fusion
