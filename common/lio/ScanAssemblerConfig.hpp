#pragma once
// What the estimator's scans are: their period on the host clock and which returns they keep. The driver side
// cuts its packets into scans by it (common/livox/scan/ScanAssembler); it is part of LioConfig (the
// lio.scan.* keys) because the estimator is tuned for this period and these range gates.
#include <string>

#include "common/config/Key.hpp"

namespace thermolio::lio {

struct ScanAssemblerConfig {
  // 10 Hz scans, the rate FAST-LIO and Faster-LIO are tuned for
  double scan_period_s = config::key(&scan_period_s, "scan_period_s", 0.1, {0.001, 10.0},
                                     "LiDAR scan period, seconds: packets are cut into scans at multiples of "
                                     "it on the host clock (0.1: 10 Hz scans)");
  double min_range_m =
      config::key(&min_range_m, "min_range_m", 0.5, {0.0, 1000.0},
                  "Returns closer than this, metres, are dropped (the rig itself, the operator)");
  // beyond the Avia's and Mid-70's specified range: noise
  double max_range_m =
      config::key(&max_range_m, "max_range_m", 200, {config::positive, 10000.0},
                  "Returns farther than this, metres, are dropped; above lio.scan.min_range_m");
  bool first_return_only = config::key(&first_return_only, "first_return_only", false,
                                       "Dual-return data types: keep only the first (strongest) return");
  // A packet stamped this much before the last boundary handed out is a host clock step backwards, not a
  // late packet: the assembler hands out what it holds and starts over at the new time.
  double backward_jump_reset_s =
      config::key(&backward_jump_reset_s, "backward_jump_reset_s", 1.0, {0.001, 3600.0},
                  "A packet this much (s) before the last scan handed out is a host clock step back: the "
                  "assembler starts over; at least lio.scan.scan_period_s");

  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key> and its value.
  void validate(const std::string& where) const;
};

}  // namespace thermolio::lio
