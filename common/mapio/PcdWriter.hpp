#pragma once
// Binary PCD (PCL's own format) of thermal voxels, written by PCL (pcl::PCDWriter) from a PCLPointCloud2
// with one field per voxel attribute. PCL stays inside PcdWriter.cpp.
#include <span>
#include <string>

#include "common/fusion/VoxelRecord.hpp"
#include "common/mapio/ExportOptions.hpp"

namespace thermolio::mapio {

// Fields (name type size): x y z F4 (m, LIO world), temperature temperature_std temperature_min
// temperature_max F4 (°C), observations U4, first_time last_time F8 (s since 1970-01-01 UTC), session U4,
// voxel_size F4 (m), and with options.colormap: rgb F4 packed 0x00RRGGBB (PCL's PointXYZRGB convention). PCD
// has no header comments, so the colour range is not recorded in the file. Unorganised (height 1), viewpoint
// identity. Written atomically; errors throw std::runtime_error naming the path.
void write_pcd(const std::string& path, std::span<const fusion::VoxelRecord> voxels,
               const ExportOptions& options = {});

}  // namespace thermolio::mapio
