#pragma once
// One entry point for every export format, chosen by the file name's extension.
#include <span>
#include <string>

#include "common/fusion/VoxelRecord.hpp"
#include "common/mapio/ExportOptions.hpp"

namespace thermolio::mapio {

// .ply -> write_ply, .pcd -> write_pcd, .las -> write_las, .csv -> write_csv (extension case-insensitive).
// Any other extension throws std::invalid_argument naming the path and the allowed ones.
void write_cloud(const std::string& path, std::span<const fusion::VoxelRecord> voxels,
                 const ExportOptions& options = {});

// True when write_cloud knows the path's extension.
bool is_cloud_extension_supported(const std::string& path);

}  // namespace thermolio::mapio
