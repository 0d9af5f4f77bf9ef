#include "sim/rig/DeviceClockTruth.hpp"

#include "common/config/ConfigSchema.hpp"

namespace thermolio::sim {

std::string truth_clocks_yaml(const TruthClocks& clocks) {
  std::string out =
      "# Ground truth of the simulated device clocks: device_s = offset_s + (1 + drift_ppm * 1e-6) * "
      "true_s,\n"
      "# true_s the run's time since its start (run.yaml's epoch_ns). The Avia's IMU runs on the LiDAR's "
      "clock.\n";
  for (const auto& [name, c] : {std::pair{"lidar", clocks.lidar}, std::pair{"camera", clocks.camera}}) {
    out += std::string(name) + ":\n";
    out += "  offset_s: " + config::format_double(c.offset_s) + "\n";
    out += "  drift_ppm: " + config::format_double(c.drift_ppm) + "\n";
  }
  return out;
}

TruthClocks truth_clocks_from_yaml(const std::string& text, const std::string& source) {
  TruthClocks clocks;
  config::ConfigSchema schema;
  schema.add_group("", &clocks).load_yaml(text, source);
  return clocks;
}

TruthClocks load_truth_clocks(const std::string& path) {
  TruthClocks clocks;
  config::ConfigSchema schema;
  schema.add_group("", &clocks).load_file(path);
  return clocks;
}

}  // namespace thermolio::sim
