#include "common/lio/LioConfig.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace thermolio::lio {
namespace {

struct Checker {
  const std::string& where;
  void positive(const char* key, double v) const {
    if (!(std::isfinite(v) && v > 0)) fail(key, v, "> 0");
  }
  void non_negative(const char* key, double v) const {
    if (!(std::isfinite(v) && v >= 0)) fail(key, v, ">= 0");
  }
  void range(const char* key, double v, double lo, double hi) const {
    if (!(std::isfinite(v) && v >= lo && v <= hi)) {
      std::ostringstream a;
      a << lo << " .. " << hi;
      fail(key, v, a.str());
    }
  }
  [[noreturn]] void fail(const char* key, double v, const std::string& allowed) const {
    std::ostringstream s;
    s << where << "." << key << ": value " << v << " is out of range; allowed " << allowed;
    throw std::invalid_argument(s.str());
  }
};

}  // namespace

void LioConfig::validate(const std::string& where) const {
  scan.validate(where + ".scan");
  map.validate(where + ".map");
  const Checker c{where};
  c.non_negative("downsample_leaf_m", downsample_leaf_m);
  c.non_negative("map_insert_leaf_m", map_insert_leaf_m);
  c.range("min_points_per_scan", min_points_per_scan, 3, 1e6);
  c.positive("gyro_noise_density_rad_s_sqrt_hz", gyro_noise_density_rad_s_sqrt_hz);
  c.positive("acc_noise_density_m_s2_sqrt_hz", acc_noise_density_m_s2_sqrt_hz);
  c.positive("gyro_bias_walk_rad_s2_sqrt_hz", gyro_bias_walk_rad_s2_sqrt_hz);
  c.positive("acc_bias_walk_m_s3_sqrt_hz", acc_bias_walk_m_s3_sqrt_hz);
  c.positive("imu_max_gap_s", imu_max_gap_s);
  c.range("init_duration_s", init_duration_s, 0.05, 60);
  c.positive("init_max_gyro_std_rad_s", init_max_gyro_std_rad_s);
  c.positive("init_max_acc_std_m_s2", init_max_acc_std_m_s2);
  c.positive("init_max_gyro_change_rad_s", init_max_gyro_change_rad_s);
  c.positive("init_max_acc_change_m_s2", init_max_acc_change_m_s2);
  c.range("init_gravity_min_m_s2", init_gravity_min_m_s2, 1, 20);
  c.range("init_gravity_max_m_s2", init_gravity_max_m_s2, init_gravity_min_m_s2, 20);
  c.positive("init_rotation_sigma_rad", init_rotation_sigma_rad);
  c.positive("init_velocity_sigma_m_s", init_velocity_sigma_m_s);
  c.positive("init_gyro_bias_sigma_rad_s", init_gyro_bias_sigma_rad_s);
  c.positive("init_acc_bias_sigma_m_s2", init_acc_bias_sigma_m_s2);
  c.positive("init_gravity_sigma_m_s2", init_gravity_sigma_m_s2);
  c.positive("extrinsic_rotation_sigma_rad", extrinsic_rotation_sigma_rad);
  c.positive("extrinsic_translation_sigma_m", extrinsic_translation_sigma_m);
  c.range("plane_neighbours", plane_neighbours, 3, double(VoxelMap::kMaxNeighbours));
  c.positive("plane_max_neighbour_distance_m", plane_max_neighbour_distance_m);
  c.positive("plane_fit_max_distance_m", plane_fit_max_distance_m);
  c.range("plane_min_score", plane_min_score, 0, 1);
  c.positive("point_to_plane_sigma_m", point_to_plane_sigma_m);
  c.range("max_iterations", max_iterations, 1, 50);
  c.positive("convergence_rotation_rad", convergence_rotation_rad);
  c.positive("convergence_translation_m", convergence_translation_m);
  c.positive("reassociate_rotation_rad", reassociate_rotation_rad);
  c.positive("reassociate_translation_m", reassociate_translation_m);
  c.range("degenerate_min_eigenvalue", degenerate_min_eigenvalue, 0, 1);
  c.positive("diverge_max_speed_m_s", diverge_max_speed_m_s);
  c.positive("diverge_max_gyro_bias_rad_s", diverge_max_gyro_bias_rad_s);
  c.positive("diverge_max_acc_bias_m_s2", diverge_max_acc_bias_m_s2);
  c.range("diverge_min_residuals", diverge_min_residuals, 0, 1e6);
  c.range("diverge_max_poor_scans", diverge_max_poor_scans, 1, 1e6);
  c.range("stationary_window_s", stationary_window_s, 0.05, 10);
  c.positive("stationary_max_gyro_std_rad_s", stationary_max_gyro_std_rad_s);
  c.positive("stationary_max_acc_std_m_s2", stationary_max_acc_std_m_s2);
  c.positive("stationary_max_speed_m_s", stationary_max_speed_m_s);
  c.positive("stationary_max_rate_rad_s", stationary_max_rate_rad_s);
  c.range("stationary_exit_factor", stationary_exit_factor, 1, 100);
  c.range("max_queued_scans", max_queued_scans, 1, 10000);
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
