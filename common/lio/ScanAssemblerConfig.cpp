#include "common/lio/ScanAssemblerConfig.hpp"

namespace thermolio::lio {

void ScanAssemblerConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  using config::refuse;
  if (max_range_m <= min_range_m) refuse(where, "max_range_m", max_range_m, "must be larger than min_range_m");
  if (backward_jump_reset_s < scan_period_s) {
    refuse(where, "backward_jump_reset_s", backward_jump_reset_s, "must be at least scan_period_s");
  }
}

}  // namespace thermolio::lio
