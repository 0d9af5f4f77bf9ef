#pragma once
// calibration.online.*: the daemon's online refinement of T_cam_lidar (daemon/calib/OnlineRefinementStage),
// with the refinement's own keys (common/calib/online/OnlineRefinementConfig.hpp) in the same section.
#include <cstddef>
#include <string>

#include "common/calib/online/OnlineRefinementConfig.hpp"
#include "common/config/Key.hpp"

namespace thermolio::daemon {

enum class OnlineRefinementMode { kPropose, kApply };

struct OnlineRefinementStageConfig {
  bool enabled = config::key(&enabled, "enabled", false,
                             "Refine T_cam_lidar online: thermal edges of the running frames against the "
                             "LiDAR edges of the LIO's cloud (needs fusion.enabled and a camera)");
  OnlineRefinementMode mode = config::key(
      &mode, "mode", OnlineRefinementMode::kPropose,
      {{OnlineRefinementMode::kPropose, "propose"}, {OnlineRefinementMode::kApply, "apply"}},
      "What a refined rig does: propose (it waits in calib-show until calib-accept-online puts it "
      "in force) or apply (in force at once, as a new revision calib-rollback undoes)");
  int thread_nice = config::key(&thread_nice, "thread_nice", 10, {0, 19},
                                "Niceness of the refinement's thread: the LIO and the fusion come first");
  std::size_t scan_queue_capacity =
      config::key(&scan_queue_capacity, "scan_queue_capacity", std::size_t{64}, {1, 100000},
                  "Tracked scans queued for the refinement at most (the oldest is dropped beyond; a replay "
                  "waits while it is half full)");
  calib::OnlineRefinementConfig refinement = config::group(&refinement, "");

  void validate(const std::string& where = "calibration.online") const {
    config::validate_keys(*this, where);
    refinement.validate(where);
  }
};

}  // namespace thermolio::daemon
