#include "common/fusion/ObservationWeight.hpp"

#include <numbers>

namespace thermolio::fusion {

ObservationWeights::ObservationWeights(const FusionConfig& c)
    : min_incidence_cos_(std::cos(c.max_incidence_deg * std::numbers::pi / 180.0)),
      min_range_m_(c.min_range_m),
      max_range_m_(c.max_range_m),
      border_margin_px_(c.border_margin_px),
      inverse_ramp_px_(c.border_margin_px > 0.0 ? 1.0 / (4.0 * c.border_margin_px) : 0.0),
      inverse_blur_scale_(1.0 / c.blur_rate_scale_rad_s) {}

double observation_weight(const FusionConfig& config, const ObservationGeometry& geometry) {
  return ObservationWeights(config)(geometry);
}

}  // namespace thermolio::fusion
