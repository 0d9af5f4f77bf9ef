#pragma once
// The fusion.* configuration keys bound to every field of common/fusion's FusionConfig (units in the names,
// ranges, help): one table, as daemon/lio/LioConfigKeys does for the estimator, so --print-config-reference,
// --print-default-config, loading and the config hash cover the fusion. Key = "fusion." + the field's name
// ("fusion.window_s", "fusion.voxel_size_m"). The rules across fields (stationary voxel no larger than the
// voxel, max range above min range, ...) are FusionConfig::validate()'s, run by DaemonConfig::validate().
#include <cstdint>

#include "common/config/ConfigSchema.hpp"
#include "common/fusion/FusionConfig.hpp"

namespace thermolio::daemon {

// The schema binds integers as int64_t: the integer fields of FusionConfig live here while the schema is
// bound, and are copied into the FusionConfig by write().
struct FusionIntegerKeys {
  int64_t zbuffer_cell_px = 0;
  int64_t zbuffer_dilate_cells = 0;
  int64_t edge_guard_px = 0;
  int64_t max_voxels = 0;

  static FusionIntegerKeys of(const fusion::FusionConfig& c);
  void write(fusion::FusionConfig& c) const;
};

// Binds the keys to `config` (the doubles) and `ints` (the integers; write() them into a copy of `config`
// to get the whole FusionConfig).
void add_fusion_config_keys(config::ConfigSchema& schema, fusion::FusionConfig& config,
                            FusionIntegerKeys& ints);

}  // namespace thermolio::daemon
