#pragma once
// What the estimator's scans are: their period on the host clock and which returns they keep. The driver side
// cuts its packets into scans by it (common/livox/scan/ScanAssembler); it is part of LioConfig (the
// lio.scan.* keys) because the estimator is tuned for this period and these range gates.
#include <string>

namespace thermolio::lio {

struct ScanAssemblerConfig {
  double scan_period_s = 0.1;      // 10 Hz scans, the rate FAST-LIO and Faster-LIO are tuned for
  double min_range_m = 0.5;        // closer returns are the rig itself / the operator's hand
  double max_range_m = 200;        // beyond the Avia's and Mid-70's specified range: noise
  bool first_return_only = false;  // dual-return types: keep only the first (strongest) return
  // A packet stamped this much before the last boundary handed out is a host clock step backwards, not a
  // late packet: the assembler hands out what it holds and starts over at the new time.
  double backward_jump_reset_s = 1.0;

  // Throws std::invalid_argument naming `where`.<key> and its value.
  void validate(const std::string& where) const;
};

}  // namespace thermolio::lio
