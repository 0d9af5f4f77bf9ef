#include "daemon/lio/TrajectoryRecorder.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "common/util/Folders.hpp"
#include "common/util/TumDegenerateNotes.hpp"

namespace thermolio::daemon {

std::string format_tum_line(const TrajectoryPose& pose) {
  const Eigen::Quaterniond q = pose.R_world_body.normalized();
  const Eigen::Vector3d& p = pose.p_world_body_m;
  return util::format_tum_line(pose.stamp_ns, p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
}

bool TrajectoryRecorder::add(const TrajectoryPose& pose) {
  const bool finite = pose.p_world_body_m.allFinite() && pose.R_world_body.coeffs().allFinite() &&
                      pose.R_world_body.norm() > 0.5;
  std::lock_guard lock(mutex_);
  if (!finite || (!poses_.empty() && pose.stamp_ns <= poses_.back().stamp_ns)) {
    ++refused_;
    return false;
  }
  TrajectoryPose p = pose;
  p.segment = segment_;
  poses_.push_back(p);
  return true;
}

void TrajectoryRecorder::start_segment() {
  std::lock_guard lock(mutex_);
  if (!poses_.empty() && poses_.back().segment == segment_) ++segment_;
}

void TrajectoryRecorder::clear() {
  std::lock_guard lock(mutex_);
  poses_.clear();
  segment_ = 0;
  refused_ = 0;
}

std::size_t TrajectoryRecorder::size() const {
  std::lock_guard lock(mutex_);
  return poses_.size();
}

uint64_t TrajectoryRecorder::refused() const {
  std::lock_guard lock(mutex_);
  return refused_;
}

std::vector<TrajectoryPose> TrajectoryRecorder::poses() const {
  std::lock_guard lock(mutex_);
  return poses_;
}

std::size_t TrajectoryRecorder::write_tum(const std::filesystem::path& path) const {
  const std::vector<TrajectoryPose> copy = poses();
  util::create_parent_folder(path);
  const std::filesystem::path tmp = path.string() + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp.string() + ": cannot open for writing");
    out << "# thermolio-daemon LIO trajectory: t[s] x y z qx qy qz qw, body (IMU) frame in the LIO world frame\n";
    uint32_t segment = copy.empty() ? 0 : copy.front().segment;
    bool degenerate = false;
    int64_t degenerate_since_ns = 0;
    for (const auto& p : copy) {
      if (p.segment != segment) {
        out << "# re-initialised: a new world frame from here\n";
        segment = p.segment;
      }
      if (p.degenerate && !degenerate) {
        out << util::format_degenerate_start(p.stamp_ns, p.note) << '\n';
        degenerate_since_ns = p.stamp_ns;
      } else if (!p.degenerate && degenerate) {
        out << util::format_degenerate_end(p.stamp_ns, degenerate_since_ns) << '\n';
      }
      degenerate = p.degenerate;
      out << format_tum_line(p) << '\n';
    }
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": write error");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot rename " + tmp.string() + " onto it: " + ec.message());
  return copy.size();
}

}  // namespace thermolio::daemon
