#pragma once
// Synthetic truth for ClockSync tests: a device clock with a known offset and drift against the host, and a
// link that delivers each stamp after a positive, heavy-tailed delay. Seeded, so every run is the same.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "common/timesync/ClockSync.hpp"

namespace thermolio::timesync::testing {

// Where a test's device clock starts: the device has been up for an hour.
inline constexpr int64_t kDeviceStartNs = 3'600'000'000'000;

struct TrueClock {
  int64_t offset_ns = 1'234'500'000'000;  // 1234.5 s
  double drift_ppm = 50.0;
  int64_t ref_device_ns = 0;
  int64_t host_of(int64_t device_ns) const {
    return device_ns + offset_ns +
           std::llround(drift_ppm * 1e-6 * static_cast<double>(device_ns - ref_device_ns));
  }
};

// Delay = exponential (network queueing) + half-normal (scheduling jitter) + occasionally a 20 ms stall.
struct DelayModel {
  double exponential_mean_s = 150e-6;
  double jitter_sigma_s = 40e-6;
  double spike_probability = 0.01;
  double spike_s = 0.020;
};

struct Sample {
  int64_t device_ns;
  int64_t host_ns;
};

class SyntheticLink {
 public:
  SyntheticLink(TrueClock clock, double rate_hz, uint64_t seed, DelayModel delay = {})
      : clock_(clock), period_ns_(1e9 / rate_hz), delay_(delay), rng_(seed) {}

  const TrueClock& clock() const { return clock_; }
  void set_clock(TrueClock clock) { clock_ = clock; }

  // The next packet: device stamps advance by one period (with 1 % jitter, as real sensors do).
  Sample next(int64_t device_ns) {
    std::exponential_distribution<double> queueing(1.0 / delay_.exponential_mean_s);
    std::normal_distribution<double> jitter(0.0, delay_.jitter_sigma_s);
    std::bernoulli_distribution spike(delay_.spike_probability);
    std::uniform_real_distribution<double> spike_fraction(0.5, 1.0);
    double delay_s = queueing(rng_) + std::abs(jitter(rng_));
    if (spike(rng_)) delay_s += delay_.spike_s * spike_fraction(rng_);
    return {device_ns, clock_.host_of(device_ns) + std::llround(delay_s * 1e9)};
  }

  // Packets from device time `from_ns` for `duration_s`.
  std::vector<Sample> stream(int64_t from_ns, double duration_s) {
    std::uniform_real_distribution<double> period_jitter(0.99, 1.01);
    std::vector<Sample> out;
    const auto end = from_ns + static_cast<int64_t>(duration_s * 1e9);
    for (double t = static_cast<double>(from_ns); t < static_cast<double>(end);
         t += period_ns_ * period_jitter(rng_)) {
      out.push_back(next(static_cast<int64_t>(t)));
    }
    return out;
  }

  std::mt19937_64& rng() { return rng_; }

 private:
  TrueClock clock_;
  double period_ns_;
  DelayModel delay_;
  std::mt19937_64 rng_;
};

inline void feed(ClockSync& sync, const std::vector<Sample>& samples) {
  for (const Sample& s : samples) sync.add(s.device_ns, s.host_ns);
}

// Largest |to_host - truth| over device times [from_ns, to_ns] (1001 points), in seconds; +inf if to_host
// does not answer.
inline double max_mapping_error_s(const ClockSync& sync, const TrueClock& clock, int64_t from_ns,
                                  int64_t to_ns) {
  double worst = 0;
  for (int i = 0; i <= 1000; ++i) {
    const int64_t d = from_ns + (to_ns - from_ns) / 1000 * i;
    const auto mapped = sync.to_host(d);
    if (!mapped) return INFINITY;
    worst = std::max(worst, std::abs(static_cast<double>(*mapped - clock.host_of(d))) * 1e-9);
  }
  return worst;
}

}  // namespace thermolio::timesync::testing
