#pragma once
// What the LIO stage runs with (daemon/lio/LioStage.hpp): its queue and statistics keys and, as a group,
// the pipeline's (the daemon's lio.* estimator keys and lio.reset_after_gap_s), declared here and there
// (common/config/Key.hpp); the rig's T_imu_lidar in the pipeline is set in code.
#include <cstddef>
#include <string>

#include "common/config/Key.hpp"
#include "common/livox/scan/LivoxLioPipelineConfig.hpp"

namespace thermolio::daemon {

struct LioStageConfig {
  // 20 000 = ~7 s of an Avia (2500 packets/s) and its 200 Hz IMU, so a scan that takes 10x its budget once
  // loses nothing.
  std::size_t queue_capacity = config::key(
      &queue_capacity, "queue_capacity", std::size_t{20000}, {std::size_t{16}, std::size_t{10'000'000}},
      "Items (LiDAR packets + IMU samples) the queue in front of the estimator holds; when full the oldest "
      "is dropped (counted in Health as queue 'lio'); a replay waits once it is half full");
  std::string stats_file =
      config::key(&stats_file, "stats_file", "",
                  "Write one CSV line per scan here (stamp_ns, processing_ms, iterations, residuals, status, "
                  "stationary, map_points, rss_bytes); empty: none (--lio-stats-out)");
  // The algorithm: estimator, scan assembly, re-initialisation.
  livox::LivoxLioPipelineConfig pipeline = config::group(&pipeline, "");
  // Not a key: the shared latest state (what the pose publisher reads) is refreshed at most this often,
  // wall time.
  double snapshot_period_s = 0.005;

  // The keys' checks and the pipeline's rules; throws std::invalid_argument (config::KeyRefused for a key)
  // naming `where`.<key>.
  void validate(const std::string& where = "lio") const;
};

}  // namespace thermolio::daemon
