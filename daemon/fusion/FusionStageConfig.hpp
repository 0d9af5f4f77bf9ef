#pragma once
// What the fusion stage runs with (daemon/fusion/FusionStage.hpp): its queues' keys and, as a group, the
// pipeline's (the daemon's fusion.* keys), declared here and there (common/config/Key.hpp); the rig's camera
// and the session in the pipeline are set in code.
#include <cstddef>
#include <string>

#include "common/config/Key.hpp"
#include "common/fusion/FusionPipelineConfig.hpp"

namespace thermolio::daemon {

struct FusionStageConfig {
  // 2 s at 50 Hz.
  std::size_t frame_queue_capacity = config::key(
      &frame_queue_capacity, "frame_queue_capacity", std::size_t{100}, {std::size_t{4}, std::size_t{100000}},
      "Thermal frames queued in front of the fusion (and held waiting for their scans); when full the oldest "
      "is dropped (counted in Health as queue 'fusion/frames'); a replay waits once it is half full");
  // 2 s at 10 Hz.
  std::size_t scan_queue_capacity = config::key(
      &scan_queue_capacity, "scan_queue_capacity", std::size_t{20}, {std::size_t{2}, std::size_t{100000}},
      "Scans queued between the LIO and the fusion; when full the oldest is dropped (queue 'fusion/scans')");
  // The algorithm (camera, radiometry, T_cam_body, camera_timeout_s, wall_clock_timeouts, session, ...).
  // Live, wall_clock_timeouts makes a scan also stop waiting for frames after camera_timeout_s of wall time;
  // a replay turns it off, so that its output depends on the data only (whatever the machine's load).
  fusion::FusionPipelineConfig pipeline = config::group(&pipeline, "");

  // The keys' checks and the pipeline's rules; throws std::invalid_argument (config::KeyRefused for a key)
  // naming `where`.<key>.
  void validate(const std::string& where = "fusion") const;
};

}  // namespace thermolio::daemon
