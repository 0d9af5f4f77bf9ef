#pragma once
// Simulated loss of LiDAR point packets on the way to the host (a congested link, a busy NIC): packet n is
// lost or not by a hash of (seed, n) alone, so the live emulator and the as-fast-as-possible recording lose
// the same packets, whatever order or batch they are made in, and a run repeats exactly with its seed.
// Each packet is lost independently with probability `fraction` (Bernoulli), so over N packets the number
// lost is Binomial(N, fraction).
#include <cstdint>

namespace thermolio::sim {

class PacketLoss {
 public:
  // fraction in [0, 1]; throws std::invalid_argument naming --lidar-packet-loss otherwise.
  PacketLoss(double fraction, std::uint64_t seed);
  PacketLoss() : PacketLoss(0.0, 0) {}

  bool lost(std::uint64_t packet_index) const;
  double fraction() const { return fraction_; }

 private:
  double fraction_;
  std::uint64_t seed_;
  std::uint64_t threshold_;  // lost when the 64-bit hash is below it
};

}  // namespace thermolio::sim
