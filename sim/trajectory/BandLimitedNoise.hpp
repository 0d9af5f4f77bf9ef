#pragma once
// Smooth random motion for hand jitter and tremor: a sum of sinusoids with frequencies spread over a band,
// random phases and amplitudes falling as 1/f (a hand's wander has most of its energy at low frequency),
// scaled to a given RMS. Infinitely differentiable with exact derivatives, band-limited by construction,
// and the same for the same seed on every platform (mt19937_64 is fixed by the standard; the uniform
// mapping is ours).
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "common/config/Key.hpp"
#include "sim/trajectory/Jet.hpp"

namespace thermolio::sim {

struct BandLimitedNoiseConfig {
  double rms = config::key(&rms, "rms", 0.0, config::non_negative,
                           "RMS over time of the signal, in the caller's unit (0: no signal)");
  double min_frequency_hz = config::key(&min_frequency_hz, "min_frequency_hz", 0.2, config::positive,
                                        "Lower edge of the band the components are spread over, Hz");
  double max_frequency_hz = config::key(&max_frequency_hz, "max_frequency_hz", 3.0, config::positive,
                                        "Upper edge of the band, Hz; at least min_frequency_hz");
  int components = config::key(&components, "components", 6, config::positive,
                               "Number of sinusoids, one per logarithmic bin of the band");

  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key>.
  void validate(const std::string& where = "BandLimitedNoiseConfig") const;
};

// Uniform doubles in [0, 1) from a standard engine, identical on every platform.
inline double uniform01(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

class BandLimitedNoise {
 public:
  BandLimitedNoise() = default;
  // Draws the components from `engine`. Throws std::invalid_argument for a config validate() refuses.
  BandLimitedNoise(const BandLimitedNoiseConfig& config, std::mt19937_64& engine);

  Jet at(double t_s) const;
  // Upper bounds of |d/dt| and |d^2/dt^2| over all time (sum of amplitude * omega^k).
  double max_rate() const { return max_rate_; }
  double max_second_derivative() const { return max_second_derivative_; }
  // The exact RMS of the signal (sqrt of the sum of amplitude^2 / 2).
  double rms() const;

 private:
  struct Component {
    double amplitude;
    double omega_rad_s;
    double phase_rad;
  };
  std::vector<Component> components_;
  double max_rate_ = 0.0;
  double max_second_derivative_ = 0.0;
};

}  // namespace thermolio::sim
