#pragma once
// How the map-tile publisher paces thermolio/map_tile (daemon/fusion/MapTilePublisher.hpp): the map.* keys,
// declared here (common/config/Key.hpp), and the wiring the daemon sets in code.
#include <string>

#include "common/config/Key.hpp"

namespace thermolio::daemon {

struct MapTilePublisherConfig {
  double tile_rate_hz = config::key(&tile_rate_hz, "tile_rate_hz", 1.0, {0.01, 100.0},
                                    "Rounds per second on thermolio/map_tile: each sends the changed map "
                                    "tiles, longest-waiting first, within map.tile_budget_kbit_s, Hz");
  // 1 kbit = 1000 bit. With the cloud's ~1.2 Mbit/s the two stay under the 4 Mbit/s a tablet on Wi-Fi keeps
  // up with.
  double tile_budget_kbit_s =
      config::key(&tile_budget_kbit_s, "tile_budget_kbit_s", 2500.0, {10.0, 1e6},
                  "Bandwidth of thermolio/map_tile, kbit/s of encoded tiles: changed tiles beyond it wait "
                  "for the next rounds (unused budget carries over one round; a tile larger than a round "
                  "still goes, paid from the next); at exit every pending tile is sent");
  bool tile_statistics = config::key(
      &tile_statistics, "tile_statistics", false,
      "Live map tiles carry every voxel statistic (std, min, max, observations, first/last time: ~9.6 B per "
      "voxel); false: position and temperature only (~2.8 B). The saved map keeps them all");
  // Not keys.
  std::string session_id;    // MapTile.session_id: the daemon's session (UTC start + device)
  double tile_size_m = 4.0;  // fusion.tile_size_m, sent in every tile

  // The keys' checks; throws config::KeyRefused naming `where`.<key>.
  void validate(const std::string& where = "map") const { config::validate_keys(*this, where); }
};

}  // namespace thermolio::daemon
