#include "tests/bench/fusion_accuracy/TruthWorld.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace thermolio::bench {
namespace {

// run.yaml names the scene and trajectory as the simulator was given them, often relative to the source
// tree: found there through THERMOLIO_SOURCE_DIR (run_fusion_accuracy.sh sets it), read at run time so that
// the object does not depend on the folder the tree was cloned into.
std::string resolve_input(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  if (fs::exists(path)) return path;
  const char* source = std::getenv("THERMOLIO_SOURCE_DIR");
  const bool have_source = source != nullptr && *source != '\0';
  if (have_source && fs::path(path).is_relative() && fs::exists(fs::path(source) / path))
    return (fs::path(source) / path).string();
  throw std::runtime_error(what + " '" + path + "' (from run.yaml) not found here" +
                           (have_source ? " or under THERMOLIO_SOURCE_DIR " + std::string(source)
                                        : std::string("; set THERMOLIO_SOURCE_DIR to the source tree")));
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
