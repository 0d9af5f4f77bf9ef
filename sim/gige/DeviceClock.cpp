#include "sim/gige/DeviceClock.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace thermolio::sim::gige {

void validate(const DeviceClockConfig& config, const std::string& where) {
  config::validate_keys(config, where);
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
