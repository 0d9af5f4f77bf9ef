#pragma once
// How the LIO publisher sends its results (daemon/lio/LioPublisher.hpp): the lio.pose_rate_hz and
// lio.publish_cloud keys, declared here (common/config/Key.hpp), and the wiring the daemon sets in code.
#include <cstddef>
#include <string>

#include "common/codec/EncodeOptions.hpp"
#include "common/config/Key.hpp"

namespace thermolio::daemon {

struct LioPublisherConfig {
  // Estimator::latest() is IMU-rate (200 Hz) fresh; 50 Hz is the rate a viewer draws a moving rig at.
  double pose_rate_hz = config::key(&pose_rate_hz, "pose_rate_hz", 50.0, {1.0, 1000.0},
                                    "Rate of thermolio/pose (wall clock), from the IMU-propagated latest "
                                    "state; a pose is sent only when newer than the last");
  bool publish_cloud =
      config::key(&publish_cloud, "publish_cloud", true,
                  "Publish every processed scan on thermolio/cloud: deskewed world-frame points, "
                  "Draco-encoded (with temperatures, by the fusion stage, when fusion.enabled)");
  // Not keys.
  std::size_t cloud_queue_scans = 8;  // ~0.8 s of 10 Hz scans
  std::string frame_id = "world";     // the LIO world frame: gravity-aligned, fixed at initialisation
  // Scans are in acquisition order: the sequential method keeps it and is smaller (EncodeOptions.hpp).
  codec::EncodeOptions cloud_encoding = [] {
    codec::EncodeOptions o;
    o.keep_order = true;
    return o;
  }();

  // The keys' checks; throws config::KeyRefused naming `where`.<key>.
  void validate(const std::string& where = "lio") const { config::validate_keys(*this, where); }
};

}  // namespace thermolio::daemon
