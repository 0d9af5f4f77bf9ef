#include "common/calib/lidar_edges/LidarEdgeConfig.hpp"

namespace thermolio::calib {

void LidarEdgeConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  if (normal_radius_m < voxel_size_m) {
    config::refuse(where, "normal_radius_m", normal_radius_m, "must be at least voxel_size_m");
  }
}

}  // namespace thermolio::calib
