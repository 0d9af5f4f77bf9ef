#pragma once
// Stable identities for anomalies found again and again as a map grows (the daemon's live detection): each
// examination covers a region (the boxes of the tiles that changed); an anomaly found there is the same one
// as a tracked anomaly of the same sign whose centroid lies within match_distance_m (nearest first), which
// keeps its id, counts one more observation (persistence) and takes the new measurement; an unmatched one is
// new and gets the next id. A tracked anomaly inside the region that was not found again is dropped.
// Single-threaded, no I/O.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "common/anomaly/Anomaly.hpp"

namespace thermolio::anomaly {

struct TrackedAnomaly {
  std::uint32_t id = 0;
  Anomaly anomaly;
  std::int64_t first_seen_ns = 0, last_seen_ns = 0;
  std::uint32_t observations = 0;  // examinations that found it
};

struct TrackerUpdate {
  std::vector<std::uint32_t> changed;  // ids new or re-measured by this update
  std::vector<std::uint32_t> dropped;  // ids no longer found in the region
};

class AnomalyTracker {
 public:
  explicit AnomalyTracker(double match_distance_m = 0.3) : match_distance_m_(match_distance_m) {}

  // `found`: what the examination of `region` (boxes, world frame) found; anomalies whose centroid is outside
  // every box are ignored (they belong to another region's examination).
  TrackerUpdate update(const std::vector<Eigen::AlignedBox3d>& region, std::vector<Anomaly> found,
                       std::int64_t now_ns);

  const std::vector<TrackedAnomaly>& tracked() const { return tracked_; }
  const TrackedAnomaly* find(std::uint32_t id) const;

 private:
  double match_distance_m_;
  std::uint32_t next_id_ = 1;
  std::vector<TrackedAnomaly> tracked_;
};

}  // namespace thermolio::anomaly
