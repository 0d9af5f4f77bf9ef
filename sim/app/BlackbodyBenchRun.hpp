#pragma once
// `thermolio-sim blackbody-bench`: the radiometric calibration bench (sim/calib/blackbody BlackbodyRig) run
// through one or more series of set points, every frame written as a 16-bit PNG with a references.csv per
// series: the `thermolio-calib radiometric --images DIR --references DIR/references.csv` input. The bench
// keeps its source temperature and clock from one series to the next (a nominal series, then a wide one, as
// on a real bench). The simulated camera's truth (its true K, B and spectral response) goes to
// truth/rig.yaml.
//   OUT/<series>/setpointNN_frameNNNN.png, OUT/<series>/references.csv (file,temperature_c,time_s)
//   OUT/truth/rig.yaml
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace thermolio::sim {

struct BlackbodyBenchSeries {
  std::string name;                  // the folder under out_dir
  std::vector<double> set_points_c;  // in the order the bench steps through them (repeats allowed)
};

struct BlackbodyBenchOptions {
  std::string out_dir;
  std::vector<BlackbodyBenchSeries> series;
  std::uint64_t seed = 1;
  double netd_mk = 35.0;
  double fpn_sigma_dn = 0.0;
  double offset_drift_dn_per_min = 0.0;
  double source_emissivity = 0.98;
  double ambient_temperature_c = 22.0;
  double time_constant_s = 60.0;
  double dwell_s = 600.0;
  double frame_interval_s = 5.0;
};

struct BlackbodyBenchReport {
  std::size_t frames = 0;
  std::string truth_rig;  // OUT/truth/rig.yaml
};

// Throws std::invalid_argument naming the option for a bad value, std::runtime_error naming the file when one
// cannot be written.
BlackbodyBenchReport run_blackbody_bench(const BlackbodyBenchOptions& options);

}  // namespace thermolio::sim
