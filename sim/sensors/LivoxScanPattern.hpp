#pragma once
// Where a Livox LiDAR points its n-th laser shot: a model of the non-repetitive Risley-prism scan.
//
// Two wedge prisms spinning in opposite directions each deflect the beam by a fixed angle; the total
// deflection is their complex sum r(t) = a e^{i w1 t} + b e^{-i w2 t}, a rosette. We take a = b = 1/2
// (normalised so |r| <= 1): the two deflections then cancel once per petal, so every petal passes through
// the optical axis and the centre of the FoV is covered as well as the edge. Written as
// r(t) = cos(((w1 + w2)/2) t) e^{i ((w1 - w2)/2) t}, the path is a diameter swept back and forth at
// f1 + f2 passes per second while it turns slowly at (f1 - f2)/2 turns per second; with an irrational-looking
// f1/f2 the diameters never fall on the same place again and the FoV fills in over time, which is what makes
// the Livox pattern "non-repetitive".
//
// r is then scaled to the FoV. Circular (Mid-70): |r| times the half FoV is the angle off the x axis and
// arg r the direction around it. Rectangular (Avia): Re r and Im r scaled by the horizontal and vertical half
// FoV are azimuth and elevation; the pattern so fills the ellipse inscribed in the 70.4 x 77.2 deg box (the
// real Avia firmware pattern is a different flower; this is a model with the right extent, rate and fill).
//
// Ray directions are unit vectors in the LiDAR frame: x forward, y left, z up. Point n is fired at
// t = n / point_rate_hz, computed from n rather than accumulated, so times stay exact over hours.
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::sim {

enum class LivoxFovShape {
  kCircular,     // Mid-70, Mid-40: a cone about x
  kRectangular,  // Avia, Horizon: azimuth x elevation
};

// A full FoV width: above 0 and below 180 deg.
inline config::Check<double> livox_fov_check() { return config::interval(0, false, 180, false); }

// Defaults: a Livox Mid-70.
struct LivoxScanPatternConfig {
  // Mid-70: 100 000 points/s, one every 10 us (datasheet). Avia: 240 000 points/s (single return).
  double point_rate_hz = config::key(&point_rate_hz, "point_rate_hz", 100'000.0, config::positive,
                                     "Laser shots per second, Hz (Mid-70: 100 000, Avia: 240 000)");
  // Full FoV widths. Mid-70: 70.4 deg circular (both the same). Avia: 70.4 deg horizontal x 77.2 deg
  // vertical.
  double fov_horizontal_deg =
      config::key(&fov_horizontal_deg, "fov_horizontal_deg", 70.4, livox_fov_check(),
                  "Full horizontal field of view, degrees (a circular one: its diameter)");
  double fov_vertical_deg =
      config::key(&fov_vertical_deg, "fov_vertical_deg", 70.4, livox_fov_check(),
                  "Full vertical field of view, degrees; circular: equal to the horizontal");
  LivoxFovShape fov_shape =
      config::key(&fov_shape, "fov_shape", LivoxFovShape::kCircular,
                  {{LivoxFovShape::kCircular, "circular"}, {LivoxFovShape::kRectangular, "rectangular"}},
                  "Shape of the field of view: circular (Mid-70) or rectangular (Avia)");
  // Prism rates in revolutions/s, opposite senses. Their sum sets the passes across the FoV per second (700:
  // 70 diameters in 0.1 s, lines ~1.6 deg apart at the rim, so the circle is outlined in 0.1 s); at 10 us a
  // point, the beam moves 0.77 deg between shots through the centre, under a 1 deg cell. Their difference
  // (11.8038 Hz) turns each pass 3.035 deg from the last, not a fraction of 180 deg with a small denominator,
  // so a second's 700 diameters land in new places and the circle is nearly full after 1 s. Rates in doubles
  // are rational, so the pattern does repeat: after 1 / gcd(f1, f2) = 10 000 s with these 0.1 mHz values.
  double prism1_rate_hz = config::key(&prism1_rate_hz, "prism1_rate_hz", 355.9019, config::positive,
                                      "Rotation rate of the first prism, revolutions per second");
  double prism2_rate_hz = config::key(&prism2_rate_hz, "prism2_rate_hz", 344.0981, config::positive,
                                      "Rotation rate of the second prism (opposite sense), revolutions per "
                                      "second; not equal to prism1_rate_hz");

  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key>.
  void validate(const std::string& where = "LivoxScanPatternConfig") const;
};

// Avia: 70.4 x 77.2 deg, 240 000 points/s, with faster prisms so the denser shots still land < 1 deg apart
// through the centre.
LivoxScanPatternConfig avia_scan_pattern_config();

class LivoxScanPattern {
 public:
  // Throws std::invalid_argument naming the field for a config validate() refuses: a rate or FoV not
  // positive and finite, a FoV of 180 deg or more, or equal prism rates (the rosette would collapse onto one
  // fixed line).
  explicit LivoxScanPattern(const LivoxScanPatternConfig& config = {});

  const LivoxScanPatternConfig& config() const { return config_; }

  double point_interval_s() const { return 1.0 / config_.point_rate_hz; }
  double time_of_point_s(std::uint64_t point_index) const;
  // How many points are fired in [0, duration_s).
  std::uint64_t points_in(double duration_s) const;

  // Unit ray of point n, fired at time_of_point_s(n).
  Eigen::Vector3d ray_direction(std::uint64_t point_index) const;
  // Unit ray at any time t_s >= 0 (for callers that need the beam between shots).
  Eigen::Vector3d ray_direction_at(double t_s) const;

 private:
  LivoxScanPatternConfig config_;
};

}  // namespace thermolio::sim
