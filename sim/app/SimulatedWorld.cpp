#include "sim/app/SimulatedWorld.hpp"

#include <cmath>

#include "sim/scene/SceneLoader.hpp"

namespace thermolio::sim {

SimulatedWorld::SimulatedWorld(const SimulatedWorldConfig& config, rig::RigCalibration rig)
    : scene_path_(resolve_scene_path(config.scene)),
      trajectory_path_(SimulatedPath::file_for_name(config.trajectory, default_trajectory_directory())),
      rig_(std::move(rig)) {
  rig_.validate("simulated rig");
  scene_ = std::make_unique<Scene>(Scene::load(scene_path_));
  caster_ = std::make_unique<RayCaster>(*scene_);
  field_ = std::make_unique<TemperatureField>(*scene_, *caster_);
  trajectory_ = std::make_unique<SimulatedPath>(SimulatedPath::load_file(trajectory_path_));
  T_lidar_cam_ = rig_.T_cam_lidar.inverse();
  if (config.time_of_day_override_h >= 0) {
    time_of_day_offset_h_ = config.time_of_day_override_h - trajectory_->start_time_of_day_h();
  }
}

double SimulatedWorld::time_of_day_h(double t_s) const {
  const double h = std::fmod(trajectory_->time_of_day_h(t_s) + time_of_day_offset_h_, 24.0);
  return h < 0 ? h + 24.0 : h;
}

}  // namespace thermolio::sim
