#pragma once
// A map tile's voxels <-> the Draco bytes of thermolio/map_tile (idl/thermolio.idl MapTile.draco): the
// thermal-cloud codec (common/codec) with the voxel-statistics attributes. Per voxel on the wire: position
// (1 mm, 0.5 mm when the tile holds stationary-fine voxels), temperature, its standard deviation, min and max
// (0.01 degC), observation count (exact), first/last time relative to the tile stamp (10 ms), voxel size.
// Not sent: weight_sum and session_index (decoded as 0; the session travels in MapTile.session_id).
// The kd-tree method reorders the voxels.
#include <cstdint>
#include <span>
#include <vector>

#include "common/codec/DecodeOptions.hpp"
#include "common/codec/EncodeReport.hpp"
#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::fusion {

struct TileCodecConfig {
  double position_precision_m = 0.001;        // per axis; a 2 cm voxel's mean to a twentieth of it
  double fine_position_precision_m = 0.0005;  // used when any voxel is smaller than 1 cm
  double temperature_precision_c = 0.01;      // mean, std, min, max
  double time_precision_s = 0.01;             // first/last relative to the tile stamp
  int draco_speed = 5;
  // Lighter tiles for a thin link: without std/min/max/observations, and without first/last time (each
  // decodes with the defaults below). A 2 cm wall measured by bench_thermal_map: all 9.6 B/voxel, without
  // times ~6.2, without both 2.8 (position + temperature + voxel size).
  bool include_statistics = true;
  bool include_times = true;
};

// Throws codec::CodecError when a voxel holds a non-finite value (the codec refuses it). `report`, when
// given, receives the codec's report (bits, bounds, bytes).
std::vector<uint8_t> encode_tile(std::span<const VoxelRecord> voxels, int64_t tile_stamp_ns,
                                 const TileCodecConfig& config = {}, codec::EncodeReport* report = nullptr);

// Throws codec::CodecError for bytes that are not a tile: anything codec::decode refuses, no temperature,
// a count that is not a whole number in 0..2^32-1, a time offset that leaves int64 nanoseconds, a voxel size
// not > 0. Tiles without some statistics (older writers) decode with std 0, min = max = temperature,
// observations 0, first = last = the tile stamp, voxel size 0.
std::vector<VoxelRecord> decode_tile(std::span<const uint8_t> bytes, int64_t tile_stamp_ns,
                                     const codec::DecodeOptions& options = {});

}  // namespace thermolio::fusion
