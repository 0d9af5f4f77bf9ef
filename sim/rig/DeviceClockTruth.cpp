#include "sim/rig/DeviceClockTruth.hpp"

#include <charconv>
#include <cmath>

#include "common/rig/StrictYaml.hpp"

namespace thermolio::sim {
namespace {

std::string format_double(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  std::string s(buf, ec == std::errc() ? end : buf);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

DeviceClockTruth read_clock(const rig::StrictMap& root, const std::string& key) {
  const rig::StrictMap m = root.map(key);
  DeviceClockTruth c{m.number("offset_s"), m.number("drift_ppm")};
  if (std::abs(c.drift_ppm) >= 1e5) m.fail("drift_ppm", "must be within +-1e5 ppm");
  return c;
}

}  // namespace

std::string truth_clocks_yaml(const TruthClocks& clocks) {
  std::string out =
      "# Ground truth of the simulated device clocks: device_s = offset_s + (1 + drift_ppm * 1e-6) * "
      "true_s,\n"
      "# true_s the run's time since its start (run.yaml's epoch_ns). The Avia's IMU runs on the LiDAR's "
      "clock.\n";
  for (const auto& [name, c] : {std::pair{"lidar", clocks.lidar}, std::pair{"camera", clocks.camera}}) {
    out += std::string(name) + ":\n";
    out += "  offset_s: " + format_double(c.offset_s) + "\n";
    out += "  drift_ppm: " + format_double(c.drift_ppm) + "\n";
  }
  return out;
}

TruthClocks truth_clocks_from_yaml(const std::string& text, const std::string& source) {
  const rig::StrictMap root(rig::parse_yaml_text(text, source), source);
  TruthClocks clocks{read_clock(root, "lidar"), read_clock(root, "camera")};
  root.finish();
  return clocks;
}

TruthClocks load_truth_clocks(const std::string& path) {
  const rig::StrictMap root(rig::parse_yaml_file(path), path);
  TruthClocks clocks{read_clock(root, "lidar"), read_clock(root, "camera")};
  root.finish();
  return clocks;
}

}  // namespace thermolio::sim
