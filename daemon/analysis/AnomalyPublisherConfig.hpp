#pragma once
// The daemon's live anomaly detection (daemon/analysis/AnomalyPublisher.hpp): the anomaly.* keys; the
// detection's own keys (common/anomaly/AnomalyConfig.hpp) stand beside them in the same section.
#include "common/anomaly/AnomalyConfig.hpp"
#include "common/config/Key.hpp"

namespace thermolio::daemon {

struct AnomalyPublisherConfig {
  bool enabled = config::key(&enabled, "enabled", true,
                             "Detect thermal anomalies on the map as it grows and publish them on "
                             "thermolio/anomaly (needs fusion.enabled)");
  double interval_s = config::key(&interval_s, "interval_s", 3.0, {0.1, 3600.0},
                                  "Examine the tiles changed since the last examination every this long, s "
                                  "(and the whole map once more at exit)");
  int thread_nice = config::key(&thread_nice, "thread_nice", 10, {0, 19},
                                "Niceness of the examination's thread: the LIO and the fusion come first");
  anomaly::AnomalyConfig detection = config::group(&detection, "");

  void validate(const std::string& where = "anomaly") const { config::validate_keys(*this, where); }
};

}  // namespace thermolio::daemon
