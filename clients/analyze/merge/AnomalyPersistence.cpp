#include "clients/analyze/merge/AnomalyPersistence.hpp"

#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace thermolio::analyze::merge {

std::vector<PersistentAnomaly> assess_persistence(std::span<const anomaly::Anomaly> merged,
                                                  std::span<const fusion::VoxelRecord> voxels,
                                                  std::span<const uint32_t> views_mask,
                                                  std::span<const SessionDetections> sessions,
                                                  const MergeConfig& config) {
  if (views_mask.size() != voxels.size())
    throw std::invalid_argument("assess_persistence: a views mask per voxel wanted");
  // Every session's centroids in the reference frame, once.
  std::vector<std::vector<Eigen::Vector3d>> centroids(sessions.size());
  for (std::size_t s = 0; s < sessions.size(); ++s)
    for (const anomaly::Anomaly& a : sessions[s].anomalies)
      centroids[s].push_back(sessions[s].reference_from_session * a.centroid_m);

  std::vector<PersistentAnomaly> out;
  out.reserve(merged.size());
  for (const anomaly::Anomaly& m : merged) {
    PersistentAnomaly p;
    p.merged_confidence = m.confidence;
    p.match.assign(sessions.size(), -1);
    p.match_distance_m.assign(sessions.size(), std::numeric_limits<double>::quiet_NaN());
    // Observed: the share of its voxels each session saw.
    std::vector<std::size_t> seen(sessions.size(), 0);
    for (const uint32_t i : m.voxel_indices)
      for (std::size_t s = 0; s < sessions.size(); ++s)
        if (views_mask[i] >> s & 1u) ++seen[s];
    for (std::size_t s = 0; s < sessions.size(); ++s)
      if (!m.voxel_indices.empty() &&
          static_cast<double>(seen[s]) >=
              config.observed_min_fraction * static_cast<double>(m.voxel_indices.size()))
        p.observed_mask |= uint32_t{1} << s;
    // Detected: the nearest same-sign anomaly of each session, by its centroid's distance to the nearest
    // voxel.
    double miss = 1.0;
    for (std::size_t s = 0; s < sessions.size(); ++s) {
      double best = std::numeric_limits<double>::infinity();
      int best_index = -1;
      for (std::size_t k = 0; k < centroids[s].size(); ++k) {
        const anomaly::Anomaly& a = sessions[s].anomalies[k];
        if ((a.delta_temperature_c > 0) != (m.delta_temperature_c > 0)) continue;
        const Eigen::Vector3d& c = centroids[s][k];
        // Cheap reject: farther than the match distance from the anomaly's box.
        const Eigen::Vector3d below = (m.min_m - c).cwiseMax(0.0), above = (c - m.max_m).cwiseMax(0.0);
        if ((below + above).norm() > config.anomaly_match_distance_m) continue;
        for (const uint32_t i : m.voxel_indices) {
          const double d = (voxels[i].position_m.cast<double>() - c).norm();
          if (d < best) {
            best = d;
            best_index = static_cast<int>(k);
          }
        }
      }
      if (best_index >= 0 && best <= config.anomaly_match_distance_m) {
        p.match[s] = best_index;
        p.match_distance_m[s] = best;
        p.detected_mask |= uint32_t{1} << s;
        const double c = sessions[s].anomalies[static_cast<std::size_t>(best_index)].confidence;
        miss *= 1.0 - c;
        p.best_single_confidence = std::max(p.best_single_confidence, c);
      }
    }
    p.views = std::popcount(p.detected_mask);
    p.observed_by = std::popcount(p.observed_mask);
    p.confidence = p.views > 0 ? 1.0 - miss : m.confidence;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace thermolio::analyze::merge
