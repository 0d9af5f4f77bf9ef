#pragma once
// Fuses sessions taken from different viewpoints of one structure into one model (issue 13 section 4, paper
// §4.5). The pipeline only wires the stages:
//   1. every session's voxels taken into the reference (first) session's frame by its registration;
//   2. the patches each session occupies (SurfacePatches) and the area each adds (ViewCoverage);
//   3. the voxels fused on the reference's grid, each patch from its best view, with per-voxel view masks
//      (ViewFusion), and made a thermal voxel map (MergedMap); the result's voxels are the map's, in the
//      order a reader of its saved map.tlmap gets them, so that an analysis of the saved folder sees the same
//      input;
//   4. anomalies on the merged model and on each session's own model, matched: views, confidence
//      (AnomalyPersistence).
// The registrations are the caller's (align's SessionAligner, or transform files): this class does no I/O.
// Single-threaded; progress through an explicit callback slot.
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "clients/analyze/merge/AnomalyPersistence.hpp"
#include "clients/analyze/merge/MergeConfig.hpp"
#include "clients/analyze/merge/MergedMap.hpp"
#include "clients/analyze/merge/ViewCoverage.hpp"
#include "clients/analyze/merge/ViewFusion.hpp"
#include "common/anomaly/AnomalyConfig.hpp"
#include "common/anomaly/AnomalyDetector.hpp"
#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze::merge {

struct MergeInput {
  std::string name;                                                          // for messages
  std::string session_id;                                                    // the merged map's session table
  std::span<const fusion::VoxelRecord> voxels;                               // in the session's own frame
  Eigen::Isometry3d reference_from_session = Eigen::Isometry3d::Identity();  // identity for the reference
};

struct StageTime {
  std::string stage;
  double seconds = 0;
};

struct MergeResult {
  // The merged voxels, in the reference frame, as merged_map's all_voxels() lists them (views_mask and
  // voxels_kept to match); the counters of the fusion.
  FusedViews fused;
  std::optional<MergedMap> merged_map;
  std::vector<ViewCoverage> coverage;  // per session, in the order given
  double merged_area_m2 = 0;           // of the merged voxels' patches
  std::size_t merged_patches = 0;
  anomaly::DetectionResult merged_anomalies;                     // voxel_indices index fused.voxels
  std::vector<std::vector<anomaly::Anomaly>> session_anomalies;  // each session's own, in its own frame
  std::vector<PersistentAnomaly> persistence;                    // per merged anomaly
  std::vector<StageTime> stages;
};

// How the anomalies of a model are found: every voxel (records as given; the result's voxel_indices index
// them). The command's finds them as `anomalies` does (the glass set aside); without one,
// detect_session_anomalies.
using AnomalyFinder = std::function<anomaly::DetectionResult(std::span<const fusion::VoxelRecord>)>;

class SessionMerger {
 public:
  // Throws std::invalid_argument when a config key is out of its range.
  SessionMerger(const MergeConfig& config, const anomaly::AnomalyConfig& anomaly_config);

  void set_progress(std::function<void(std::string_view)> progress) { progress_ = std::move(progress); }
  void set_anomaly_finder(AnomalyFinder finder) { find_anomalies_ = std::move(finder); }

  // grid: the reference map's configuration (voxel sizes, tiles). Throws std::invalid_argument for fewer than
  // 1 or more than kMaxViews sessions, or a session without voxels (named).
  MergeResult merge(std::span<const MergeInput> sessions, const fusion::FusionConfig& grid) const;

 private:
  MergeConfig config_;
  anomaly::AnomalyConfig anomaly_config_;
  std::function<void(std::string_view)> progress_;
  AnomalyFinder find_anomalies_;
};

}  // namespace thermolio::analyze::merge
