#pragma once
// Which part of a recording makes the static capture of the extrinsic calibration (paper §3.3: the rig
// stands still ~15 s while the Livox's non-repetitive pattern fills the field of view).
#include <string>

#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct CaptureConfig {
  // Window, relative to the first raw/lidar or raw/thermal message of the recording.
  double start_s = config::key(&start_s, "start_s", 0.0, config::non_negative,
                               "Start of the capture window after the recording's first raw/lidar or "
                               "raw/thermal message, seconds");
  double duration_s = config::key(&duration_s, "duration_s", 15.0, config::positive,
                                  "Length of the capture window, seconds (the rig stands still ~15 s)");
  // Only this device's channels (the channel metadata's device_id); empty: any.
  std::string device_id = config::key(&device_id, "device_id", std::string(),
                                      "Only this device's channels of the recording (empty: any)");
  // Points nearer than this are dropped: Livox reports "no return" as (0, 0, 0), and the rig's own
  // mounting hardware shows up within a few centimetres.
  double min_range_m =
      config::key(&min_range_m, "min_range_m", 0.3, config::non_negative,
                  "LiDAR points nearer than this are dropped (no-return zeros, the rig's own "
                  "mounting), metres");
  // Points farther than this are dropped (beyond it the beam footprint smears the edges).
  double max_range_m = config::key(&max_range_m, "max_range_m", 60.0, config::positive,
                                   "LiDAR points farther than this are dropped (the beam footprint smears "
                                   "edges), metres; above min_range_m");
  // A capture shorter than this (LiDAR span or thermal frames) is refused: too few points to fit planes.
  double min_lidar_span_s = config::key(&min_lidar_span_s, "min_lidar_span_s", 1.0, config::non_negative,
                                        "A capture whose LiDAR data spans less than this is refused, "
                                        "seconds; at most duration_s");
  int min_thermal_frames = config::key(&min_thermal_frames, "min_thermal_frames", 1, config::at_least(1),
                                       "A capture with fewer thermal frames is refused");

  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key>.
  void validate(const std::string& where = "extrinsic.capture") const;
};

}  // namespace thermolio::calib
