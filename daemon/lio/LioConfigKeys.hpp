#pragma once
// The lio.* configuration keys bound to every field of the estimator's lio::LioConfig (units in the names,
// ranges, help): one table, so --print-config-reference, --print-default-config, loading and the config
// hash all cover the estimator. Key = "lio." + the field's path in LioConfig ("lio.scan.scan_period_s",
// "lio.map.voxel_size_m", "lio.max_iterations"), the names LioConfig::validate("lio") uses in its messages.
// The defaults shown are those of the preset in force (lio.preset).
#include <cstdint>

#include "common/config/ConfigSchema.hpp"
#include "common/lio/LioConfig.hpp"

namespace thermolio::daemon {

// The schema binds integers as int64_t: the int fields of LioConfig live here while the schema is bound, and
// are copied into the LioConfig by write().
struct LioIntegerKeys {
  int64_t map_max_points_per_voxel = 0;
  int64_t map_search_neighbourhood = 0;
  int64_t min_points_per_scan = 0;
  int64_t plane_neighbours = 0;
  int64_t max_iterations = 0;
  int64_t diverge_min_residuals = 0;
  int64_t diverge_max_poor_scans = 0;
  int64_t max_queued_scans = 0;

  static LioIntegerKeys of(const lio::LioConfig& c);
  void write(lio::LioConfig& c) const;
};

// Binds the keys to `config` (doubles and booleans) and `ints` (the integers; they are the values in force:
// LioIntegerKeys::write() them into a copy of `config` to get the whole LioConfig).
void add_lio_estimator_keys(config::ConfigSchema& schema, lio::LioConfig& config, LioIntegerKeys& ints);

}  // namespace thermolio::daemon
