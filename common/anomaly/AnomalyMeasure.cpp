#include "common/anomaly/AnomalyMeasure.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry/PlaneFit.hpp"

namespace thermolio::anomaly {

// Area of points on a plane: the cells of edge cell_m they fall in on the plane's axes, after a closing
// (dilate, then erode, by one cell): the LiDAR's scan lines leave gaps of a cell or two between the voxels of
// a surface seen once, and an area that counted only occupied cells would shrink with the sampling.
double area_on_plane(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                     double cell_m) {
  if (points.empty()) return 0;
  std::vector<std::pair<std::int64_t, std::int64_t>> cells;
  cells.reserve(points.size());
  std::int64_t u0 = std::numeric_limits<std::int64_t>::max(), v0 = u0, u1 = std::numeric_limits<std::int64_t>::min(), v1 = u1;
  for (const Eigen::Vector3d& p : points) {
    const auto iu = static_cast<std::int64_t>(std::floor(p.dot(u) / cell_m));
    const auto iv = static_cast<std::int64_t>(std::floor(p.dot(v) / cell_m));
    cells.emplace_back(iu, iv);
    u0 = std::min(u0, iu), u1 = std::max(u1, iu), v0 = std::min(v0, iv), v1 = std::max(v1, iv);
  }
  // A raster with a border of two cells, so the dilation never leaves it.
  const std::int64_t w = u1 - u0 + 5, h = v1 - v0 + 5;
  std::vector<std::uint8_t> occupied(static_cast<std::size_t>(w * h), 0), dilated(occupied.size(), 0);
  for (const auto& [iu, iv] : cells) occupied[static_cast<std::size_t>((iv - v0 + 2) * w + (iu - u0 + 2))] = 1;
  for (std::int64_t y = 1; y + 1 < h; ++y)
    for (std::int64_t x = 1; x + 1 < w; ++x) {
      std::uint8_t any = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) any |= occupied[static_cast<std::size_t>((y + dy) * w + x + dx)];
      dilated[static_cast<std::size_t>(y * w + x)] = any;
    }
  std::size_t count = 0;
  for (std::int64_t y = 1; y + 1 < h; ++y)
    for (std::int64_t x = 1; x + 1 < w; ++x) {
      std::uint8_t all = 1;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) all &= dilated[static_cast<std::size_t>((y + dy) * w + x + dx)];
      count += all;
    }
  return static_cast<double>(count) * cell_m * cell_m;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

std::optional<Anomaly> measure_cluster(std::span<const std::uint32_t> grown, std::span<const float> residual,
                                       std::span<const float> noise, std::span<const float> background,
                                       std::span<const SurfaceVoxel> voxels,
                                       const std::optional<Eigen::Vector3d>& seed_patch_normal, std::uint32_t seed,
                                       double peak, const AnomalyConfig& config, double voxel_size_m) {
  const AnomalyConfig& config_ = config;
  const double voxel_size_m_ = voxel_size_m;
  const bool warm = residual[seed] > 0;
  std::vector<Eigen::Vector3d> region, all_points, plateau;
  std::vector<std::uint32_t> region_indices;
  double sum_dt = 0, sum_noise = 0, sum_background = 0;
  for (std::uint32_t i : grown) {
    const Eigen::Vector3d p = voxels[i].position_m.cast<double>();
    all_points.push_back(p);
    const double magnitude = std::abs(residual[i]);
    if (magnitude >= 0.75 * peak) plateau.push_back(p);
    if (magnitude >= config_.extent_fraction * peak) {
      region.push_back(p);
      region_indices.push_back(i);
      sum_dt += residual[i];
      sum_noise += noise[i];
      sum_background += background[i];
    }
  }
  if (region.size() < 3) return std::nullopt;
  geometry::PlaneFitOptions fit_options;
  fit_options.min_spread_ratio = 0;
  const std::optional<geometry::Plane> plane = geometry::fit_plane(region, fit_options);
  Anomaly a;
  Eigen::Vector3d lo = region.front(), hi = region.front(), sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : region) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p), sum += p;
  const double count = static_cast<double>(region.size());
  a.centroid_m = sum / count;
  a.min_m = lo;
  a.max_m = hi;
  a.extent_m = hi - lo;
  a.voxels = static_cast<std::uint32_t>(region.size());
  a.voxel_indices = std::move(region_indices);
  a.delta_temperature_c = sum_dt / count;
  a.peak_delta_temperature_c = warm ? peak : -peak;
  a.noise_c = sum_noise / count;
  a.background_c = sum_background / count;
  // The surface's axes: the normal of the region's plane (a long thin crack's PCA plane may be any plane
  // through its line; then the patch's normal at its seed is the better one).
  Eigen::Vector3d normal = plane ? plane->normal : Eigen::Vector3d::UnitZ();
  if (seed_patch_normal) {
    const Eigen::Vector3d& patch_normal = *seed_patch_normal;
    if (!plane || std::sqrt(std::max(0.0, plane->eigenvalues_m2[1])) < 2 * voxel_size_m_ ||
        std::abs(patch_normal.dot(normal)) < 0.9)
      normal = patch_normal;
  }
  a.normal = normal;
  // Longest direction on the surface: the principal axis of the region's points projected onto it.
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  const Eigen::Vector3d u0 = normal.unitOrthogonal(), v0 = normal.cross(u0);
  for (const Eigen::Vector3d& p : region) {
    const Eigen::Vector2d q((p - a.centroid_m).dot(u0), (p - a.centroid_m).dot(v0));
    cov += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d major = eig.eigenvectors().col(1);
  const Eigen::Vector3d u = (major.x() * u0 + major.y() * v0).normalized(), v = normal.cross(u);
  std::vector<double> along;
  along.reserve(region.size());
  for (const Eigen::Vector3d& p : region) along.push_back(p.dot(u));
  a.area_m2 = area_on_plane(region, u, v, voxel_size_m_);
  a.length_m = quantile(along, 0.99) - quantile(along, 0.01) + voxel_size_m_;
  a.width_m = std::min(a.length_m, a.area_m2 / a.length_m);
  const double area_grown = area_on_plane(all_points, u, v, voxel_size_m_);
  const double area_plateau = area_on_plane(plateau, u, v, voxel_size_m_);
  const double perimeter_m = M_PI * (a.length_m + a.width_m) / 2;
  a.edge_width_m = (area_grown - area_plateau) / perimeter_m;

  const double snr = std::abs(a.delta_temperature_c) / std::max(1e-6, a.noise_c);
  a.confidence = 1.0 - std::exp(-0.5 * std::pow(snr / config_.detection_sigma, 2));
  const bool narrow = a.width_m <= config_.crack_max_width_m && a.length_m >= config_.crack_min_aspect * a.width_m;
  if (narrow)
    a.kind = AnomalyKind::kCrack;
  else if (!warm)
    a.kind = AnomalyKind::kMoisture;
  else if (a.length_m >= config_.bridge_min_aspect * a.width_m)
    a.kind = AnomalyKind::kThermalBridge;
  else
    a.kind = AnomalyKind::kDelamination;
  return a;
}

}  // namespace thermolio::anomaly
