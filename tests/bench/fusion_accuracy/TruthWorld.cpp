#include "tests/bench/fusion_accuracy/TruthWorld.hpp"

#include <filesystem>
#include <stdexcept>

namespace thermolio::bench {
namespace {

std::string resolve_input(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  if (fs::exists(path)) return path;
  const fs::path from_source = fs::path(THERMOLIO_BENCH_SOURCE_DIR) / path;
  if (fs::path(path).is_relative() && fs::exists(from_source)) return from_source.string();
  throw std::runtime_error(what + " '" + path + "' (from run.yaml) not found here or under " +
                           std::string(THERMOLIO_BENCH_SOURCE_DIR));
}

}  // namespace

TruthWorld load_truth_world(const std::string& truth_dir) {
  TruthWorld t;
  t.run = sim::read_truth_run(truth_dir);
  t.rig = rig::RigCalibration::load_file(truth_dir + "/rig.yaml");
  const sim::SimulatedWorldConfig wc{resolve_input(t.run.scene_path, "scene"),
                                     resolve_input(t.run.trajectory_path, "trajectory"),
                                     t.run.time_of_day_override_h};
  t.world = std::make_unique<sim::SimulatedWorld>(wc, t.rig);
  return t;
}

}  // namespace thermolio::bench
