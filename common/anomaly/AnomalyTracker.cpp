#include "common/anomaly/AnomalyTracker.hpp"

#include <algorithm>
#include <limits>

namespace thermolio::anomaly {

namespace {

bool inside(const std::vector<Eigen::AlignedBox3d>& region, const Eigen::Vector3d& p) {
  return std::any_of(region.begin(), region.end(), [&](const Eigen::AlignedBox3d& b) { return b.contains(p); });
}

}  // namespace

TrackerUpdate AnomalyTracker::update(const std::vector<Eigen::AlignedBox3d>& region, std::vector<Anomaly> found,
                                     std::int64_t now_ns) {
  TrackerUpdate result;
  std::vector<std::size_t> candidates;  // tracked anomalies inside the region
  for (std::size_t i = 0; i < tracked_.size(); ++i)
    if (inside(region, tracked_[i].anomaly.centroid_m)) candidates.push_back(i);
  std::vector<bool> matched(tracked_.size(), false);
  for (Anomaly& a : found) {
    if (!inside(region, a.centroid_m)) continue;
    const bool warm = a.delta_temperature_c > 0;
    std::size_t best = tracked_.size();
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i : candidates) {
      if (matched[i] || (tracked_[i].anomaly.delta_temperature_c > 0) != warm) continue;
      const double d = (tracked_[i].anomaly.centroid_m - a.centroid_m).norm();
      if (d <= match_distance_m_ && d < best_distance) best = i, best_distance = d;
    }
    a.voxel_indices.clear();  // indices into one examination's input mean nothing later
    if (best < tracked_.size()) {
      matched[best] = true;
      TrackedAnomaly& t = tracked_[best];
      t.anomaly = std::move(a);
      t.last_seen_ns = now_ns;
      ++t.observations;
      result.changed.push_back(t.id);
    } else {
      tracked_.push_back({next_id_++, std::move(a), now_ns, now_ns, 1});
      matched.push_back(true);
      result.changed.push_back(tracked_.back().id);
    }
  }
  std::vector<TrackedAnomaly> kept;
  kept.reserve(tracked_.size());
  for (std::size_t i = 0; i < tracked_.size(); ++i) {
    const bool was_candidate = std::binary_search(candidates.begin(), candidates.end(), i);
    if (was_candidate && !matched[i])
      result.dropped.push_back(tracked_[i].id);
    else
      kept.push_back(std::move(tracked_[i]));
  }
  tracked_ = std::move(kept);
  return result;
}

const TrackedAnomaly* AnomalyTracker::find(std::uint32_t id) const {
  for (const TrackedAnomaly& t : tracked_)
    if (t.id == id) return &t;
  return nullptr;
}

}  // namespace thermolio::anomaly
