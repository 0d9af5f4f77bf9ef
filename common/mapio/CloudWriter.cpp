#include "common/mapio/CloudWriter.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "common/mapio/CsvWriter.hpp"
#include "common/mapio/LasWriter.hpp"
#include "common/mapio/PcdWriter.hpp"
#include "common/mapio/PlyWriter.hpp"

namespace thermolio::mapio {
namespace {

std::string lower_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

bool is_cloud_extension_supported(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".ply" || ext == ".pcd" || ext == ".las" || ext == ".csv";
}

void write_cloud(const std::string& path, std::span<const fusion::VoxelRecord> voxels,
                 const ExportOptions& options) {
  const std::string ext = lower_extension(path);
  if (ext == ".ply") return write_ply(path, voxels, options);
  if (ext == ".pcd") return write_pcd(path, voxels, options);
  if (ext == ".las") return write_las(path, voxels, options);
  if (ext == ".csv") return write_csv(path, voxels, options);
  throw std::invalid_argument(path + ": unknown point-cloud file extension '" + ext +
                              "'; allowed: .ply, .pcd, .las, .csv");
}

}  // namespace thermolio::mapio
