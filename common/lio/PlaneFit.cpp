#include "common/lio/PlaneFit.hpp"

#include "common/geometry/PlaneFit.hpp"

namespace thermolio::lio {

std::optional<Plane> fit_plane(std::span<const Eigen::Vector3f> points, float max_distance_m) {
  // This runs for every residual of every LIO iteration (~10^4 per scan): the Newton smallest-eigen solver.
  geometry::PlaneFitOptions options;
  options.min_points = 3;
  options.min_spread_ratio = 1e-4;  // a spread across the line under 1 % of the spread along it: degenerate
  options.max_point_distance_m = max_distance_m;
  options.solver = geometry::PlaneEigenSolver::kSmallestNewton;
  const std::optional<geometry::Plane> fit = geometry::fit_plane(points, options);
  if (!fit) return std::nullopt;
  Plane plane;
  plane.normal = fit->normal.cast<float>();
  plane.offset = static_cast<float>(fit->offset_m());
  return plane;
}

}  // namespace thermolio::lio
