#include "clients/analyze/foxglove/PointCloudPacking.hpp"

#include <bit>
#include <cstring>
#include <vector>

#include "common/codec/CloudAttributes.hpp"

namespace thermolio::analyze::foxglove {

// Foxglove reads packed fields little-endian; we copy floats as they lie in memory.
static_assert(std::endian::native == std::endian::little, "pack_point_cloud copies host floats");

PointCloud pack_point_cloud(const codec::ThermalCloud& cloud, int64_t stamp_ns, const std::string& frame_id,
                            bool all_attributes) {
  PointCloud out;
  out.stamp_ns = stamp_ns;
  out.frame_id = frame_id;
  std::vector<const std::vector<float>*> columns;
  uint32_t offset = 0;
  for (const char* axis : {"x", "y", "z"}) {
    out.fields.push_back({axis, offset, NumericType::Float32});
    offset += sizeof(float);
  }
  for (const codec::CloudAttributeSpec& spec : codec::kCloudAttributes) {
    if (spec.column == nullptr) continue;  // position, packed above
    const std::vector<float>& column = cloud.*spec.column;
    if (column.empty()) continue;
    const bool wanted = all_attributes || spec.attribute == codec::CloudAttribute::kTemperature ||
                        spec.attribute == codec::CloudAttribute::kIntensity;
    if (!wanted) continue;
    out.fields.push_back({std::string(spec.name), offset, NumericType::Float32});
    offset += sizeof(float);
    columns.push_back(&column);
  }
  out.point_stride = offset;
  const std::size_t n = cloud.size();
  out.data.resize(n * offset);
  uint8_t* p = out.data.data();
  for (std::size_t i = 0; i < n; ++i) {
    std::memcpy(p, cloud.position_m[i].data(), 3 * sizeof(float));
    p += 3 * sizeof(float);
    for (const std::vector<float>* column : columns) {
      std::memcpy(p, &(*column)[i], sizeof(float));
      p += sizeof(float);
    }
  }
  return out;
}

}  // namespace thermolio::analyze::foxglove
