#include "sim/gige/DeviceClock.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace thermolio::sim::gige {

void validate(const DeviceClockConfig& config) {
  // 2^63 ns is 292 years: far beyond any power-on time, so the sum with run time cannot overflow.
  if (!std::isfinite(config.device_clock_at_start_s) || config.device_clock_at_start_s < 0.0 ||
      config.device_clock_at_start_s > 1.0e9) {
    throw std::invalid_argument("DeviceClockConfig.device_clock_at_start_s must be in [0, 1e9] s, got " +
                                std::to_string(config.device_clock_at_start_s));
  }
  if (!std::isfinite(config.drift_ppm) || std::abs(config.drift_ppm) >= 1000.0) {
    throw std::invalid_argument("DeviceClockConfig.drift_ppm must be in (-1000, 1000), got " +
                                std::to_string(config.drift_ppm));
  }
}

DeviceClock::DeviceClock(const DeviceClockConfig& config, int64_t host_start_ns)
    : config_(config), host_start_ns_(host_start_ns) {
  validate(config);
  device_start_ns_ = std::llround(config.device_clock_at_start_s * 1e9);
}

int64_t DeviceClock::device_ns(int64_t host_ns) const {
  const int64_t elapsed_ns = host_ns - host_start_ns_;
  // The drift term is small (< 1e-3 of elapsed): computing it in double keeps sub-ns precision for days.
  const double drift_ns = static_cast<double>(elapsed_ns) * config_.drift_ppm * 1e-6;
  return device_start_ns_ + elapsed_ns + std::llround(drift_ns);
}

int64_t DeviceClock::host_ns(int64_t device_ns) const {
  const double elapsed_device_ns = static_cast<double>(device_ns - device_start_ns_);
  const double elapsed_host_ns = elapsed_device_ns / (1.0 + config_.drift_ppm * 1e-6);
  return host_start_ns_ + std::llround(elapsed_host_ns);
}

double DeviceClock::offset_at_start_s() const {
  return static_cast<double>(host_start_ns_ - device_start_ns_) * 1e-9;
}

}  // namespace thermolio::sim::gige
