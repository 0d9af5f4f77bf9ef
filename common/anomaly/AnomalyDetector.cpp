#include "common/anomaly/AnomalyDetector.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

#include "common/anomaly/SurfaceBackground.hpp"
#include "common/anomaly/SurfacePatches.hpp"
#include "common/geometry/PlaneFit.hpp"
#include "common/geometry/VoxelGrid.hpp"
#include "common/geometry/VoxelNeighbours.hpp"

namespace thermolio::anomaly {

std::string_view to_string(AnomalyKind kind) {
  switch (kind) {
    case AnomalyKind::kMoisture: return "moisture";
    case AnomalyKind::kCrack: return "crack";
    case AnomalyKind::kDelamination: return "delamination";
    case AnomalyKind::kThermalBridge: return "thermal_bridge";
    case AnomalyKind::kUnknown: break;
  }
  return "unknown";
}

namespace {

constexpr std::int32_t kNone = -1;
constexpr double kGrowFraction = 0.25;  // clusters grow down to this fraction of their peak (edge width: 25..75 %)
constexpr std::size_t kMinCoreVoxels = 4;

// The voxels on a key-addressed grid at the map's voxel size; several voxels may share a key (the finer
// stationary voxels), so each key heads a chain.
class VoxelIndex {
 public:
  VoxelIndex(std::span<const SurfaceVoxel> voxels, double voxel_size_m)
      : voxel_size_m_(voxel_size_m), keys_(voxels.size()), next_(voxels.size(), kNone) {
    for (std::size_t i = 0; i < voxels.size(); ++i) {
      keys_[i] = key_of(voxels[i].position_m);
      const auto [index, created] = grid_.insert(keys_[i]);
      if (created) heads_.push_back(kNone);
      next_[i] = heads_[index];
      heads_[index] = static_cast<std::int32_t>(i);
    }
  }
  geometry::VoxelKey key_of(const Eigen::Vector3f& p) const {
    return geometry::voxel_key_of_scaled(Eigen::Vector3d(p.cast<double>() / voxel_size_m_));
  }
  // Calls f(j) for every voxel j in the 27 cells around voxel i (i itself included).
  template <typename F>
  void for_each_neighbour(std::uint32_t i, const std::vector<geometry::VoxelKey>& offsets, F&& f) const {
    for (const geometry::VoxelKey& o : offsets) {
      const auto index = grid_.find(keys_[i] + o);
      if (index == geometry::VoxelGrid<geometry::NoContents>::kNone) continue;
      for (std::int32_t j = heads_[index]; j != kNone; j = next_[static_cast<std::size_t>(j)]) f(static_cast<std::uint32_t>(j));
    }
  }

