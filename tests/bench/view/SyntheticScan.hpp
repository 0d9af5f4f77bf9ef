#pragma once
// A Mid-70-sized thermal scan without the simulator: 100 ms of a Livox Mid-70 (100 000 points/s, 10 us apart)
// whose rosette comes from two counter-rotating prisms (a Risley pair: each deflects the beam by a fixed
// angle, the sum sweeps a rose inside the 70.4 deg circle), cast on a street scene of a ground plane, a
// facade ahead and an overpass deck above, with 2 cm range noise. Points carry temperature, intensity and
// time relative to the scan end, in acquisition order, so the codec sees what the daemon's fused scans give
// it.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "common/codec/ThermalCloud.hpp"

namespace thermolio::bench::view {

struct SyntheticScanConfig {
  double point_rate_hz = 100'000;  // Mid-70
  double scan_period_s = 0.1;      // the daemon's 10 Hz scans
  double half_fov_rad = 0.5 * 70.4 * M_PI / 180.0;
  double range_noise_m = 0.02;
  double max_range_m = 90;
};

// Rig at (x_m, 0, 1.2 m) looking along +x. `seed` varies noise; `t0_s` the prisms' phase.
inline codec::ThermalCloud synthetic_scan(const SyntheticScanConfig& c, double x_m, double t0_s,
                                          uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> range_noise(0.0f, static_cast<float>(c.range_noise_m));
  std::normal_distribution<float> temperature_noise(0.0f, 0.05f);
  const auto n = static_cast<std::size_t>(c.point_rate_hz * c.scan_period_s);
  // Two prisms, each half the field; incommensurate speeds so the rose does not repeat within a scan.
  const double w1 = 2 * M_PI * 76.3, w2 = -2 * M_PI * 54.1, deflection = 0.5 * c.half_fov_rad;
  codec::ThermalCloud cloud;
  cloud.position_m.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = t0_s + static_cast<double>(i) / c.point_rate_hz;
    const double ay = deflection * (std::cos(w1 * t) + std::cos(w2 * t));  // yaw
    const double az = deflection * (std::sin(w1 * t) + std::sin(w2 * t));  // pitch
    const std::array<double, 3> d{std::cos(ay) * std::cos(az), std::sin(ay) * std::cos(az), std::sin(az)};
    const std::array<double, 3> o{x_m, 0.0, 1.2};
    // Nearest of: ground z = 0, deck underside z = 5 (for 8 < x < 12), facade x = x_m + 25.
    double range = std::numeric_limits<double>::infinity();
    int surface = -1;
    if (d[2] < 0) range = -o[2] / d[2], surface = 0;
    if (d[2] > 0) {
      const double r = (5.0 - o[2]) / d[2], hit_x = o[0] + r * d[0];
      if (hit_x > 8 && hit_x < 12 && r < range) range = r, surface = 1;
    }
    if (d[0] > 0) {
      const double r = 25.0 / d[0];
      if (r < range) range = r, surface = 2;
    }
    if (surface < 0 || range > c.max_range_m) continue;  // sky or too far: the Mid-70 returns nothing
    range += range_noise(rng);
    const std::array<float, 3> p{static_cast<float>(o[0] + range * d[0]),
                                 static_cast<float>(o[1] + range * d[1]),
                                 static_cast<float>(o[2] + range * d[2])};
    const float base = surface == 0 ? 24.0f + 0.2f * p[1] : surface == 1 ? 15.0f : 19.0f + 0.3f * p[2];
    cloud.position_m.push_back(p);
    cloud.temperature_c.push_back(base + 1.5f * std::sin(0.7f * p[0]) + temperature_noise(rng));
    cloud.intensity.push_back(static_cast<float>(surface == 0 ? 40 + (i % 7) : surface == 1 ? 90 : 150));
    cloud.time_s.push_back(static_cast<float>(static_cast<double>(i) / c.point_rate_hz - c.scan_period_s));
  }
  return cloud;
}

}  // namespace thermolio::bench::view
