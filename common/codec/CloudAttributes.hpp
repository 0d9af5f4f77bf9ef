#pragma once
// The attributes a thermal cloud can carry and how each is identified on the wire: a bit in our container
// header says it is present, and a Draco attribute unique id (written into Draco's own stream) says which
// Draco attribute holds it, so the decoder never has to guess from attribute order or Draco's generic types.
// Ids and bits are part of the format: never renumber them, only add. The voxel-statistics attributes
// (ids 5..11) came with the thermal voxel map's tiles (issue 5); streams without them decode as before.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "common/codec/EncodeOptions.hpp"
#include "common/codec/EncodeReport.hpp"
#include "common/codec/ThermalCloud.hpp"

namespace thermolio::codec {

// Order = index into kCloudAttributes; append only.
enum class CloudAttribute : std::uint8_t {
  kPosition,
  kTemperature,
  kIntensity,
  kTime,
  kTemperatureStd,
  kTemperatureMin,
  kTemperatureMax,
  kObservations,
  kFirstTime,
  kLastTime,
  kVoxelSize,
};

struct CloudAttributeSpec {
  CloudAttribute attribute;
  std::string_view name;                     // as in ThermalCloud, for error messages
  int components;                            // float32 values per point
  bool is_position;                          // Draco POSITION; every other attribute is GENERIC
  std::uint32_t draco_unique_id;             // < 128, so Draco writes it as a single varint byte
  std::uint16_t header_flag;                 // 0 for position, which is always present
  std::vector<float> ThermalCloud::*column;  // optional attributes; nullptr for position
  double EncodeOptions::*precision;          // the option that sets its quantisation
  std::string_view precision_option;         // that option's name, for error messages
  AttributeReport EncodeReport::*report;     // where encode() reports it
};

inline constexpr std::array<CloudAttributeSpec, 11> kCloudAttributes{{
    {CloudAttribute::kPosition, "position_m", 3, true, 1, 0, nullptr, &EncodeOptions::position_precision_m,
     "position_precision_m", &EncodeReport::position_m},
    {CloudAttribute::kTemperature, "temperature_c", 1, false, 2, 1u << 0, &ThermalCloud::temperature_c,
     &EncodeOptions::temperature_precision_c, "temperature_precision_c", &EncodeReport::temperature_c},
    {CloudAttribute::kIntensity, "intensity", 1, false, 3, 1u << 1, &ThermalCloud::intensity,
     &EncodeOptions::intensity_precision, "intensity_precision", &EncodeReport::intensity},
    {CloudAttribute::kTime, "time_s", 1, false, 4, 1u << 2, &ThermalCloud::time_s,
     &EncodeOptions::time_precision_s, "time_precision_s", &EncodeReport::time_s},
    {CloudAttribute::kTemperatureStd, "temperature_std_c", 1, false, 5, 1u << 3,
     &ThermalCloud::temperature_std_c, &EncodeOptions::temperature_statistics_precision_c,
     "temperature_statistics_precision_c", &EncodeReport::temperature_std_c},
    {CloudAttribute::kTemperatureMin, "temperature_min_c", 1, false, 6, 1u << 4,
     &ThermalCloud::temperature_min_c, &EncodeOptions::temperature_statistics_precision_c,
     "temperature_statistics_precision_c", &EncodeReport::temperature_min_c},
    {CloudAttribute::kTemperatureMax, "temperature_max_c", 1, false, 7, 1u << 5,
     &ThermalCloud::temperature_max_c, &EncodeOptions::temperature_statistics_precision_c,
     "temperature_statistics_precision_c", &EncodeReport::temperature_max_c},
    {CloudAttribute::kObservations, "observations", 1, false, 8, 1u << 6, &ThermalCloud::observations,
     &EncodeOptions::observations_precision, "observations_precision", &EncodeReport::observations},
    {CloudAttribute::kFirstTime, "first_time_s", 1, false, 9, 1u << 7, &ThermalCloud::first_time_s,
     &EncodeOptions::voxel_time_precision_s, "voxel_time_precision_s", &EncodeReport::first_time_s},
    // Bit 8 is the container's kd-tree flag (CloudContainer.hpp), so the attribute bits continue at 9.
    {CloudAttribute::kLastTime, "last_time_s", 1, false, 10, 1u << 9, &ThermalCloud::last_time_s,
     &EncodeOptions::voxel_time_precision_s, "voxel_time_precision_s", &EncodeReport::last_time_s},
    {CloudAttribute::kVoxelSize, "voxel_size_m", 1, false, 11, 1u << 10, &ThermalCloud::voxel_size_m,
     &EncodeOptions::voxel_size_precision_m, "voxel_size_precision_m", &EncodeReport::voxel_size_m},
}};

// Header flags of the optional attributes; the remaining bits of the flag word must be zero.
inline constexpr std::uint16_t kAttributeFlagMask = [] {
  std::uint16_t mask = 0;
  for (const CloudAttributeSpec& spec : kCloudAttributes) mask |= spec.header_flag;
  return mask;
}();
// The attributes of a thermal voxel (a map tile: fusion/TileCodec.hpp) beyond position and temperature.
inline constexpr std::uint16_t kVoxelStatisticsFlags =
    (1u << 3) | (1u << 4) | (1u << 5) | (1u << 6) | (1u << 7) | (1u << 9) | (1u << 10);

inline const CloudAttributeSpec& spec_of(CloudAttribute attribute) {
  return kCloudAttributes[static_cast<std::size_t>(attribute)];
}

// Header flags for the attributes `cloud` carries (non-empty columns).
inline std::uint16_t attribute_flags_of(const ThermalCloud& cloud) {
  std::uint16_t flags = 0;
  for (const CloudAttributeSpec& spec : kCloudAttributes) {
    if (spec.column != nullptr && !(cloud.*spec.column).empty()) flags |= spec.header_flag;
  }
  return flags;
}

inline bool is_present(const CloudAttributeSpec& spec, std::uint16_t attribute_flags) {
  return spec.is_position || (attribute_flags & spec.header_flag) != 0;
}

}  // namespace thermolio::codec
