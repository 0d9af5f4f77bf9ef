#include "common/lio/Deskew.hpp"

#include <algorithm>

namespace thermolio::lio {
namespace {

// Index of the step holding t: the last track entry (except the end pose) with stamp <= t, or 0.
std::size_t step_of(const std::vector<ImuPose>& track, int64_t t_ns) {
  const auto last = track.size() >= 2 ? track.end() - 1 : track.end();
  const auto it = std::upper_bound(track.begin(), last, t_ns,
                                   [](int64_t t, const ImuPose& p) { return t < p.stamp_ns; });
  return it == track.begin() ? 0 : std::size_t(it - track.begin()) - 1;
}

BodyPose advance(const ImuPose& s, double dt) {
  return {s.R * so3_exp(s.omega_body_rad_s * dt), s.p + s.v * dt + 0.5 * s.acc_world_m_s2 * dt * dt};
}

}  // namespace

BodyPose pose_at(const std::vector<ImuPose>& track, int64_t t_ns) {
  if (t_ns >= track.back().stamp_ns) return {track.back().R, track.back().p};
  const ImuPose& s = track[step_of(track, t_ns)];
  return advance(s, std::max<double>(0.0, double(t_ns - s.stamp_ns) * 1e-9));
}

void deskew_to_end(const std::vector<LidarPoint>& points, const std::vector<ImuPose>& track,
                   const Eigen::Matrix3d& R_il, const Eigen::Vector3d& t_il, std::vector<Eigen::Vector3f>& out) {
  out.resize(points.size());
  if (points.empty()) return;
  const ImuPose& end = track.back();
  const Eigen::Matrix3d R_end_t = end.R.transpose();
  std::size_t step = step_of(track, points.front().stamp_ns);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int64_t t = points[i].stamp_ns;
    while (step + 2 < track.size() && track[step + 1].stamp_ns <= t) ++step;
    BodyPose pose;
    if (t >= end.stamp_ns) {
      pose = {end.R, end.p};
    } else {
      const ImuPose& s = track[step];
      pose = advance(s, std::max<double>(0.0, double(t - s.stamp_ns) * 1e-9));
    }
    // body(t) -> body(end)
    const Eigen::Matrix3d R_rel = R_end_t * pose.R;
    const Eigen::Vector3d t_rel = R_end_t * (pose.p - end.p);
    const Eigen::Vector3d q_body = R_rel * (R_il * points[i].position_m.cast<double>() + t_il) + t_rel;
    out[i] = (R_il.transpose() * (q_body - t_il)).cast<float>();
  }
}

}  // namespace thermolio::lio
