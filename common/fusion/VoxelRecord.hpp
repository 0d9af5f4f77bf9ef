#pragma once
// One voxel of the thermal map as it leaves the map: exported to files, sent in map tiles, rendered.
#include <Eigen/Core>
#include <compare>
#include <cstdint>

namespace thermolio::fusion {

struct VoxelRecord {
  Eigen::Vector3f position_m = Eigen::Vector3f::Zero();  // mean position of the observations, world frame
  float temperature_c = 0;       // weighted mean surface temperature
  float temperature_std_c = 0;   // weighted standard deviation of the observations (0 with one)
  float temperature_min_c = 0;
  float temperature_max_c = 0;
  float weight_sum = 0;          // sum of the observations' quality weights
  uint32_t observations = 0;
  int64_t first_ns = 0;          // first and last observation, host clock (UTC ns)
  int64_t last_ns = 0;
  uint32_t session_index = 0;    // into the map's session table
  float voxel_size_m = 0;        // the voxel's edge: the map's voxel size, or the finer stationary one
};

// Index of a map tile: floor(position / tile_size_m) per axis.
struct TileKey {
  int32_t ix = 0, iy = 0, iz = 0;
  auto operator<=>(const TileKey&) const = default;
};

}  // namespace thermolio::fusion
