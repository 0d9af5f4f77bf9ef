#pragma once
// Reads PLY point clouds into voxel records: the files write_ply makes, and other PLY files whose vertex
// element has x, y, z and temperature (ascii, binary_little_endian or binary_big_endian; properties in any
// order and of any PLY scalar type, CloudCompare's "scalar_" prefix accepted; unknown properties, list
// properties and other elements are skipped).
// Self-contained (no PCL), so the fuzz target builds it alone.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::mapio {

struct PlyCloud {
  std::vector<fusion::VoxelRecord> voxels;  // fields the file lacks stay at their defaults (0)
  std::vector<std::array<uint8_t, 3>> rgb;  // per voxel when the file has red, green and blue; else empty
  std::vector<std::string> comments;        // header comment lines, without "comment "
};

// Parses PLY bytes; `name` (the file name) starts every error message. Throws std::runtime_error on a bad
// header, a missing x/y/z/temperature, truncated data or a value out of range of its field
// (observations/session outside uint32, a time beyond ±292 years from 1970, a coordinate beyond float).
PlyCloud parse_ply(std::span<const uint8_t> bytes, const std::string& name);
// Reads and parses a file; a file that cannot be read throws std::runtime_error naming it.
PlyCloud read_ply_cloud(const std::string& path);
std::vector<fusion::VoxelRecord> read_ply(const std::string& path);

}  // namespace thermolio::mapio
