#include "clients/analyze/merge/MergedMap.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace thermolio::analyze::merge {

namespace {

constexpr uint64_t kFineBit = uint64_t{1} << 63;  // ThermalVoxelMap::StoredVoxel::key's level bit

uint64_t cell_index(double offset_m, double voxel_m, uint64_t cells) {
  const double c = std::floor(offset_m / voxel_m);
  if (c <= 0.0) return 0;
  return std::min(static_cast<uint64_t>(c), cells - 1);
}

}  // namespace

MergedMap build_merged_map(std::span<const fusion::VoxelRecord> voxels, const fusion::FusionConfig& config,
                           std::vector<std::string> session_ids) {
  MergedMap out{fusion::ThermalVoxelMap(config), 0};
  const std::size_t sessions = session_ids.size();
  out.map.restore_sessions(std::move(session_ids), 0);
  const double tile_m = config.tile_size_m;
  // Per tile, per key, the voxel (std::map: tiles in sorted order, as the map keeps them).
  std::map<fusion::TileKey, std::unordered_map<uint64_t, fusion::ThermalVoxelMap::StoredVoxel>> tiles;
  for (const fusion::VoxelRecord& v : voxels) {
    if (v.session_index >= sessions)
      throw std::invalid_argument("merged voxel of session " + std::to_string(v.session_index) + " of " +
                                  std::to_string(sessions));
    const fusion::TileKey tk = out.map.tile_of(v.position_m);
    const Eigen::Vector3d origin(tk.ix * tile_m, tk.iy * tile_m, tk.iz * tile_m);
    const Eigen::Vector3d offset = v.position_m.cast<double>() - origin;
    const bool fine = v.voxel_size_m < config.voxel_size_m * (1 - 1e-4);
    const double voxel_m = fine ? config.stationary_voxel_size_m : config.voxel_size_m;
    const uint64_t n = out.map.cells_per_axis(fine);
    fusion::ThermalVoxelMap::StoredVoxel s;
    s.key = (fine ? kFineBit : 0) |
            ((cell_index(offset.x(), voxel_m, n) * n + cell_index(offset.y(), voxel_m, n)) * n +
             cell_index(offset.z(), voxel_m, n));
    s.offset_m = offset.cast<float>();
    s.weight_sum = v.weight_sum;
    s.mean_c = v.temperature_c;
    s.m2 =
        v.temperature_std_c * v.temperature_std_c * v.weight_sum;  // record_of: std = sqrt(m2 / weight_sum)
    s.min_c = v.temperature_min_c;
    s.max_c = v.temperature_max_c;
    s.observations = v.observations;
    s.session_index = v.session_index;
    s.first_ns = v.first_ns;
    s.last_ns = v.last_ns;
    auto [it, created] = tiles[tk].try_emplace(s.key, s);
    if (!created) {
      ++out.duplicates;
      if (s.weight_sum > it->second.weight_sum) it->second = s;
    }
  }
  std::vector<fusion::ThermalVoxelMap::StoredVoxel> stored;
  for (const auto& [key, cells] : tiles) {
    stored.clear();
    fusion::ThermalVoxelMap::StoredTile tile;
    tile.key = key;
    tile.stamp_ns = 0;
    for (const auto& [k, s] : cells) {
      stored.push_back(s);
      tile.stamp_ns = std::max(tile.stamp_ns, s.last_ns);
    }
    std::sort(stored.begin(), stored.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
    out.map.restore_tile(tile, stored);
  }
  return out;
}

}  // namespace thermolio::analyze::merge
