#include "sim/trajectory/BandLimitedNoise.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace thermolio::sim {

void BandLimitedNoiseConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  if (max_frequency_hz < min_frequency_hz)
    config::refuse(where, "max_frequency_hz", max_frequency_hz, "must be at least min_frequency_hz");
}

BandLimitedNoise::BandLimitedNoise(const BandLimitedNoiseConfig& config, std::mt19937_64& engine) {
  config.validate();
  // One component per logarithmic bin of the band, at a random place inside its bin.
  const double log_min = std::log(config.min_frequency_hz);
  const double log_span = std::log(config.max_frequency_hz) - log_min;
  double power = 0.0;
  for (int i = 0; i < config.components; ++i) {
    const double f_hz = std::exp(log_min + log_span * (i + uniform01(engine)) / config.components);
    const double amplitude = (0.5 + uniform01(engine)) / f_hz;
    const double phase = 2.0 * std::numbers::pi * uniform01(engine);
    components_.push_back({amplitude, 2.0 * std::numbers::pi * f_hz, phase});
    power += 0.5 * amplitude * amplitude;
  }
  const double scale = power > 0 ? config.rms / std::sqrt(power) : 0.0;
  for (Component& c : components_) {
    c.amplitude *= scale;
    max_rate_ += c.amplitude * c.omega_rad_s;
    max_second_derivative_ += c.amplitude * c.omega_rad_s * c.omega_rad_s;
  }
}

Jet BandLimitedNoise::at(double t_s) const {
  Jet out;
  for (const Component& c : components_) {
    const double angle = c.omega_rad_s * t_s + c.phase_rad;
    const double s = c.amplitude * std::sin(angle);
    const double k = c.amplitude * std::cos(angle);
    const double w = c.omega_rad_s;
    out.v += s;
    out.d1 += w * k;
    out.d2 -= w * w * s;
    out.d3 -= w * w * w * k;
  }
  return out;
}

double BandLimitedNoise::rms() const {
  double power = 0.0;
  for (const Component& c : components_) power += 0.5 * c.amplitude * c.amplitude;
  return std::sqrt(power);
}

}  // namespace thermolio::sim
