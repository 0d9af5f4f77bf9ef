#include "common/calib/capture/CaptureConfig.hpp"

#include <cmath>
#include <stdexcept>

namespace thermolio::calib {

void CaptureConfig::validate() const {
  const auto fail = [](const char* field, const char* why) {
    throw std::invalid_argument(std::string("CaptureConfig.") + field + ": " + why);
  };
  if (!std::isfinite(start_s) || start_s < 0) fail("start_s", "must be finite and >= 0");
  if (!std::isfinite(duration_s) || duration_s <= 0) fail("duration_s", "must be finite and > 0");
  if (!std::isfinite(min_range_m) || min_range_m < 0) fail("min_range_m", "must be finite and >= 0");
  if (!std::isfinite(max_range_m) || max_range_m <= min_range_m) fail("max_range_m", "must be finite and > min_range_m");
  if (!std::isfinite(min_lidar_span_s) || min_lidar_span_s < 0) fail("min_lidar_span_s", "must be finite and >= 0");
  if (min_lidar_span_s > duration_s) fail("min_lidar_span_s", "must not exceed duration_s");
  if (min_thermal_frames < 1) fail("min_thermal_frames", "must be >= 1");
}

}  // namespace thermolio::calib
