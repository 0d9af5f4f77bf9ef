#pragma once
// A run's truth folder loaded for queries: run.yaml (scene, trajectory, epoch), rig.yaml and the simulated
// world they describe (scene, ray caster, temperature field).
#include <memory>
#include <string>

#include "common/rig/RigCalibration.hpp"
#include "sim/app/SimulatedWorld.hpp"
#include "sim/app/TruthFolder.hpp"

namespace thermolio::bench {

struct TruthWorld {
  sim::TruthRun run;
  rig::RigCalibration rig;
  std::unique_ptr<sim::SimulatedWorld> world;

  double run_time_s(int64_t stamp_ns) const { return double(stamp_ns - run.epoch_ns) * 1e-9; }
};

// run.yaml keeps the scene and trajectory paths as the simulator was given them (often relative to where it
// ran): they are tried as they are, then from the source tree. Throws std::runtime_error naming what is
// missing.
TruthWorld load_truth_world(const std::string& truth_dir);

}  // namespace thermolio::bench
