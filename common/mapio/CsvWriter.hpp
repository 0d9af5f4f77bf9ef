#pragma once
// CSV of thermal voxels for spreadsheets and scripts: one header line naming each column with its unit,
// then one voxel per line.
#include <span>
#include <string>

#include "common/fusion/VoxelRecord.hpp"
#include "common/mapio/ExportOptions.hpp"

namespace thermolio::mapio {

// Columns: x_m,y_m,z_m,temperature_c,temperature_std_c,temperature_min_c,temperature_max_c,observations,
// first_time_s,last_time_s,session,voxel_size_m[,red,green,blue]. Floats in the shortest text that reads
// back to the same float; times exact to the nanosecond (s since 1970-01-01 UTC); colours 0..255 with
// options.colormap. Written atomically; errors throw std::runtime_error naming the path.
void write_csv(const std::string& path, std::span<const fusion::VoxelRecord> voxels,
               const ExportOptions& options = {});

}  // namespace thermolio::mapio
