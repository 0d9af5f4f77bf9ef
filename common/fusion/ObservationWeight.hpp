#pragma once
// How much one thermal observation of a point counts (issue 5 §2): the product of four factors in [0, 1],
// each for one way a pixel's reading departs from the surface's true radiance.
//  - incidence: weight cos(theta) (theta from the surface normal), 0 beyond FusionConfig::max_incidence_deg.
//    Emissivity of building materials falls off at grazing angles and a pixel's footprint stretches by
//    1/cos(theta) (it averages more surface).
//  - range: 0 outside [min_range_m, max_range_m], else 1 / (1 + (r / kRangeWeightScaleM)^2): the footprint
//    grows with r (0.9 mm/px per metre at 640 px over 32 deg), so at 10 m a reading averages 4x the area of
//    one at 5 m; a near view of the same surface is the better one. 10 m halves the weight.
//  - image border: 0 within border_margin_px of the border (vignetting, strongest distortion, the bilinear
//    sample's neighbours), then a linear ramp to 1 over the next 4 x border_margin_px.
//  - motion blur: 1 / (1 + (|omega| / blur_rate_scale_rad_s)^2). A microbolometer integrates over its
//    thermal time constant (~8-10 ms), so at 1 rad/s the image smears ~10 mrad = ~11 px (640 px over
//    32 deg): half weight.
// The product is a relative quality for the weighted mean of the voxel map, not a variance.
#include <algorithm>
#include <cmath>

#include "common/fusion/FusionConfig.hpp"

namespace thermolio::fusion {

// Range at which the range factor is 1/2.
inline constexpr double kRangeWeightScaleM = 10.0;

struct ObservationGeometry {
  double incidence_cos = 1.0;  // |cos| of the angle between the surface normal and the view ray; 1 if unknown
  double range_m = 0.0;        // camera to point
  double border_distance_px = 0.0;  // pixel to the nearest image edge (edge = -0.5 / size - 0.5)
  double angular_rate_rad_s = 0.0;  // |omega| of the camera at the exposure
};

// The factors with the constants of one FusionConfig precomputed (the fusion calls them per point).
class ObservationWeights {
 public:
  explicit ObservationWeights(const FusionConfig& config);

  double incidence(double incidence_cos) const {
    if (!std::isfinite(incidence_cos)) return 0.0;
    const double c = std::min(1.0, std::abs(incidence_cos));
    // max_incidence_deg = 90 lets everything but an exactly grazing view through.
    return (c >= min_incidence_cos_ && c > 0.0) ? c : 0.0;
  }
  double range(double range_m) const {
    if (!(range_m >= min_range_m_ && range_m <= max_range_m_ && range_m > 0.0)) return 0.0;  // NaN too
    const double x = range_m * (1.0 / kRangeWeightScaleM);
    return 1.0 / (1.0 + x * x);
  }
  double border(double border_distance_px) const {
    if (!(border_distance_px >= 0.0)) return 0.0;  // NaN too
    if (border_margin_px_ <= 0.0) return 1.0;
    if (border_distance_px <= border_margin_px_) return 0.0;
    return std::min(1.0, (border_distance_px - border_margin_px_) * inverse_ramp_px_);
  }
  double blur(double angular_rate_rad_s) const {
    if (!std::isfinite(angular_rate_rad_s)) return 0.0;
    const double x = angular_rate_rad_s * inverse_blur_scale_;
    return 1.0 / (1.0 + x * x);
  }
  // 0 = reject; else in (0, 1].
  double operator()(const ObservationGeometry& g) const {
    const double w = incidence(g.incidence_cos) * range(g.range_m) * border(g.border_distance_px) *
                     blur(g.angular_rate_rad_s);
    return w > 0.0 ? w : 0.0;
  }
  double min_incidence_cos() const { return min_incidence_cos_; }

 private:
  double min_incidence_cos_;
  double min_range_m_, max_range_m_;
  double border_margin_px_, inverse_ramp_px_;
  double inverse_blur_scale_;
};

// 0 = reject; else in (0, 1]. A non-finite input rejects (0), never throws.
double observation_weight(const FusionConfig& config, const ObservationGeometry& geometry);

}  // namespace thermolio::fusion
