#pragma once
// What every cloud writer (PLY, PCD, LAS, CSV) takes besides the voxels.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/mapio/Colormap.hpp"

namespace thermolio::mapio {

struct ExportOptions {
  // With a colormap, each point also gets red/green/blue from its temperature (per-format rules in the
  // writers); without one the file carries temperatures only.
  std::optional<Colormap> colormap = std::nullopt;
  // The temperatures the colormap spans; unset: robust_range(voxels) (1st..99th percentile).
  // min_c > max_c, or a non-finite bound, is rejected with std::invalid_argument.
  std::optional<TemperatureRange> range = std::nullopt;
  // Per-voxel values a format without our fields cannot carry, as further `uint` vertex properties (e.g. the
  // view count of a merged model, which CloudCompare shows as a scalar field). PLY only: the other writers
  // ignore them. Each must hold one value per voxel (std::invalid_argument otherwise).
  struct UintProperty {
    std::string name;
    std::span<const uint32_t> values;
  };
  std::vector<UintProperty> extra_properties = {};
};

}  // namespace thermolio::mapio
