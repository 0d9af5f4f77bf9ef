#include "clients/analyze/align/AlignCloud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "common/geometry/VoxelDownsample.hpp"

namespace thermolio::analyze::align {

Eigen::Vector3f position_at(const Trajectory& trajectory, int64_t stamp_ns, double max_gap_s) {
  const auto max_gap_ns = static_cast<int64_t>(max_gap_s * 1e9);
  const auto after = std::lower_bound(trajectory.begin(), trajectory.end(), stamp_ns,
                                      [](const StampedPose& p, int64_t t) { return p.stamp_ns < t; });
  if (after == trajectory.begin() || after == trajectory.end()) {
    // Before the first pose or after the last: the nearest end, if near enough.
    const StampedPose& end = after == trajectory.begin() ? trajectory.front() : trajectory.back();
    if (std::llabs(end.stamp_ns - stamp_ns) > max_gap_ns)
      return Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
    return end.position_m.cast<float>();
  }
  const StampedPose& b = *after;
  const StampedPose& a = *(after - 1);
  const double w = static_cast<double>(stamp_ns - a.stamp_ns) / static_cast<double>(b.stamp_ns - a.stamp_ns);
  return (a.position_m + w * (b.position_m - a.position_m)).cast<float>();
}

AlignCloud thin_voxels(std::span<const fusion::VoxelRecord> voxels, float leaf_m,
                       const Trajectory* trajectory, double max_viewpoint_gap_s) {
  geometry::VoxelDownsampler downsampler;
  std::vector<uint32_t> kept;
  downsampler.select(
      voxels.size(), leaf_m, [&](std::size_t i) { return voxels[i].position_m; }, kept);
  AlignCloud cloud;
  cloud.points_m.reserve(kept.size());
  for (uint32_t i : kept) cloud.points_m.push_back(voxels[i].position_m);
  if (trajectory && !trajectory->empty()) {
    cloud.viewpoints_m.reserve(kept.size());
    for (uint32_t i : kept)
      cloud.viewpoints_m.push_back(position_at(*trajectory, voxels[i].first_ns, max_viewpoint_gap_s));
  }
  return cloud;
}

AlignCloud thin_cloud(const AlignCloud& cloud, float leaf_m) {
  geometry::VoxelDownsampler downsampler;
  std::vector<uint32_t> kept;
  downsampler.select(
      cloud.size(), leaf_m, [&](std::size_t i) { return cloud.points_m[i]; }, kept);
  AlignCloud out;
  out.points_m.reserve(kept.size());
  for (uint32_t i : kept) out.points_m.push_back(cloud.points_m[i]);
  if (cloud.has_viewpoints()) {
    out.viewpoints_m.reserve(kept.size());
    for (uint32_t i : kept) out.viewpoints_m.push_back(cloud.viewpoints_m[i]);
  }
  return out;
}

}  // namespace thermolio::analyze::align
