#pragma once
// The Livox emulator's points for a simulated run: each laser shot of the scan pattern is ray cast into the
// scene from the LiDAR's pose at the instant it fires, and the return is the hit in the LiDAR frame at that
// instant, with range noise and the surface's reflectivity. Moving while scanning therefore distorts a scan
// exactly as it does on a real rig (what the LIO's deskew must undo).
//
// Deterministic in the shot index (EmulatedSources.hpp requires it): the range noise of shot k is drawn
// from a counter-based generator seeded with (seed, k), so the live emulator and the MCAP mode produce the
// same points whatever order or batching asks for them.
#include <cstdint>
#include <span>
#include <vector>

#include "sim/app/SimulatedWorld.hpp"
#include "sim/livox/EmulatedSources.hpp"
#include "sim/sensors/LivoxScanPattern.hpp"

namespace thermolio::sim {

struct SceneLidarSourceConfig {
  // Ranging noise, 1 sigma (paper Table 1 / Livox datasheets: 2 cm at 20 m).
  double range_noise_m = 0.02;
  // No return closer than this (Avia: 1 m blind zone; Mid-70: 0.05 m) or farther than this.
  double min_range_m = 1.0;
  double max_range_m = 200.0;
  // Livox reflectivity: 0..150 maps diffuse reflectance 0..100 % (151..255 is for retro-reflectors).
  double reflectivity_full_scale = 150.0;
  std::uint64_t seed = 1;
};

class SceneLidarSource final : public LidarPointSource {
 public:
  // `pattern` must fire at the emulator's shot rate (LivoxPacketMaker::shot_rate_hz()).
  SceneLidarSource(const SimulatedWorld& world, const LivoxScanPatternConfig& pattern,
                   const SceneLidarSourceConfig& config = {});
  void fill(std::uint64_t first_shot_index, std::size_t returns_per_shot, std::span<EmulatedReturn> out) override;

  const LivoxScanPattern& pattern() const { return pattern_; }

 private:
  const SimulatedWorld& world_;
  LivoxScanPattern pattern_;
  SceneLidarSourceConfig config_;
  std::vector<Ray> rays_;
  std::vector<RayHit> hits_;
  std::vector<Eigen::Vector3f> directions_lidar_;
};

// Two independent N(0, 1) draws that depend only on (seed, index): splitmix64 then Box-Muller.
void counter_gaussians(std::uint64_t seed, std::uint64_t index, double& g0, double& g1);

}  // namespace thermolio::sim