 private:
  double voxel_size_m_;
  geometry::VoxelGrid<geometry::NoContents> grid_;
  std::vector<std::int32_t> heads_;
  std::vector<geometry::VoxelKey> keys_;
  std::vector<std::int32_t> next_;
};

// Area of points on a plane: the number of distinct cells of edge cell_m they fall in on the plane's axes.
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

}  // namespace

AnomalyDetector::AnomalyDetector(const AnomalyConfig& config, double voxel_size_m)
    : config_(config), voxel_size_m_(voxel_size_m) {
  if (!(voxel_size_m > 0)) throw std::invalid_argument("AnomalyDetector: voxel size must be positive");
}

namespace {

// One examination of the surfaces: backgrounds (without the voxels `excluded` marks), residuals, clusters.
struct Examination {
  std::vector<float> residual, noise, background;
  std::vector<std::uint8_t> examined;
};

}  // namespace

DetectionResult AnomalyDetector::detect(std::span<const SurfaceVoxel> voxels) const {
  DetectionResult result;
  const std::size_t n = voxels.size();
  result.voxels = n;
  std::vector<Eigen::Vector3f> positions(n);
  std::vector<float> temperatures(n);
  for (std::size_t i = 0; i < n; ++i) {
    positions[i] = voxels[i].position_m;
    temperatures[i] = voxels[i].temperature_c;
  }
  SurfacePatches patches(positions, temperatures, config_);
  result.patches = patches.patches().size();
  result.edge_voxels = patches.edge_voxels();
  result.clutter_voxels = patches.clutter_voxels();
  const VoxelIndex index(voxels, voxel_size_m_);
  const std::vector<geometry::VoxelKey> offsets = geometry::neighbour_offsets(27);
  const double netd2 = config_.camera_netd_c * config_.camera_netd_c;

  const auto examine = [&](std::span<const std::uint8_t> excluded) {
    patches.remeasure(temperatures, excluded);
    const std::vector<PatchBackground> backgrounds = surface_backgrounds(patches, config_);
    Examination e{std::vector<float>(n, 0.0f), std::vector<float>(n, 0.0f), std::vector<float>(n, 0.0f),
                  std::vector<std::uint8_t>(n, 0)};
    for (std::size_t i = 0; i < n; ++i) {
      const std::int32_t p = patches.patch_of(static_cast<std::uint32_t>(i));
      if (p == SurfacePatches::kNoPatch || patches.is_edge(static_cast<std::uint32_t>(i))) continue;
      if (!excluded.empty() && excluded[i]) continue;
      if (voxels[i].mean_weight < config_.min_observation_weight) continue;
      const PatchBackground& bg = backgrounds[static_cast<std::size_t>(p)];
      if (!bg.valid) continue;
      e.examined[i] = 1;
      e.background[i] = bg.background_c;
      e.residual[i] = voxels[i].temperature_c - bg.background_c;
      const double count = std::max<double>(1.0, voxels[i].observations);
      const double std2 = double(voxels[i].temperature_std_c) * voxels[i].temperature_std_c;
      e.noise[i] = static_cast<float>(std::sqrt(double(bg.scatter_c) * bg.scatter_c + (netd2 + std2) / count));
    }
    return e;
  };

  // Reflections' borders: frames and mullions of another material, the reflection's own blurred edge. A
  // cluster most of whose voxels lie within reflection_margin_m of a reflection is not reported. Cells of the
  // margin's size: "within" is one cell, i.e. up to twice the margin.
  geometry::VoxelGrid<geometry::NoContents> reflection_cells;
  const double margin = std::max(config_.reflection_margin_m, voxel_size_m_);
  const auto margin_cell = [&](std::uint32_t i) {
    return geometry::voxel_key_of_scaled(Eigen::Vector3d(positions[i].cast<double>() / margin));
  };
  const auto near_reflection = [&](std::span<const std::uint32_t> cluster) {
    if (reflection_cells.empty() || config_.reflection_margin_m <= 0) return false;
    std::size_t near = 0;
    for (std::uint32_t i : cluster) {
      const geometry::VoxelKey k = margin_cell(i);
      for (const geometry::VoxelKey& o : offsets)
        if (reflection_cells.find(k + o) != geometry::VoxelGrid<geometry::NoContents>::kNone) {
          ++near;
          break;
        }
    }
    return 2 * near > cluster.size();
  };

  // Clusters of one examination. reflection_delta (per voxel, NaN: none) holds what an earlier pass set aside:
  // a cluster of the same sign touching it, at least half as strong, is the rest of that reflection.
  const auto find_clusters = [&](const Examination& e, std::span<const float> reflection_delta,
                                 std::vector<Anomaly>& anomalies, std::vector<SetAside>& set_aside,
                                 std::vector<float>* reflection_out) {
    const auto significant = [&](std::uint32_t i) {
      return e.examined[i] && std::abs(e.residual[i]) >=
                                  std::max<double>(config_.min_detection_delta_c, config_.detection_sigma * e.noise[i]);
    };
    std::vector<std::uint32_t> seeds;
    for (std::uint32_t i = 0; i < n; ++i)
      if (significant(i)) seeds.push_back(i);
    std::sort(seeds.begin(), seeds.end(), [&](std::uint32_t a, std::uint32_t b) {
      const float ma = std::abs(e.residual[a]), mb = std::abs(e.residual[b]);
      return ma != mb ? ma > mb : a < b;
    });
    std::vector<std::int32_t> owner(n, kNone);
    std::deque<std::uint32_t> queue;
    std::vector<std::uint32_t> core, grown;
    std::int32_t cluster_id = 0;
    for (std::uint32_t seed : seeds) {
      if (owner[seed] != kNone) continue;
      const bool warm = e.residual[seed] > 0;
      const auto same_sign = [&](std::uint32_t j) { return (e.residual[j] > 0) == warm; };
      core.clear();
      owner[seed] = cluster_id;
      queue.assign(1, seed);
      while (!queue.empty()) {
        const std::uint32_t i = queue.front();
        queue.pop_front();
        core.push_back(i);
        index.for_each_neighbour(i, offsets, [&](std::uint32_t j) {
          if (owner[j] == kNone && significant(j) && same_sign(j)) {
            owner[j] = cluster_id;
            queue.push_back(j);
          }
        });
      }
      std::vector<double> magnitudes;
      magnitudes.reserve(core.size());
      for (std::uint32_t i : core) magnitudes.push_back(std::abs(e.residual[i]));
      const double peak = quantile(magnitudes, 0.9);
      if (core.size() < kMinCoreVoxels || peak < config_.min_report_delta_c) {
        ++cluster_id;
        continue;
      }
      // Grow over the examined voxels down to kGrowFraction of the peak; note a reflection it touches.
      grown = core;
      queue.assign(core.begin(), core.end());
      const double grow_threshold = kGrowFraction * peak;
      double touched_reflection_c = 0;
      while (!queue.empty()) {
        const std::uint32_t i = queue.front();
        queue.pop_front();
        index.for_each_neighbour(i, offsets, [&](std::uint32_t j) {
          if (!reflection_delta.empty() && !std::isnan(reflection_delta[j]) &&
              std::abs(reflection_delta[j]) > std::abs(touched_reflection_c))
            touched_reflection_c = reflection_delta[j];
          if (owner[j] == kNone && e.examined[j] && same_sign(j) && std::abs(e.residual[j]) >= grow_threshold) {
            owner[j] = cluster_id;
            queue.push_back(j);
            grown.push_back(j);
          }
        });
      }
      ++cluster_id;
      std::optional<Anomaly> measured = measure(grown, e.residual, e.noise, e.background, positions, patches, seed, peak);
      if (!measured) continue;
      Anomaly& a = *measured;
      if (a.kind == AnomalyKind::kCrack ? a.length_m < config_.min_crack_length_m
                                        : a.area_m2 < config_.min_report_area_m2)
        continue;
      if (std::abs(a.delta_temperature_c) > config_.max_defect_delta_c) {
        set_aside.push_back({a.centroid_m, a.area_m2, a.delta_temperature_c, a.edge_width_m,
                             "stronger than a material defect: a sun and shade boundary or a heat source"});
        continue;
      }
      // Heat spreads in a material, so a defect's contrast fades over centimetres; a sharp edge belongs to a
      // reflection or a shadow. Large sharp regions (window glass) also leave every background.
      const bool sharp = a.kind != AnomalyKind::kCrack && a.edge_width_m <= config_.reflection_max_edge_width_m;
      const bool sharp_and_large = sharp && a.area_m2 >= config_.reflection_min_area_m2;
      const bool rest_of_reflection = a.kind != AnomalyKind::kCrack && touched_reflection_c != 0 &&
                                      (touched_reflection_c > 0) == warm &&
                                      std::abs(a.delta_temperature_c) >= 0.5 * std::abs(touched_reflection_c);
      if (sharp || rest_of_reflection) {
        set_aside.push_back({a.centroid_m, a.area_m2, a.delta_temperature_c, a.edge_width_m,
                             sharp_and_large      ? "large region with a sharp edge: a reflection (glass, metal)"
                             : rest_of_reflection ? "the rest of a reflection next to it"
                                                  : "a sharp edge: a reflection or a shadow, not a material defect"});
        if (reflection_out && (sharp_and_large || rest_of_reflection))
          for (std::uint32_t i : grown) (*reflection_out)[i] = static_cast<float>(a.delta_temperature_c);
        continue;
      }
      anomalies.push_back(std::move(a));
    }
  };

  // Pass 1 finds the reflections; pass 2 examines the surfaces again with them out of every background (a
  // window's glass would otherwise pull the background of the brick around it).
  const Examination first = examine({});
  std::vector<Anomaly> first_anomalies;
  std::vector<float> reflection(n, std::numeric_limits<float>::quiet_NaN());
  find_clusters(first, {}, first_anomalies, result.set_aside, &reflection);
  std::vector<std::uint8_t> excluded(n, 0);
  for (std::size_t i = 0; i < n; ++i) excluded[i] = std::isnan(reflection[i]) ? 0 : 1;
  const Examination second = examine(excluded);
  std::vector<Anomaly> candidates;
  find_clusters(second, std::vector<float>(reflection), candidates, result.set_aside, &reflection);
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isnan(reflection[i])) reflection_cells.insert(margin_cell(static_cast<std::uint32_t>(i)));
  for (Anomaly& a : candidates) {
    if (near_reflection(a.voxel_indices)) {
      result.set_aside.push_back({a.centroid_m, a.area_m2, a.delta_temperature_c, a.edge_width_m,
                                  "at the border of a reflection (a window's frame)"});
      continue;
    }
    result.anomalies.push_back(std::move(a));
  }

