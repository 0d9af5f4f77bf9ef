#include "clients/analyze/trajectory/Association.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace thermolio::analyze {

Eigen::Isometry3d interpolate_pose(const StampedPose& a, const StampedPose& b, int64_t stamp_ns) {
  // The fraction from integer differences: exact 0 and 1 at the samples, no loss on epoch stamps.
  const double span = static_cast<double>(b.stamp_ns - a.stamp_ns);
  const double f = span > 0 ? static_cast<double>(stamp_ns - a.stamp_ns) / span : 0.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = a.position_m + f * (b.position_m - a.position_m);
  T.linear() = a.orientation.slerp(f, b.orientation).normalized().toRotationMatrix();   // shortest arc
  return T;
}

Association associate(const Trajectory& estimate, const Trajectory& truth, const AssociationConfig& config) {
  const auto increasing = [](const Trajectory& t) {
    return std::adjacent_find(t.begin(), t.end(), [](const StampedPose& a, const StampedPose& b) {
             return b.stamp_ns <= a.stamp_ns;
           }) == t.end();
  };
  if (!increasing(estimate) || !increasing(truth)) {
    throw std::invalid_argument("associate: the stamps of the estimate and the truth must increase");
  }
  Association out;
  out.poses.reserve(estimate.size());
  const int64_t max_gap_ns = static_cast<int64_t>(std::llround(config.max_time_gap_s * 1e9));
  auto upper = truth.begin();
  for (const StampedPose& e : estimate) {
    if (truth.empty() || e.stamp_ns < truth.front().stamp_ns || e.stamp_ns > truth.back().stamp_ns) {
      ++out.skipped_outside_truth;
      continue;
    }
    // First truth sample strictly after the stamp; estimates increase, so the search only moves forward.
    upper = std::upper_bound(upper, truth.end(), e.stamp_ns,
                             [](int64_t t, const StampedPose& p) { return t < p.stamp_ns; });
    AssociatedPose pair;
    pair.stamp_ns = e.stamp_ns;
    pair.T_world_estimate = e.pose();
    const StampedPose& before = *(upper - 1);
    if (before.stamp_ns == e.stamp_ns) {   // on a sample: no interpolation, so no gap to bridge
      pair.T_world_truth = before.pose();
    } else {
      // Not on a sample and not after the last one, so `upper` is a sample after the stamp.
      const StampedPose& after = *upper;
      if (after.stamp_ns - before.stamp_ns > max_gap_ns) {
        ++out.skipped_truth_gap;
        continue;
      }
      pair.T_world_truth = interpolate_pose(before, after, e.stamp_ns);
    }
    out.poses.push_back(pair);
  }
  return out;
}

}  // namespace thermolio::analyze
