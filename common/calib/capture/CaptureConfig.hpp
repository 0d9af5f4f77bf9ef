#pragma once
// Which part of a recording makes the static capture of the extrinsic calibration (paper §3.3: the rig
// stands still ~15 s while the Livox's non-repetitive pattern fills the field of view).
#include <string>

namespace thermolio::calib {

struct CaptureConfig {
  // Window, relative to the first raw/lidar or raw/thermal message of the recording.
  double start_s = 0.0;
  double duration_s = 15.0;
  // Only this device's channels (the channel metadata's device_id); empty: any.
  std::string device_id;
  // Points nearer than this are dropped: Livox reports "no return" as (0, 0, 0), and the rig's own
  // mounting hardware shows up within a few centimetres.
  double min_range_m = 0.3;
  // Points farther than this are dropped (beyond it the beam footprint smears the edges).
  double max_range_m = 60.0;
  // A capture shorter than this (LiDAR span or thermal frames) is refused: too few points to fit planes.
  double min_lidar_span_s = 1.0;
  int min_thermal_frames = 1;

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

}  // namespace thermolio::calib
