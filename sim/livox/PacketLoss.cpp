#include "sim/livox/PacketLoss.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace thermolio::sim {
namespace {

// SplitMix64's finaliser: a bijective mix whose outputs for consecutive inputs are statistically
// independent uniforms (it passes BigCrush as a counter-based generator).
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

PacketLoss::PacketLoss(double fraction, std::uint64_t seed) : fraction_(fraction), seed_(mix(seed ^ 0x5EEDu)) {
  if (!std::isfinite(fraction) || fraction < 0.0 || fraction > 1.0) {
    throw std::invalid_argument("--lidar-packet-loss " + std::to_string(fraction) + ": must be in 0 .. 1");
  }
  // 2^64 * fraction, saturating at 1 (every packet lost).
  threshold_ = fraction >= 1.0 ? UINT64_MAX : static_cast<std::uint64_t>(std::ldexp(fraction, 64));
}

bool PacketLoss::lost(std::uint64_t packet_index) const {
  if (threshold_ == 0) return false;
  if (threshold_ == UINT64_MAX) return true;
  return mix(seed_ ^ mix(packet_index)) < threshold_;
}

}  // namespace thermolio::sim
