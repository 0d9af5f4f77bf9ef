#include "common/timesync/ClockSyncConfig.hpp"

namespace thermolio::timesync {

void validate(const ClockSyncConfig& config, const std::string& where) {
  config::validate_keys(config, where);
  using config::refuse;
  if (config.bucket_s > config.window_s)
    refuse(where, "bucket_s", config.bucket_s, "must be at most window_s");
  if (config.window_s / config.bucket_s > 100000) {
    refuse(where, "bucket_s", config.bucket_s,
           "must be at least window_s / 100000 (at most 100000 sub-windows)");
  }
  // A delayed outlier must be told apart from a jump: the outlier bound stays below the jump threshold.
  if (config.outlier_delay_s >= config.jump_threshold_s) {
    refuse(where, "outlier_delay_s", config.outlier_delay_s,
           "must be less than jump_threshold_s (" + config::format_plain(config.jump_threshold_s) + ")");
  }
}

}  // namespace thermolio::timesync
