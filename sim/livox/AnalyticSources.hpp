#pragma once
// Sources with a closed-form truth, for tests, benchmarks and a scene-less demo: the sensor at the centre of
// a sphere (every shot returns at the sphere's radius along its scan-pattern ray) and a sensor standing
// still (the IMU measures gravity plus its noise).
#include <cstdint>

#include "common/config/Key.hpp"
#include "sim/livox/EmulatedSources.hpp"
#include "sim/sensors/ImuNoiseModel.hpp"
#include "sim/sensors/LivoxScanPattern.hpp"

namespace thermolio::sim {

struct SphereSourceConfig {
  double radius_m = config::key(&radius_m, "radius_m", 10.0, config::positive,
                                "Radius of the sphere around the LiDAR every shot hits, metres");
  // With two returns per shot (data types 4, 5), the second return lies this much farther along the ray
  // (a semi-transparent inner shell in front of a wall).
  double second_return_extra_m =
      config::key(&second_return_extra_m, "second_return_extra_m", 2.5, config::non_negative,
                  "Dual returns: the second lies this much farther along the ray, metres");
  // Every n-th shot has no return (the device sends a zero point); 0 = every shot hits.
  std::uint64_t no_return_every_n_shots =
      config::key(&no_return_every_n_shots, "no_return_every_n_shots", std::uint64_t{50},
                  "Every n-th shot has no return (a zero point); 0: every shot hits");
};

// Shot k: point = radius * ray_direction(k) of the pattern; reflectivity (k * 7) mod 256 so that points are
// told apart on the wire; tag 0.
class SphereSource : public LidarPointSource {
 public:
  SphereSource(const LivoxScanPatternConfig& pattern, const SphereSourceConfig& config = {});
  void fill(std::uint64_t first_shot_index, std::size_t returns_per_shot, std::span<EmulatedReturn> out) override;

  // The return an ideal device reports for shot k, return r (what fill writes), for tests.
  EmulatedReturn truth(std::uint64_t shot_index, std::size_t return_index) const;
  const LivoxScanPattern& pattern() const { return pattern_; }

 private:
  LivoxScanPattern pattern_;
  SphereSourceConfig config_;
};

// A stationary IMU: true angular velocity 0, specific force +1 g along z (z up), through an ImuNoiseModel
// (seeded: the same seed gives the same samples). Set noise_free for exact values.
class StationaryImuSource : public ImuSource {
 public:
  explicit StationaryImuSource(const ImuNoiseModelConfig& noise = {}, bool noise_free = false);
  livox::ImuSample sample(double t_s) override;

 private:
  ImuNoiseModel model_;
  bool noise_free_;
  double last_t_s_ = -1.0;
};

}  // namespace thermolio::sim
