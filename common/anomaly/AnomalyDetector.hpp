#pragma once
// Thermal anomalies on the model's surfaces (issue 13 §5): every examined voxel (on a surface patch, not an
// edge) is compared with the background of its own surface (SurfaceBackground); voxels beyond
// max(min_detection_delta_c, detection_sigma x noise) seed clusters (26-connected at the map's voxel size,
// one sign), which grow over their neighbours down to 25 % of their peak contrast. Each cluster is then
// measured on its half-maximum region (AnomalyConfig::extent_fraction): centroid, box, area on the surface,
// length and width, mean and peak dT, the width of its edge; and classified:
//   crack          narrow (<= crack_max_width_m) and long (>= crack_min_aspect x its width)
//   moisture       colder than its surface (evaporation; wet material also stays cool at night)
//   delamination   warmer and compact (a hollow layer heats faster in the sun)
//   thermal bridge warmer and elongated
// A large cluster with a sharp edge is set aside as a reflection (glass mirrors the sky), not reported.
// One epoch gives the sign at that time only: a delamination seen at night is cooler than its surface and
// reads as moisture here; the epochs analysis (across the day) tells them apart.
//
// noise of a voxel = sqrt(scatter^2 + (NETD^2 + std^2) / n), scatter its surface's (SurfaceBackground), std
// and n its own observations' standard deviation and count.
//
// Single-threaded, no I/O; the result depends on the input only.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "common/anomaly/Anomaly.hpp"
#include "common/anomaly/AnomalyConfig.hpp"
#include "common/anomaly/SurfacePatches.hpp"

namespace thermolio::anomaly {

// What the detector reads of a voxel (fusion::VoxelRecord has all of it).
struct SurfaceVoxel {
  Eigen::Vector3f position_m = Eigen::Vector3f::Zero();
  float temperature_c = 0;
  float temperature_std_c = 0;
  std::uint32_t observations = 1;
  // Mean quality weight of its observations (fusion::VoxelRecord weight_sum / observations; 1: unknown): the
  // fusion's own rating of incidence, range, image border and motion blur.
  float mean_weight = 1.0f;
};

struct DetectionResult {
  std::vector<Anomaly> anomalies;   // by |peak dT| x area, strongest first
  std::vector<SetAside> set_aside;  // reflections
  // What was examined: voxels on a surface and not at an edge; their total area on the surface (voxel size^2
  // each, which over-counts a surface the LIO's noise has thickened).
  // Per input voxel: its temperature minus its surface's background (the dT map), NaN where not examined
  // (clutter, edges, no background).
  std::vector<float> delta_temperature_c;
  std::size_t voxels = 0, examined_voxels = 0, edge_voxels = 0, clutter_voxels = 0, patches = 0;
  double examined_area_m2 = 0;
};

class AnomalyDetector {
 public:
  // voxel_size_m: the map's voxel edge (fusion.voxel_size_m): the grid clusters connect on.
  AnomalyDetector(const AnomalyConfig& config, double voxel_size_m);

  DetectionResult detect(std::span<const SurfaceVoxel> voxels) const;

 private:
  // The cluster `grown` (seeded at `seed`, peak |dT| `peak`) measured and classified; nullopt when too few of
  // its voxels reach the half-maximum.
  std::optional<Anomaly> measure(std::span<const std::uint32_t> grown, std::span<const float> residual,
                                 std::span<const float> noise, std::span<const float> background,
                                 std::span<const Eigen::Vector3f> positions, const SurfacePatches& patches,
                                 std::uint32_t seed, double peak) const;

  AnomalyConfig config_;
  double voxel_size_m_;
};

}  // namespace thermolio::anomaly
