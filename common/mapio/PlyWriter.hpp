#pragma once
// Binary little-endian PLY of thermal voxels: one vertex per voxel with every per-voxel field as a scalar
// property (CloudCompare, MeshLab and PCL read them as scalar fields).
#include <iosfwd>
#include <span>
#include <string>

#include "common/fusion/VoxelRecord.hpp"
#include "common/mapio/ExportOptions.hpp"

namespace thermolio::mapio {

// Vertex properties, in this order:
//   x y z float (m, LIO world frame)  temperature temperature_std temperature_min temperature_max float (°C)
//   observations uint  first_time last_time double (s since 1970-01-01 UTC)  session uint
//   voxel_size float (m)  [options.extra_properties uint, in their order]  [red green blue uchar, when
//   options.colormap is set]
// Comments carry the units, the data's temperature extent ("temperature_range_c MIN MAX") and, with colours,
// "colormap NAME range_c LO HI". Written atomically (PATH.tmp then rename); errors throw std::runtime_error
// naming the path, a bad options.range std::invalid_argument.
void write_ply(const std::string& path, std::span<const fusion::VoxelRecord> voxels,
               const ExportOptions& options = {});

// The same bytes to a stream (a download served from memory); `name` stands for the output in error messages.
void write_ply(std::ostream& out, std::span<const fusion::VoxelRecord> voxels, const ExportOptions& options,
               const std::string& name);

}  // namespace thermolio::mapio
