#pragma once
// What a session folder says about how its run went, for the report's accuracy section: the daemon's health
// at the save (status.json, common/status/HealthSnapshot's JSON: LIO status, per sensor rates, losses and
// clock-sync drift, per queue drops) and the trajectory's own figures (trajectory.tum: poses, duration,
// path length, the largest step between poses). A session holds no ground truth: absolute accuracy is
// `thermolio-analyze traj`'s, against a truth file.
// Readers never throw: what cannot be read comes back as `error` (the report says so and goes on).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/util/TumDegenerateNotes.hpp"

namespace thermolio::analyze::report {

struct SensorFacts {
  std::string name, state, detail;
  double rate_hz = 0;
  uint64_t received = 0, dropped = 0, malformed = 0, reconnects = 0;
  double sync_offset_s = 0, sync_drift_ppm = 0, sync_residual_s = 0;
};

struct QueueFacts {
  std::string name;
  uint64_t capacity = 0, dropped = 0;
};

struct StatusFacts {
  std::string error;  // empty: read
  std::string lio_status, state, config_hash;
  double uptime_s = 0, cpu_percent = 0;
  uint64_t rss_bytes = 0;
  std::vector<SensorFacts> sensors;
  std::vector<QueueFacts> queues;
};

StatusFacts read_status_facts(const std::filesystem::path& status_json);

struct TrajectoryFacts {
  std::string error;  // empty: read
  std::size_t poses = 0;
  double duration_s = 0, path_length_m = 0;
  double largest_step_m = 0;  // between consecutive poses: a jump shows as an outlier here
  double start_to_end_m = 0;  // straight distance from the first to the last pose
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero(), max_m = Eigen::Vector3d::Zero();  // box of the positions
  std::vector<Eigen::Vector3d> positions_m;  // every pose's body origin, LIO world frame
  // Where the LIO reported DEGENERATE (the file's comments, common/util/TumDegenerateNotes.hpp): the geometry
  // there did not constrain the pose in some direction; times from the first pose.
  std::vector<util::DegenerateStretch> degenerate;
  int64_t first_stamp_ns = 0;
};

TrajectoryFacts read_trajectory_facts(const std::filesystem::path& tum);

}  // namespace thermolio::analyze::report
