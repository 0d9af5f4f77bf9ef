#pragma once
// What every cloud writer (PLY, PCD, LAS, CSV) takes besides the voxels.
#include <optional>

#include "common/mapio/Colormap.hpp"

namespace thermolio::mapio {

struct ExportOptions {
  // With a colormap, each point also gets red/green/blue from its temperature (per-format rules in the
  // writers); without one the file carries temperatures only.
  std::optional<Colormap> colormap = std::nullopt;
  // The temperatures the colormap spans; unset: robust_range(voxels) (1st..99th percentile).
  // min_c > max_c, or a non-finite bound, is rejected with std::invalid_argument.
  std::optional<TemperatureRange> range = std::nullopt;
};

}  // namespace thermolio::mapio
