#pragma once
// Standard normal draws fast enough for per-pixel sensor noise (50 Hz x 327 680 pixels on one thread),
// reproducible from a seed on every platform: xoshiro256++ (Blackman & Vigna) seeded by splitmix64 gives
// the bits, the ziggurat of Marsaglia & Tsang in Doornik's ZIGNOR form (128 layers; "An Improved Ziggurat
// Method to Generate Normal Random Samples", 2005) turns them into N(0, 1). 99 % of draws cost one 64-bit
// word, a multiplication and a comparison; the rest evaluate exp / log. Box-Muller (sim/sensors'
// SeededGaussian) needs a log, a sqrt and a sin/cos per pair, about 5x slower.
// The standard library's distributions are avoided for the reason SeededGaussian gives (their sequences
// differ between standard libraries).
#include <array>
#include <cmath>
#include <cstdint>

namespace thermolio::sim {

class FastGaussian {
 public:
  explicit FastGaussian(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (auto& word : state_) word = splitmix64(x);
    build_tables();
  }

  // One N(0, 1) draw. The common case is small enough to inline into a per-pixel loop.
  double next() {
    const std::uint64_t bits = next_bits();
    const unsigned layer = static_cast<unsigned>(bits & 0x7F);
    const double u = 2.0 * (static_cast<double>(bits >> 11) * 0x1.0p-53) - 1.0;  // [-1, 1)
    if (std::abs(u) < ratio_[layer]) [[likely]]
      return u * x_[layer];
    return next_outside_core(layer, u);
  }

  std::uint64_t next_bits() {
    const std::uint64_t result = rotl(state_[0] + state_[3], 23) + state_[0];
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

 private:
  static constexpr int kLayers = 128;
  static constexpr double kTailStart = 3.442619855899;       // R: where the base layer's tail begins
  static constexpr double kLayerArea = 9.91256303526217e-3;  // V: area of every layer

  static std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  // The ~1 % of draws that fall outside a layer's rectangle core: the wedge test, the base layer's tail,
  // or a fresh draw.
  [[gnu::noinline]] double next_outside_core(unsigned layer, double u) {
    for (;;) {
      if (layer == 0) return tail(u < 0.0);
      const double x = u * x_[layer];
      const double f0 = std::exp(-0.5 * (x_[layer] * x_[layer] - x * x));
      const double f1 = std::exp(-0.5 * (x_[layer + 1] * x_[layer + 1] - x * x));
      if (f1 + uniform_open() * (f0 - f1) < 1.0) return x;
      const std::uint64_t bits = next_bits();
      layer = static_cast<unsigned>(bits & 0x7F);
      u = 2.0 * (static_cast<double>(bits >> 11) * 0x1.0p-53) - 1.0;
      if (std::abs(u) < ratio_[layer]) return u * x_[layer];
    }
  }

  // (0, 1]: safe for log.
  double uniform_open() { return (static_cast<double>(next_bits() >> 11) + 1.0) * 0x1.0p-53; }

  double tail(bool negative) {
    double x, y;
    do {
      x = std::log(uniform_open()) / kTailStart;
      y = std::log(uniform_open());
    } while (-2.0 * y < x * x);
    return negative ? x - kTailStart : kTailStart - x;
  }

  void build_tables() {
    double f = std::exp(-0.5 * kTailStart * kTailStart);
    x_[0] = kLayerArea / f;  // the base layer's width includes its tail
    x_[1] = kTailStart;
    x_[kLayers] = 0.0;
    for (int i = 2; i < kLayers; ++i) {
      x_[i] = std::sqrt(-2.0 * std::log(kLayerArea / x_[i - 1] + f));
      f = std::exp(-0.5 * x_[i] * x_[i]);
    }
    for (int i = 0; i < kLayers; ++i) ratio_[i] = x_[i + 1] / x_[i];
  }

  std::array<std::uint64_t, 4> state_{};
  std::array<double, kLayers + 1> x_{};
  std::array<double, kLayers> ratio_{};
};

}  // namespace thermolio::sim
