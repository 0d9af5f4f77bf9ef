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
// A large cluster with a sharp edge is set aside as a reflection (glass mirrors the sky), not reported; the
// surfaces are then examined a second time with the reflections out of every background.
// One epoch gives the sign at that time only: a delamination seen at night is cooler than its surface and
// reads as moisture here; the epochs analysis (across the day) tells them apart.
//
// noise of a voxel = sqrt(scatter^2 + (NETD^2 + std^2) / n), scatter its surface's (SurfaceBackground), std
// and n its own observations' standard deviation and count.
//
// Incremental (issue 13 §8, the daemon's live detection): the detector keeps its voxels and every stage's
// result across examinations (the planes of each cell, each patch's median and background, each voxel's dT,
// the clusters of each connected region of voxels beyond the lowest contrast a cluster can claim). set() and
// erase() say which voxels changed; update() fits again only the cells they are in, measures again the
// patches whose edges those cells can move, recomputes the backgrounds within background_radius_m of a patch
// that changed, and clusters again only the regions holding a voxel whose dT, noise or patch changed (a
// region is all its clusters compete for, so a cluster outside it cannot change). Each stage passes on only
// what it really changed (values compared exactly), so the result after update() is the one a full
// examination of the same voxels gives: AnomalyDetector::detect() is that full examination.
//
// The result depends on the voxels only (not their order, nor the order of the changes). Single-threaded, no
// I/O; not thread-safe.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/anomaly/Anomaly.hpp"
#include "common/anomaly/AnomalyConfig.hpp"
#include "common/anomaly/SurfaceVoxel.hpp"

namespace thermolio::anomaly {

struct DetectionResult {
  std::vector<Anomaly> anomalies;   // by |peak dT| x area, strongest first
  std::vector<SetAside> set_aside;  // reflections, sharp or too strong clusters
  // Per input voxel: its temperature minus its surface's background (the dT map), NaN where not examined
  // (clutter, edges, no background).
  std::vector<float> delta_temperature_c;
  // What was examined: voxels on a surface and not at an edge; their total area on the surface (voxel size^2
  // each, which over-counts a surface the LIO's noise has thickened).
  std::size_t voxels = 0, examined_voxels = 0, edge_voxels = 0, clutter_voxels = 0, patches = 0;
  double examined_area_m2 = 0;
};

// What one IncrementalAnomalyDetector::update() did (the benchmark prints it).
struct ExaminationWork {
  std::size_t changed_voxels = 0;      // set() or erase()d since the last update
  std::size_t refitted_cells = 0;      // cells whose planes were fitted again
  std::size_t remeasured_patches = 0;  // patch medians measured again, both passes
  std::size_t background_patches = 0;  // backgrounds recomputed, both passes
  std::size_t reexamined_voxels = 0;   // voxels whose dT was recomputed, both passes
  std::size_t reclustered_voxels = 0;  // voxels of the regions clustered again, both passes
  std::size_t anomalies_changed = 0;   // reported anomalies that appeared, went or were measured again
};

class IncrementalAnomalyDetector {
 public:
  // voxel_size_m: the map's voxel edge (fusion.voxel_size_m): the grid clusters connect on. Throws
  // std::invalid_argument unless it is > 0.
  IncrementalAnomalyDetector(const AnomalyConfig& config, double voxel_size_m);
  ~IncrementalAnomalyDetector();
  IncrementalAnomalyDetector(IncrementalAnomalyDetector&&) noexcept;
  IncrementalAnomalyDetector& operator=(IncrementalAnomalyDetector&&) noexcept;

  // Voxel `index` is new or has changed (the caller's numbering: dense from 0 keeps the arrays small). A
  // voxel equal to what the detector holds is no change. Throws std::invalid_argument for a non-finite
  // position.
  void set(std::uint32_t index, const SurfaceVoxel& voxel);
  // Voxel `index` is gone (nothing when unknown).
  void erase(std::uint32_t index);
  std::size_t voxel_count() const;

  // Re-examines what the changes since the last update() affect.
  ExaminationWork update();

  // After update(): the anomalies of every voxel held, strongest first; voxel_indices in set()'s numbering.
  const std::vector<Anomaly>& anomalies() const;
  // The boxes of the anomalies the last update() added, removed or measured again (before and after).
  const std::vector<Eigen::AlignedBox3d>& changed_region() const;
  // Everything a full examination reports (delta_temperature_c indexed like set(), NaN for unknown indices).
  DetectionResult result() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

class AnomalyDetector {
 public:
  // voxel_size_m as IncrementalAnomalyDetector's.
  AnomalyDetector(const AnomalyConfig& config, double voxel_size_m);

  // One full examination; Anomaly::voxel_indices index `voxels`.
  DetectionResult detect(std::span<const SurfaceVoxel> voxels) const;

 private:
  AnomalyConfig config_;
  double voxel_size_m_;
};

}  // namespace thermolio::anomaly
