#include "common/lio/LioConfig.hpp"

#include <stdexcept>

namespace thermolio::lio {
void LioConfig::validate(const std::string& where) const {
  // The keys of scan and map are LioConfig's too (groups): validate_keys covers them; their own rules
  // across keys follow.
  config::validate_keys(*this, where);
  scan.validate(where + ".scan");
  map.validate(where + ".map");
  if (init_gravity_max_m_s2 < init_gravity_min_m_s2) {
    config::refuse(where, "init_gravity_max_m_s2", init_gravity_max_m_s2,
                   "must be at least init_gravity_min_m_s2");
  }
  // Scans beyond lio.max_queued_scans are dropped while the motion model is undecided.
  if (motion_model == MotionModel::kAuto && no_imu_after_s >= max_queued_scans * scan.scan_period_s) {
    config::refuse(where, "no_imu_after_s", no_imu_after_s,
                   "must be below max_queued_scans * scan.scan_period_s (" +
                       std::to_string(max_queued_scans * scan.scan_period_s) + " s): the scans waiting would be dropped");
  }
}

LioConfig lio_defaults_for(std::string_view lidar_model) {
  LioConfig c;
  if (lidar_model == "avia" || lidar_model == "horizon") return c;
  if (lidar_model == "mid70") {
    // 100 000 pts/s in a 70.4 deg circle: under half the Avia's points per scan, so a finer filter keeps
    // about as many residuals (FAST-LIO's mid70 file uses 0.5 m too, but for a 3x denser map).
    c.downsample_leaf_m = 0.4;
    return c;
  }
  throw std::invalid_argument("lio_defaults_for: unknown LiDAR model '" + std::string(lidar_model) +
                              "'; known: avia, horizon, mid70");
}

}  // namespace thermolio::lio
