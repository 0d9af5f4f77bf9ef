#pragma once
// An anomaly seen from several views gains confidence (issue 13 section 4: persistence). The anomalies of the
// merged model are compared with those each session's own model shows on its own (detected on that session's
// map alone, centroids taken into the reference frame):
//   views        sessions that detected it independently: an anomaly of the same sign (warmer / colder than
//                its surface) whose centroid lies within anomaly_match_distance_m of one of its voxels;
//   observed_by  sessions that saw its surface: at least observed_min_fraction of its voxels are in patches
//                the session saw (ViewFusion's views mask), detected there or not;
//   confidence   1 - prod over the detecting sessions of (1 - c_s), c_s each one's own detection confidence:
//                the chance that not every independent detection is a false alarm, if the sessions' false
//                alarms are independent (other viewpoints, other reflections, other noise). One view alone
//                leaves its confidence as it was; none (only the merged model, with more surface around the
//                defect, shows it) leaves the merged detection's. A session that observed the surface but
//                did not detect the anomaly lowers nothing: it is reported (observed_by > views) for the user
//                to weigh, not folded in, since a worse view (grazing, far) may miss what a better one sees.
// Plain computation, no I/O.
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "clients/analyze/merge/MergeConfig.hpp"
#include "common/anomaly/Anomaly.hpp"
#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze::merge {

struct SessionDetections {
  std::vector<anomaly::Anomaly> anomalies;  // as detected on the session's own map, in its own frame
  Eigen::Isometry3d reference_from_session = Eigen::Isometry3d::Identity();
};

struct PersistentAnomaly {
  uint32_t detected_mask = 0;  // bit s: session s detected it on its own
  uint32_t observed_mask = 0;  // bit s: session s saw its surface
  int views = 0, observed_by = 0;
  std::vector<int> match;                // per session: index of its own anomaly that matched, or -1
  std::vector<double> match_distance_m;  // per session: its centroid's distance to the nearest voxel, or NaN
  double merged_confidence = 0;          // the merged detection's own
  double best_single_confidence = 0;     // the largest c_s of the detecting sessions (0 for none)
  double confidence = 0;
};

// One entry per anomaly of `merged` (anomalies of the merged model; voxel_indices index `voxels`).
// views_mask[i]: the sessions that saw merged voxel i.
std::vector<PersistentAnomaly> assess_persistence(std::span<const anomaly::Anomaly> merged,
                                                  std::span<const fusion::VoxelRecord> voxels,
                                                  std::span<const uint32_t> views_mask,
                                                  std::span<const SessionDetections> sessions,
                                                  const MergeConfig& config);

}  // namespace thermolio::analyze::merge
