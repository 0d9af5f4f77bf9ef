#include "clients/analyze/merge/SessionMerger.hpp"

#include <chrono>
#include <stdexcept>

#include "clients/analyze/session/SessionAnomalies.hpp"
#include "common/config/ConfigSchema.hpp"

namespace thermolio::analyze::merge {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

SessionMerger::SessionMerger(const MergeConfig& config, const anomaly::AnomalyConfig& anomaly_config)
    : config_(config), anomaly_config_(anomaly_config) {
  config::ConfigSchema schema;
  schema.add_group("", &config_);
  schema.check("merge");
}

MergeResult SessionMerger::merge(std::span<const MergeInput> sessions,
                                 const fusion::FusionConfig& grid) const {
  if (sessions.empty() || sessions.size() > kMaxViews)
    throw std::invalid_argument("merge takes 1 to " + std::to_string(kMaxViews) + " sessions, got " +
                                std::to_string(sessions.size()));
  for (const MergeInput& s : sessions)
    if (s.voxels.empty()) throw std::invalid_argument(s.name + ": the map holds no voxels");
  const auto say = [this](const std::string& line) {
    if (progress_) progress_(line);
  };
  MergeResult r;
  auto t = std::chrono::steady_clock::now();

  say("taking " + std::to_string(sessions.size() - 1) + " sessions into the reference frame; their patches");
  std::vector<std::vector<fusion::VoxelRecord>> moved(sessions.size());
  std::vector<SurfacePatches> patches;
  for (std::size_t s = 0; s < sessions.size(); ++s) {
    const Eigen::Isometry3d& T = sessions[s].reference_from_session;
    moved[s].assign(sessions[s].voxels.begin(), sessions[s].voxels.end());
    SurfacePatches& p = patches.emplace_back(config_.patch_size_m);
    for (fusion::VoxelRecord& v : moved[s]) {
      v.position_m = (T * v.position_m.cast<double>()).cast<float>();
      p.add(v.position_m, v.weight_sum, v.observations);
    }
  }
  r.stages.push_back({"transform", seconds_since(t)});

  t = std::chrono::steady_clock::now();
  say("coverage: the area each view adds");
  r.coverage = view_coverage(patches, config_.view_tolerance_patches);
  r.stages.push_back({"coverage", seconds_since(t)});

  t = std::chrono::steady_clock::now();
  say("fusing the voxels on the reference grid, each patch from its best view");
  r.fused = fuse_views(moved, patches, grid.voxel_size_m, grid.stationary_voxel_size_m, config_);
  moved.clear();
  {
    std::vector<std::string> ids;
    for (const MergeInput& s : sessions) ids.push_back(s.session_id);
    r.merged_map.emplace(build_merged_map(r.fused.voxels, grid, std::move(ids)));
    // The map's order (a reader of the saved map gets the same); the view masks follow the positions.
    r.fused.voxels = r.merged_map->map.all_voxels();
    r.fused.views_mask.clear();
    r.fused.voxels_kept.assign(sessions.size(), 0);
    for (const fusion::VoxelRecord& v : r.fused.voxels) {
      r.fused.views_mask.push_back(
          views_of_patch(patches, patches.front().key_of(v.position_m), config_.view_tolerance_patches));
      ++r.fused.voxels_kept[v.session_index];
    }
    r.fused.same_cell_voxels += r.merged_map->duplicates;
  }
  {
    SurfacePatches merged(config_.patch_size_m);
    for (const fusion::VoxelRecord& v : r.fused.voxels)
      merged.add(v.position_m, v.weight_sum, v.observations);
    r.merged_area_m2 = merged.area_m2();
    r.merged_patches = merged.size();
  }
  r.stages.push_back({"fuse", seconds_since(t)});

  t = std::chrono::steady_clock::now();
  const AnomalyFinder find =
      find_anomalies_ ? find_anomalies_ : [this](std::span<const fusion::VoxelRecord> v) {
        return detect_session_anomalies(v, anomaly_config_).result;
      };
  std::vector<SessionDetections> detections(sessions.size());
  for (std::size_t s = 0; s < sessions.size(); ++s) {
    say("anomalies of " + sessions[s].name + " on its own");
    detections[s].anomalies = find(sessions[s].voxels).anomalies;
    detections[s].reference_from_session = sessions[s].reference_from_session;
  }
  say("anomalies of the merged model");
  r.merged_anomalies = find(r.fused.voxels);
  r.persistence = assess_persistence(r.merged_anomalies.anomalies, r.fused.voxels, r.fused.views_mask,
                                     detections, config_);
  for (SessionDetections& d : detections) r.session_anomalies.push_back(std::move(d.anomalies));
  r.stages.push_back({"anomalies", seconds_since(t)});
  return r;
}

}  // namespace thermolio::analyze::merge
