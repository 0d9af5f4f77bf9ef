#pragma once
// The ground truth beside a simulated run (FILE.truth/):
//   trajectory.tum   the body (IMU) frame in the world at 200 Hz, stamped on the run's host clock
//   rig.yaml         the rig the simulator used: intrinsics, K and B, T_cam_lidar, T_imu_lidar (a rig file)
//   clocks.yaml      the true device clocks (sim/rig/DeviceClockTruth.hpp)
//   run.yaml         how to reproduce and query the run: scene and trajectory files, epoch, seed, options
//   scene.yaml, trajectory.yaml   verbatim copies of the inputs
//   blackbody-schedule.csv        blackbody mode only: the set points' windows (BlackbodySchedule.hpp)
// `thermolio-sim truth-temperature --truth FILE.truth` answers the true temperature of any world point at
// any stamp from it (TruthQuery).
#include <cstdint>
#include <string>

#include "sim/app/SimOptions.hpp"
#include "sim/app/SimulatedWorld.hpp"
#include "sim/trajectory/GroundTruthWriter.hpp"

namespace thermolio::sim {

class TruthFolder {
 public:
  // epoch_ns: host-clock stamp of run time t = 0.
  TruthFolder(const std::string& directory, const SimulatedWorld& world, const SimOptions& options, int64_t epoch_ns);
  void add_pose(int64_t stamp_ns, const Eigen::Isometry3d& T_world_body) { writer_.add_pose(stamp_ns, T_world_body); }
  void close() { writer_.close(); }
  const std::string& directory() const { return writer_.directory(); }

 private:
  GroundTruthWriter writer_;
};

// What run.yaml holds, read back.
struct TruthRun {
  std::string scene_path;
  std::string trajectory_path;
  double time_of_day_override_h = -1;
  int64_t epoch_ns = 0;
};
TruthRun read_truth_run(const std::string& truth_directory);

}  // namespace thermolio::sim
