#include "sim/app/TruthFolder.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/app/LivoxSetup.hpp"

namespace thermolio::sim {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TruthFolder::TruthFolder(const std::string& directory, const SimulatedWorld& world, const SimOptions& o,
                         int64_t epoch_ns)
    : writer_(directory, world.rig()) {
  writer_.write_text("scene.yaml", read_text(world.scene_path()));
  writer_.write_text("trajectory.yaml", read_text(world.trajectory_path()));
  YAML::Emitter y;
  y << YAML::Comment("thermolio-sim run: enough to reproduce it and to ask its true temperatures");
  y << YAML::BeginMap;
  y << YAML::Key << "scene_path" << YAML::Value << world.scene_path();
  y << YAML::Key << "trajectory_path" << YAML::Value << world.trajectory_path();
  y << YAML::Key << "time_of_day_override_h" << YAML::Value << o.world.time_of_day_override_h;
  y << YAML::Key << "start_time_of_day_h" << YAML::Value << world.time_of_day_h(0.0);
  y << YAML::Key << "epoch_ns" << YAML::Value << epoch_ns;
  y << YAML::Key << "duration_s" << YAML::Value << o.duration_s;
  y << YAML::Key << "seed" << YAML::Value << o.seed;
  y << YAML::Key << "device_id" << YAML::Value << o.device_id;
  y << YAML::Key << "lidar_model" << YAML::Value << o.lidar_model;
  y << YAML::Key << "lidar_data_type" << YAML::Value << o.lidar_data_type;
  y << YAML::Key << "lidar_range_noise_m" << YAML::Value << o.lidar_range_noise_m;
  y << YAML::Key << "lidar_packet_loss" << YAML::Value << o.lidar_packet_loss;
  y << YAML::Key << "imu" << YAML::Value << to_string(livox_setup(o).imu);
  y << YAML::Key << "thermal_frame_rate_hz" << YAML::Value << o.thermal_frame_rate_hz;
  y << YAML::Key << "thermal_pixel_format" << YAML::Value << o.thermal_pixel_format;
  y << YAML::Key << "thermal_netd_mk" << YAML::Value << o.thermal_netd_mk;
  if (o.blackbody.enabled()) {
    y << YAML::Key << "blackbody" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "set_points_c" << YAML::Value << YAML::Flow << o.blackbody.set_points_c;
    y << YAML::Key << "dwell_s" << YAML::Value << o.blackbody.dwell_s;
    y << YAML::Key << "time_constant_s" << YAML::Value << o.blackbody.time_constant_s;
    y << YAML::Key << "source_emissivity" << YAML::Value << o.blackbody.source_emissivity;
    y << YAML::Key << "ambient_temperature_c" << YAML::Value << o.blackbody.ambient_temperature_c;
    y << YAML::Key << "schedule" << YAML::Value << "blackbody-schedule.csv";
    y << YAML::EndMap;
  }
  y << YAML::EndMap;
  writer_.write_text("run.yaml", std::string(y.c_str()) + "\n");
  writer_.write_text("clocks.yaml", truth_clocks_yaml(simulated_clocks(o)));
  if (o.blackbody.enabled()) writer_.write_text("blackbody-schedule.csv", blackbody_schedule_csv(o.blackbody, epoch_ns));
}

TruthRun read_truth_run(const std::string& dir) {
  const std::string path = dir + "/run.yaml";
  try {
    const YAML::Node n = YAML::LoadFile(path);
    TruthRun r;
    r.scene_path = n["scene_path"].as<std::string>();
    r.trajectory_path = n["trajectory_path"].as<std::string>();
    r.time_of_day_override_h = n["time_of_day_override_h"].as<double>();
    r.epoch_ns = n["epoch_ns"].as<int64_t>();
    return r;
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace thermolio::sim
