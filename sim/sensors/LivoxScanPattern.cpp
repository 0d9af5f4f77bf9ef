#include "sim/sensors/LivoxScanPattern.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/util/Angles.hpp"

namespace thermolio::sim {
namespace {

using util::kRadPerDeg;

// Phase of a rotation after t seconds, reduced to [0, 2 pi) through the fractional revolution count, so
// hours-long runs keep full precision instead of feeding std::cos an argument of millions of radians.
double rotation_phase_rad(double rate_hz, double t_s) {
  const double revolutions = rate_hz * t_s;
  return 2.0 * std::numbers::pi * (revolutions - std::floor(revolutions));
}

}  // namespace

LivoxScanPatternConfig avia_scan_pattern_config() {
  LivoxScanPatternConfig config;
  config.point_rate_hz = 240'000.0;
  config.fov_horizontal_deg = 70.4;
  config.fov_vertical_deg = 77.2;
  config.fov_shape = LivoxFovShape::kRectangular;
  // Sum 1500 passes/s: 0.76 deg between shots through the centre at 4.17 us a shot, and 150 diameters in
  // 0.1 s. The difference turns each pass 3.024 deg; gcd(f1, f2) = 0.1 mHz, so no repeat for 10 000 s.
  config.prism1_rate_hz = 762.6017;
  config.prism2_rate_hz = 737.3983;
  return config;
}

void LivoxScanPatternConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  if (prism1_rate_hz == prism2_rate_hz) {
    config::refuse(where, "prism2_rate_hz", prism2_rate_hz,
                   "equals prism1_rate_hz; equal rates trace one fixed line, not a rosette");
  }
  if (fov_shape == LivoxFovShape::kCircular && fov_horizontal_deg != fov_vertical_deg) {
    config::refuse(where, "fov_vertical_deg", fov_vertical_deg,
                   "must equal fov_horizontal_deg (" + config::format_value(fov_horizontal_deg) +
                       ") for a circular FoV");
  }
}

LivoxScanPattern::LivoxScanPattern(const LivoxScanPatternConfig& config) : config_(config) {
  config_.validate();
}

double LivoxScanPattern::time_of_point_s(std::uint64_t point_index) const {
  return static_cast<double>(point_index) / config_.point_rate_hz;
}

std::uint64_t LivoxScanPattern::points_in(double duration_s) const {
  if (!std::isfinite(duration_s) || duration_s < 0.0) {
    throw std::invalid_argument("LivoxScanPattern::points_in: duration_s must be >= 0 and finite, got " +
                                std::to_string(duration_s));
  }
  // Point n is inside when n / rate < duration; the ceil of the product, which is exact for whole counts.
  return static_cast<std::uint64_t>(std::ceil(duration_s * config_.point_rate_hz));
}

Eigen::Vector3d LivoxScanPattern::ray_direction(std::uint64_t point_index) const {
  return ray_direction_at(time_of_point_s(point_index));
}

Eigen::Vector3d LivoxScanPattern::ray_direction_at(double t_s) const {
  if (!std::isfinite(t_s) || t_s < 0.0) {
    throw std::invalid_argument("LivoxScanPattern::ray_direction_at: t_s must be >= 0 and finite, got " +
                                std::to_string(t_s));
  }
  // The two prisms, counter-rotating, each contributing half the maximum deflection.
  const std::complex<double> deflection =
      0.5 * std::polar(1.0, rotation_phase_rad(config_.prism1_rate_hz, t_s)) +
      0.5 * std::polar(1.0, -rotation_phase_rad(config_.prism2_rate_hz, t_s));
  const double half_h_rad = 0.5 * config_.fov_horizontal_deg * kRadPerDeg;
  const double half_v_rad = 0.5 * config_.fov_vertical_deg * kRadPerDeg;

  if (config_.fov_shape == LivoxFovShape::kCircular) {
    // |r| can exceed 1 by a rounding ulp; the cone must not.
    const double off_axis_rad = std::min(std::abs(deflection), 1.0) * half_h_rad;
    const double around_axis_rad = std::arg(deflection);
    return {std::cos(off_axis_rad), std::sin(off_axis_rad) * std::cos(around_axis_rad),
            std::sin(off_axis_rad) * std::sin(around_axis_rad)};
  }
  // As above: only rounding can take a component past 1.
  const double azimuth_rad = std::clamp(deflection.real(), -1.0, 1.0) * half_h_rad;
  const double elevation_rad = std::clamp(deflection.imag(), -1.0, 1.0) * half_v_rad;
  return {std::cos(elevation_rad) * std::cos(azimuth_rad), std::cos(elevation_rad) * std::sin(azimuth_rad),
          std::sin(elevation_rad)};
}

}  // namespace thermolio::sim
