#include "common/calib/capture/CaptureConfig.hpp"

namespace thermolio::calib {

void CaptureConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  using config::refuse;
  if (max_range_m <= min_range_m)
    refuse(where, "max_range_m", max_range_m, "must be larger than min_range_m");
  if (min_lidar_span_s > duration_s)
    refuse(where, "min_lidar_span_s", min_lidar_span_s, "must not exceed duration_s");
}

}  // namespace thermolio::calib
