#pragma once
// Everything a simulated run is made of, loaded once and shared read-only by the sensor threads: the scene
// with its ray caster and temperature field, the rig's true motion, and the rig calibration the simulator
// actually uses (ground truth: intrinsics of the simulated lens, the imager's true K and B, extrinsics,
// device clocks).
//
// Time: t_s is the run's true time in seconds since the start (the trajectory's clock; the Livox emulator's
// "power-on"). Poses:
//   T_world_lidar(t) = T_world_body(t) * T_imu_lidar        (body = IMU frame)
//   T_world_cam(t)   = T_world_lidar(t) * T_cam_lidar^-1
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "common/rig/RigCalibration.hpp"
#include "sim/scene/RayCaster.hpp"
#include "sim/scene/Scene.hpp"
#include "sim/scene/TemperatureField.hpp"
#include "sim/trajectory/SimulatedPath.hpp"

namespace thermolio::sim {

struct SimulatedWorldConfig {
  std::string scene = "overpass";     // a shipped scene's name or a scene file
  std::string trajectory = "walk";    // a shipped trajectory's name or a trajectory file
  double time_of_day_override_h = -1; // >= 0: start at this time of day instead of the trajectory's
};

class SimulatedWorld {
 public:
  // Throws (SceneError, ConfigError, std::runtime_error) naming the file that is wrong.
  SimulatedWorld(const SimulatedWorldConfig& config, rig::RigCalibration rig);

  const Scene& scene() const { return *scene_; }
  const RayCaster& caster() const { return *caster_; }
  const TemperatureField& field() const { return *field_; }
  const SimulatedPath& trajectory() const { return *trajectory_; }
  const rig::RigCalibration& rig() const { return rig_; }
  const std::string& scene_path() const { return scene_path_; }
  const std::string& trajectory_path() const { return trajectory_path_; }

  double time_of_day_h(double t_s) const;
  Eigen::Isometry3d T_world_body(double t_s) const { return trajectory_->pose_at(t_s); }
  Eigen::Isometry3d T_world_lidar(double t_s) const { return trajectory_->pose_at(t_s) * rig_.T_imu_lidar; }
  Eigen::Isometry3d T_world_cam(double t_s) const { return T_world_lidar(t_s) * T_lidar_cam_; }

 private:
  std::string scene_path_;
  std::string trajectory_path_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<RayCaster> caster_;
  std::unique_ptr<TemperatureField> field_;
  std::unique_ptr<SimulatedPath> trajectory_;
  rig::RigCalibration rig_;
  Eigen::Isometry3d T_lidar_cam_;
  double time_of_day_offset_h_ = 0;
};

}  // namespace thermolio::sim
