#pragma once
// The ground truth written beside a simulated run (issue 3): a folder, e.g. FILE.truth/, holding
//   trajectory.tum    the IMU/body frame in the world frame (TUM format), one line per add_pose()
//   rig.yaml          the rig the simulator used (RigCalibration::save_file)
//   trajectory.yaml   the trajectory file the run followed, verbatim (if given)
//   scene.yaml        the scene file, verbatim (if given)
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "common/rig/RigCalibration.hpp"
#include "sim/trajectory/TumFile.hpp"

namespace thermolio::sim {

class GroundTruthWriter {
 public:
  // Creates `directory` (and parents) and writes rig.yaml at once. Throws std::runtime_error (or
  // config::ConfigError for an invalid rig) naming the path.
  GroundTruthWriter(const std::string& directory, const rig::RigCalibration& rig);

  // Copies a text verbatim into the folder (e.g. "trajectory.yaml", "scene.yaml").
  void write_text(const std::string& file_name, const std::string& text) const;
  // Appends a body (IMU) pose at a stamp (ns; the stamp axis the recorded topics use).
  void add_pose(int64_t stamp_ns, const Eigen::Isometry3d& T_world_body);
  // Flushes trajectory.tum; throws on a write error.
  void close();

  const std::string& directory() const { return directory_; }
  std::string trajectory_path() const { return directory_ + "/trajectory.tum"; }
  std::string rig_path() const { return directory_ + "/rig.yaml"; }

 private:
  std::string directory_;
  std::unique_ptr<TumWriter> tum_;
};

}  // namespace thermolio::sim
