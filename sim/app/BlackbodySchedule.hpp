#pragma once
// thermolio-sim's blackbody mode (--blackbody-set-points): the thermal camera looks at a simulated extended
// blackbody (sim/calib/blackbody BlackbodyRig) instead of the scene, the source stepping through set
// temperatures in time as an operator's blackbody controller would drive it: set point k is commanded at
// k * dwell_s after the run's start and held for dwell_s (the last one holds until the run ends). The LiDAR
// and the IMU keep running in the scene.
//
// The schedule is the reference a radiometric calibration needs (the temperatures an operator reads off the
// controller); it goes into the truth folder as blackbody-schedule.csv:
//   start_s,end_s,temperature_c,start_utc_ns,end_utc_ns
// seconds relative to the run's t = 0 and the same instants as UTC ns on the run's host clock (the stamps of
// its raw/thermal frames), one row per set point. `thermolio-calib radiometric --references` reads it.
#include <cstdint>
#include <string>
#include <vector>

namespace thermolio::sim {

struct BlackbodyOptions {
  std::vector<double> set_points_c;  // empty: the camera sees the scene (blackbody mode off)
  double dwell_s = 600.0;            // time at each set point
  double time_constant_s = 60.0;     // the source's first-order approach to a set point
  double source_emissivity = 0.98;
  double ambient_temperature_c = 22.0;  // the room the source stands in (and reflects)

  bool enabled() const { return !set_points_c.empty(); }
  // Throws std::invalid_argument naming the option (--blackbody-...).
  void validate() const;
};

struct BlackbodySetPoint {
  double start_s = 0;  // since the run's t = 0
  double end_s = 0;
  double temperature_c = 0;
};

// "30:2:50" (from:step:to, both ends included), "30,40,50" or a mix ("-10:5:20,30"), in C. Throws
// std::invalid_argument naming --blackbody-set-points on a malformed list, a zero/negative step, or more
// than 1000 set points.
std::vector<double> parse_blackbody_set_points(const std::string& text);

std::vector<BlackbodySetPoint> blackbody_schedule(const BlackbodyOptions& options);
double blackbody_schedule_end_s(const BlackbodyOptions& options);
// The commanded set point at run time t_s (the first before the schedule, the last after it).
double blackbody_set_point_at(const BlackbodyOptions& options, double t_s);

// The CSV text of the schedule (header and one row per set point); epoch_ns is the UTC ns of t = 0.
std::string blackbody_schedule_csv(const BlackbodyOptions& options, std::int64_t epoch_ns);

}  // namespace thermolio::sim
