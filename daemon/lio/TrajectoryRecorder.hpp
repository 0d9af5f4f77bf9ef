#pragma once
// The recorder of a session's estimated trajectory: the body (IMU) pose at the end of every processed scan,
// kept in memory (10 Hz scans: ~60 B a pose, ~2 MB an hour) and written as TUM on `save` and at exit
// (--trajectory-out). Stamps are the raw topics' stamp_ns (host clock, UTC ns), the time base of the
// simulator's FILE.truth/trajectory.tum, so the two compare directly. (Not the trajectories the simulator
// follows, sim/trajectory, nor the ones thermolio-analyze evaluates, clients/analyze/trajectory.)
//
// TUM: one line per pose, "t x y z qx qy qz qw": t in seconds with all nine decimals of the nanoseconds
// (integer arithmetic: exact), the body origin in the LIO world frame (m) and the unit quaternion
// body -> world. A re-initialisation starts a new world frame; its first pose is preceded by a comment. So
// are a degenerate stretch ("# degenerate from T: <weak directions> ...") and the first pose after it
// ("# constrained again from T (degenerate for S s)"): where the geometry is less certain, in the file the
// session keeps.
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "common/util/TumFormat.hpp"

namespace thermolio::daemon {

struct TrajectoryPose {
  int64_t stamp_ns = 0;
  Eigen::Quaterniond R_world_body{1, 0, 0, 0};
  Eigen::Vector3d p_world_body_m{0, 0, 0};
  uint32_t segment = 0;  // world frame number: increases at every re-initialisation
  // The LIO reported DEGENERATE for this scan: geometry did not constrain some direction, the pose there is
  // the IMU's prediction. note: the LIO's detail (the weak directions), kept only on degenerate poses.
  bool degenerate = false;
  std::string note;
};

// "1765000000.000000345": seconds with exactly nine decimals, for any int64 (negative too).
using util::format_tum_stamp;
// One TUM line without the newline; the shortest text that reads back as the same doubles.
std::string format_tum_line(const TrajectoryPose& pose);

// Thread-safe: the LIO thread appends, the command and main threads write files.
class TrajectoryRecorder {
 public:
  // Appends a pose; poses that do not advance in time (a replay started again, a clock step back) are
  // refused and counted, so the file stays strictly increasing in t as TUM tools expect.
  bool add(const TrajectoryPose& pose);
  // The next poses belong to a new world frame (after a reset).
  void start_segment();
  void clear();

  std::size_t size() const;
  uint64_t refused() const;
  std::vector<TrajectoryPose> poses() const;

  // Writes every pose to `path` (beside it first, then renamed: a reader never sees half a file); creates
  // the parent folder. Returns the number of poses written. Throws std::runtime_error naming the path.
  std::size_t write_tum(const std::filesystem::path& path) const;

 private:
  mutable std::mutex mutex_;
  std::vector<TrajectoryPose> poses_;
  uint32_t segment_ = 0;
  uint64_t refused_ = 0;
};

}  // namespace thermolio::daemon
