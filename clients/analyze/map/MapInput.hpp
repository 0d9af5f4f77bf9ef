#pragma once
// Where `export` and `render` get the thermal map from: a saved map (map.tlmap, fusion::load_map), a PLY
// cloud (mapio::read_ply: ours or another tool's with x y z temperature), or a recording's
// thermolio/map_tile messages (the newest revision of every tile, Draco-decoded).
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze {

// The input is missing, unreadable, malformed or holds no map: exit code 2.
class MapInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MapSource {
  std::string map_path;        // --map MAP.tlmap
  std::string recording_path;  // --recording FILE.mcap
  std::string cloud_path;      // --cloud FILE.ply
  std::string device_id;       // --device: which rig's tiles when a recording holds several
};

struct LoadedMap {
  std::vector<fusion::VoxelRecord> voxels;
  std::string path;                   // the input file
  std::string kind;                   // "map", "recording", "cloud"
  std::size_t tiles = 0;              // map and recording: tiles the voxels came from
  std::string device_id, session_id;  // recording: whose tiles
  std::vector<std::string> notes;     // what the reader skipped or noticed (old sessions, a cut file)
};

// Exactly one of the paths must be set. `progress` (may be empty) receives a line now and then while a
// long recording is read. Throws MapInputError naming the file and what is wrong, e.g.
// "run.mcap: no thermolio/map_tile messages (topics: thermolio/raw/lidar, ...); ...".
LoadedMap load_map_input(const MapSource& source,
                         const std::function<void(const std::string&)>& progress = {});

}  // namespace thermolio::analyze