  result.delta_temperature_c.assign(n, std::numeric_limits<float>::quiet_NaN());
  for (std::size_t i = 0; i < n; ++i)
    if (second.examined[i]) result.delta_temperature_c[i] = second.residual[i];
  // Examined area, per patch on its own plane.
  std::vector<Eigen::Vector3d> points;
  for (const SurfacePatch& patch : patches.patches()) {
    points.clear();
    for (std::uint32_t m = patch.first_member; m < patch.first_member + patch.member_count; ++m) {
      const std::uint32_t v = patches.members()[m];
      if (second.examined[v]) points.push_back(positions[v].cast<double>());
    }
    if (points.empty()) continue;
    result.examined_voxels += points.size();
    const Eigen::Vector3d u = patch.plane.normal.unitOrthogonal(), w = patch.plane.normal.cross(u);
    result.examined_area_m2 += area_on_plane(points, u, w, voxel_size_m_);
  }
  std::stable_sort(result.anomalies.begin(), result.anomalies.end(), [](const Anomaly& x, const Anomaly& y) {
    return std::abs(x.peak_delta_temperature_c) * x.area_m2 > std::abs(y.peak_delta_temperature_c) * y.area_m2;
  });
  return result;
}

std::optional<Anomaly> AnomalyDetector::measure(std::span<const std::uint32_t> grown, std::span<const float> residual,
                                                std::span<const float> noise, std::span<const float> background,
                                                std::span<const Eigen::Vector3f> positions,
                                                const SurfacePatches& patches, std::uint32_t seed, double peak) const {
  const bool warm = residual[seed] > 0;
  std::vector<Eigen::Vector3d> region, all_points, plateau;
  std::vector<std::uint32_t> region_indices;
  double sum_dt = 0, sum_noise = 0, sum_background = 0;
  for (std::uint32_t i : grown) {
    const Eigen::Vector3d p = positions[i].cast<double>();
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
  const std::int32_t seed_patch = patches.patch_of(seed);
  if (seed_patch != SurfacePatches::kNoPatch) {
    const Eigen::Vector3d patch_normal = patches.patches()[static_cast<std::size_t>(seed_patch)].plane.normal;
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
