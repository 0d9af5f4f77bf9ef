#pragma once
// The simulated camera's own clock: what its GigE Vision timestamps count. A real camera's timestamp is a
// tick counter started at power-on, running at its crystal's rate; the simulator makes it
//
//   device_ns = device_clock_at_start_ns + (host_ns - host_start_ns) * (1 + drift_ppm * 1e-6)
//
// where host_ns is the host's CLOCK_REALTIME and host_start_ns the host time at which the server started.
// In ClockSync's terms (host = device + offset + drift * ...): offset = host_start - device_at_start at the
// start, and ClockSync's drift (host rate / device rate - 1) is -drift_ppm / (1 + drift_ppm * 1e-6).
#include <cmath>
#include <cstdint>
#include <string>

#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::sim::gige {

struct DeviceClockConfig {
  // Device clock reading at the server's start. 0: the clock counts from the start, as a camera's counts
  // from power-on. Must be >= 0 (GigE Vision timestamps are unsigned); 2^63 ns is 292 years, far beyond any
  // power-on time, so the sum with run time cannot overflow.
  double device_clock_at_start_s =
      config::key(&device_clock_at_start_s, "device_clock_at_start_s", 0.0, {0.0, 1.0e9},
                  "Device clock reading when the server starts, seconds (0: counts from the start)");
  // Device rate relative to the host: +10 means the device clock gains 10 us per second of host time.
  // A camera's crystal is within +-50 ppm.
  double drift_ppm = config::key(&drift_ppm, "drift_ppm", 0.0, config::interval(-1000, false, 1000, false),
                                 "Device clock rate error, ppm (+10: gains 10 us per second of host time)");
};

// Throws config::KeyRefused (an std::invalid_argument) naming the field that is out of range and its value.
void validate(const DeviceClockConfig& config, const std::string& where = "DeviceClockConfig");

class DeviceClock {
 public:
  DeviceClock() = default;
  // Throws std::invalid_argument (see validate()).
  DeviceClock(const DeviceClockConfig& config, int64_t host_start_ns);

  int64_t device_ns(int64_t host_ns) const;
  // The inverse of device_ns() (to within 1 ns).
  int64_t host_ns(int64_t device_ns) const;

  int64_t host_start_ns() const { return host_start_ns_; }
  int64_t device_start_ns() const { return device_start_ns_; }
  // host - device at the start, in seconds (ClockSync's offset at that instant).
  double offset_at_start_s() const;
  const DeviceClockConfig& config() const { return config_; }

 private:
  DeviceClockConfig config_;
  int64_t host_start_ns_ = 0;
  int64_t device_start_ns_ = 0;
};

}  // namespace thermolio::sim::gige
