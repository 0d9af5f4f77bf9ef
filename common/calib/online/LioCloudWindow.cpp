#include "common/calib/online/LioCloudWindow.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/util/Nanoseconds.hpp"

namespace thermolio::calib {
LioCloudWindow::LioCloudWindow(double keep_s) : keep_s_(keep_s), track_(keep_s + 1.0) {
  if (!(keep_s > 0) || !std::isfinite(keep_s)) {
    throw std::invalid_argument("LioCloudWindow: keep_s must be positive, got " + std::to_string(keep_s));
  }
}

void LioCloudWindow::clear() {
  scans_.clear();
  track_.clear();
}

bool LioCloudWindow::add_scan(const lio::ScanResult& scan) {
  if (scan.map_seeded || scan.body_track.empty()) {
    clear();
    if (scan.body_track.empty()) return false;
  }
  Scan s;
  s.end_ns = scan.state.stamp_ns;
  s.start_ns = scan.body_track.front().stamp_ns;
  s.well_constrained = scan.state.status == lio::LioStatus::Tracking;
  s.points.reserve(scan.world_points_m.size());
  for (const Eigen::Vector3f& p : scan.world_points_m) {
    if (p.allFinite()) s.points.push_back(p);
  }
  if (!scans_.empty() && s.end_ns <= scans_.back().end_ns) {
    clear();  // time went back: a replay restarted or the clock stepped
  }
  track_.add(std::span<const lio::TimedBodyPose>(scan.body_track));
  scans_.push_back(std::move(s));
  const int64_t keep_from = scans_.back().end_ns - util::ns_of(keep_s_);
  while (!scans_.empty() && scans_.front().end_ns < keep_from) scans_.pop_front();
  return true;
}

bool LioCloudWindow::covers(int64_t stamp_ns, double half_window_s) const {
  if (scans_.empty() || track_.empty()) return false;
  const int64_t half = util::ns_of(half_window_s);
  return scans_.front().start_ns <= stamp_ns - half && scans_.back().end_ns >= stamp_ns + half &&
         track_.first_ns() <= stamp_ns && track_.last_ns() >= stamp_ns;
}

bool LioCloudWindow::well_constrained(int64_t stamp_ns, double half_window_s) const {
  const int64_t half = util::ns_of(half_window_s);
  for (const Scan& s : scans_) {
    if (s.end_ns < stamp_ns - half || s.start_ns > stamp_ns + half) continue;
    if (!s.well_constrained) return false;
  }
  return true;
}

std::vector<Eigen::Vector3f> LioCloudWindow::points_in(const Eigen::Isometry3d& T_frame_world,
                                                       int64_t stamp_ns, double half_window_s) const {
  const int64_t half = util::ns_of(half_window_s);
  const Eigen::Isometry3f T = T_frame_world.cast<float>();
  std::vector<Eigen::Vector3f> out;
  for (const Scan& s : scans_) {
    if (s.end_ns < stamp_ns - half || s.start_ns > stamp_ns + half) continue;
    out.reserve(out.size() + s.points.size());
    for (const Eigen::Vector3f& p : s.points) out.push_back(T * p);
  }
  return out;
}

}  // namespace thermolio::calib
