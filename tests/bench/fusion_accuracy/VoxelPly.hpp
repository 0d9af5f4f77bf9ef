#pragma once
// Reads the thermal map PLY the daemon writes with --map-out (FUSION-CONTRACT.md section 3: binary little
// endian, vertex x y z, temperature, temperature_std, temperature_min, temperature_max, observations,
// first_time / last_time in UTC seconds, session, voxel_size, optional colour) back into VoxelRecords.
// Written here rather than taken from common/mapio so the benchmark does not depend on the writer it
// checks: properties are found by name and type from the header, in any order, and any other property or
// element is skipped. Only x y z and temperature are required; missing optional fields stay at zero.
#include <string>
#include <vector>

#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::bench {

// Throws std::runtime_error naming the file and what is wrong (not a PLY, ASCII / big-endian, a
// required property missing, a list property in the vertex element, truncated data).
std::vector<fusion::VoxelRecord> read_voxel_ply(const std::string& path);

}  // namespace thermolio::bench
