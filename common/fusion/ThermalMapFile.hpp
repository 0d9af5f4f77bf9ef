#pragma once
// The thermal voxel map on disk (`save` writes map.tlmap; thermolio-analyze reads it back). Our own binary
// format because no point-cloud format keeps what a map needs to continue: the West accumulators (not just
// the standard deviation), the tile revisions, the session table.
//
// Layout, little-endian:
//   header, 16 bytes:  char[5] "TLMAP", u8 0, u16 format version (kMapFileVersion), u32 section count (4),
//                      u32 CRC-32 (zlib) of bytes 0..11
//   4 sections in this order, each: u32 tag, u64 payload length, payload, u32 CRC-32 of tag + length +
//   payload
//     "CONF" f64 voxel_size_m, f64 stationary_voxel_size_m, f64 tile_size_m, u64 max_voxels,
//            u64 refused, u64 invalid
//     "SESS" u32 count, u32 current session, count x (u32 byte length, UTF-8 bytes)
//     "TILE" u32 count, count x (i32 ix, i32 iy, i32 iz, u64 revision, i64 stamp_ns, u32 voxel count),
//            sorted by key
//     "VOXL" the voxels of each tile in TILE order, 64 bytes each: u64 key, f32 x3 offset from the tile
//            origin, f32 weight sum, f32 mean, f32 West's S, f32 min, f32 max, u32 observations,
//            u32 session index, i64 first_ns, i64 last_ns
// A loaded map equals the saved one voxel for voxel, bit for bit; every tile is marked changed (a viewer
// has to receive it) and its revision continues from the saved one.
#include <cstdint>
#include <span>
#include <string>

#include "common/fusion/ThermalVoxelMap.hpp"

namespace thermolio::fusion {

inline constexpr uint16_t kMapFileVersion = 1;

// Writes path + ".tmp-<pid>", flushes it to disk, then renames it over `path`: a crash leaves either the old
// file or the new one. Throws std::runtime_error naming the path when any step fails.
void save_map(const ThermalVoxelMap& map, const std::string& path);

// Throws std::runtime_error "<path>: offset <n>: <what is wrong>" for a corrupt, truncated or foreign
// file (checked: magic, version, every CRC, every length against the file, every value the map could not
// have written); never reads past the bytes or allocates more than the file justifies.
ThermalVoxelMap load_map(const std::string& path);
// The same from bytes in memory; source_name stands for the path in messages (fuzzing, tests).
ThermalVoxelMap load_map_from_bytes(std::span<const uint8_t> bytes, const std::string& source_name);

}  // namespace thermolio::fusion
