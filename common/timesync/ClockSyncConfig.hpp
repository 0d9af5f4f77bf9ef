#pragma once
// The tunables of ClockSync, with the units in their names, declared as configuration keys (the daemon's
// sensors.lidar.clock_sync.*, sensors.camera.clock_sync.*). Defaults suit a Livox LiDAR (~1000 packets/s)
// and a GigE Vision camera (~50 frames/s) on a wired LAN with a host clock that never steps (see
// ClockSync.hpp for the assumptions).
#include <cstdint>
#include <string>

#include "common/config/Key.hpp"

namespace thermolio::timesync {

struct ClockSyncConfig {
  // Length of the sliding window, in device time, over which the lower envelope is fitted. Longer averages
  // more minimum-delay samples and resolves drift better, but follows a drift that changes (temperature)
  // more slowly. Crystal drift changes by well under 0.1 ppm in 30 s, i.e. < 3 us of bending over the window.
  double window_s =
      config::key(&window_s, "window_s", 30.0, {1.0, 600.0},
                  "Sliding window (device time, s) over which the device clock's offset and drift are fitted "
                  "to the host clock; longer resolves drift better, shorter follows a changing drift sooner");
  // The window is cut into sub-windows of this length and only the lowest-delay sample of each is kept:
  // the fit then costs O(window_s / bucket_s) per sample whatever the packet rate, and a sub-window needs
  // only one lucky (near zero delay) packet. 0.25 s = 250 LiDAR packets or 12 camera frames per bucket.
  double bucket_s = config::key(&bucket_s, "bucket_s", 0.25, config::positive,
                                "Sub-window (s) of which only the lowest-delay sample is kept; at most "
                                "window_s, and at most 100000 of them in a window");
  // Samples needed in the current epoch before to_host() answers and state() is kLocked.
  int64_t min_samples = config::key(&min_samples, "min_samples", 20, {1, 100000},
                                    "Samples needed after a (re)connection before the device stamps are "
                                    "mapped onto the host clock (until then host stamps are receive times)");
  // Largest |drift| a crystal oscillator can have. A fitted slope beyond it can only come from a bad window
  // (too short, or disturbed); the fit is then constrained to this bound and drift_limited() says so.
  double max_drift_ppm = config::key(
      &max_drift_ppm, "max_drift_ppm", 500.0, {0.0, 1000.0},
      "Largest drift (ppm) the device clock may have against the host clock; fits beyond it are bounded");
  // A sample whose host-minus-device difference is this far from the current mapping (either way) cannot be
  // network delay: it is a jump candidate (device reboot, clock reset, PTP step on the device).
  double jump_threshold_s = config::key(&jump_threshold_s, "jump_threshold_s", 0.5, config::positive,
                                        "A sample this far (s) from the mapping is a clock jump candidate "
                                        "(device reboot, clock set); above outlier_delay_s");
  // Consecutive, mutually consistent jump candidates needed to declare a jump; fewer are outliers (a single
  // corrupted stamp must not reset the mapping).
  int64_t jump_confirm_samples =
      config::key(&jump_confirm_samples, "jump_confirm_samples", 5, {1, 100000},
                  "Consecutive consistent jump candidates that declare a jump (fewer are outliers)");
  // Once locked, a sample more than this above (or below) the mapping is rejected as an outlier: 20 ms
  // scheduling stalls and bursts are never used. Below it, the lower envelope already ignores high delays.
  double outlier_delay_s = config::key(&outlier_delay_s, "outlier_delay_s", 0.010, config::positive,
                                       "Once locked, a sample this far (s) from the mapping is ignored as a "
                                       "delayed outlier; below jump_threshold_s");
  // If every sample for this long (host time) is rejected, the mapping itself must have moved by less than
  // jump_threshold_s but more than outlier_delay_s: the estimator re-initialises as for a jump.
  double reacquire_after_s = config::key(
      &reacquire_after_s, "reacquire_after_s", 2.0, config::positive,
      "Every sample rejected for this long (s, host time): the mapping is acquired again, as after a jump");
  // Constant added to every mapped time, from calibration: the part of the delay that is never zero
  // (minimum transit time, exposure-to-stamp latency), which no receive-time statistic can observe.
  double fixed_offset_s =
      config::key(&fixed_offset_s, "fixed_offset_s", 0.0, {-1.0, 1.0},
                  "Constant (s) added to every mapped stamp, from calibration: the latency no receive-time "
                  "statistic observes (transit, exposure to stamp)");
};

// The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
// naming `where`.<key> and its value.
void validate(const ClockSyncConfig& config, const std::string& where = "clock_sync");

}  // namespace thermolio::timesync
