#pragma once
// The map of one rig as the recording's thermolio/map_tile messages build it: per tile the newest revision's
// voxels, of the newest map session (a tile of another session means the daemon started a new map: the
// old tiles are dropped, as the daemon itself dropped them). whole_map() concatenates the tiles.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>

#include "common/codec/ThermalCloud.hpp"

namespace thermolio::analyze::foxglove {

class MapAccumulator {
 public:
  enum class Update { Applied, Stale, NewSession };

  // `voxels` decoded from the tile (codec::decode). Stale: a revision not newer than the one held, ignored.
  // Per-voxel times are relative to each tile's stamp, meaningless once tiles are merged: they are dropped.
  Update update(const std::string& session_id, int32_t ix, int32_t iy, int32_t iz, uint64_t revision,
                codec::ThermalCloud voxels);

  // Every tile's voxels; a column only when every tile has it (so every column has one value per point).
  codec::ThermalCloud whole_map() const;
  std::size_t tile_count() const { return tiles_.size(); }
  std::size_t voxel_count() const;
  const std::string& session_id() const { return session_id_; }

 private:
  struct Tile {
    uint64_t revision = 0;
    codec::ThermalCloud voxels;
  };
  std::string session_id_;
  std::map<std::tuple<int32_t, int32_t, int32_t>, Tile> tiles_;
};

}  // namespace thermolio::analyze::foxglove
