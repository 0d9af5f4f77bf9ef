#include "common/mapio/PcdWriter.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "common/mapio/ExportCommon.hpp"

namespace thermolio::mapio {
namespace {

struct FieldSpec {
  const char* name;
  uint8_t datatype;
  uint32_t size;
};

}  // namespace

void write_pcd(const std::string& path, std::span<const fusion::VoxelRecord> voxels,
               const ExportOptions& options) {
  const ResolvedColours colours = resolve_colours(voxels, options, path);
  const bool with_rgb = !colours.rgb.empty();

  using F = pcl::PCLPointField;
  std::vector<FieldSpec> specs = {
      {"x", F::FLOAT32, 4},
      {"y", F::FLOAT32, 4},
      {"z", F::FLOAT32, 4},
      {"temperature", F::FLOAT32, 4},
      {"temperature_std", F::FLOAT32, 4},
      {"temperature_min", F::FLOAT32, 4},
      {"temperature_max", F::FLOAT32, 4},
      {"observations", F::UINT32, 4},
      {"first_time", F::FLOAT64, 8},
      {"last_time", F::FLOAT64, 8},
      {"session", F::UINT32, 4},
      {"voxel_size", F::FLOAT32, 4},
  };
  if (with_rgb) specs.push_back({"rgb", F::FLOAT32, 4});

  pcl::PCLPointCloud2 cloud;
  uint32_t offset = 0;
  for (const auto& s : specs) {
    F field;
    field.name = s.name;
    field.offset = offset;
    field.datatype = s.datatype;
    field.count = 1;
    cloud.fields.push_back(field);
    offset += s.size;
  }
  cloud.point_step = offset;
  cloud.width = static_cast<uint32_t>(voxels.size());
  cloud.height = 1;
  cloud.is_dense = true;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.data.resize(static_cast<std::size_t>(cloud.point_step) * voxels.size());
  uint8_t* p = cloud.data.data();
  auto put = [&p](auto value) {
    std::memcpy(p, &value, sizeof value);
    p += sizeof value;
  };
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const auto& v = voxels[i];
    put(v.position_m.x());
    put(v.position_m.y());
    put(v.position_m.z());
    put(v.temperature_c);
    put(v.temperature_std_c);
    put(v.temperature_min_c);
    put(v.temperature_max_c);
    put(v.observations);
    put(seconds_from_ns(v.first_ns));
    put(seconds_from_ns(v.last_ns));
    put(v.session_index);
    put(v.voxel_size_m);
    if (with_rgb) {
      const auto& c = colours.rgb[i];
      const uint32_t packed = (uint32_t{c[0]} << 16) | (uint32_t{c[1]} << 8) | uint32_t{c[2]};
      put(packed);  // the bits of PCL's float rgb field
    }
  }

  const std::string tmp = path + ".tmp";
  pcl::PCDWriter writer;
  if (voxels.empty()) {
    // PCL refuses to write a cloud without points; its own header generator makes the valid empty file.
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << writer.generateHeaderBinary(cloud, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity())
        << "DATA binary\n";
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": cannot write " + tmp);
    }
  } else {
    int status = 0;
    try {
      status = writer.writeBinary(tmp, cloud);
    } catch (const std::exception& e) {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": PCL could not write the PCD file: " + e.what());
    }
    if (status != 0) {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": PCL could not write the PCD file (status " + std::to_string(status) +
                               ")");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename " + tmp + " into place: " + reason);
  }
}

}  // namespace thermolio::mapio
