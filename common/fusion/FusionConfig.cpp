#include "common/fusion/FusionConfig.hpp"

namespace thermolio::fusion {

void FusionConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  using config::refuse;
  if (max_range_m <= min_range_m)
    refuse(where, "max_range_m", max_range_m, "must be larger than min_range_m");
  if (stationary_voxel_size_m > voxel_size_m) {
    refuse(where, "stationary_voxel_size_m", stationary_voxel_size_m, "must be at most voxel_size_m");
  }
  // The map keys a voxel within its tile by at most 2^16 cells per axis (2^20 at the stationary voxel size).
  if (tile_size_m / voxel_size_m > 65536 || tile_size_m / stationary_voxel_size_m > 65536 * 16) {
    refuse(where, "tile_size_m", tile_size_m, "must be at most 65536 voxels (of voxel_size_m) across");
  }
}

}  // namespace thermolio::fusion
