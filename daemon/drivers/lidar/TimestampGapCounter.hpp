#pragma once
// Lost packets from the device stamps: consecutive packets of one stream are expected_gap_ns apart (point
// packets: firings per packet x firing interval; IMU: 1 / rate), so a larger step means packets missed in
// between. UDP gives no sequence number, so this is the only way to count loss.
//
// A step backwards or beyond max_gap_ns is a discontinuity (device reboot, clock set, a hostile stamp):
// counting restarts from the new stamp and no loss is claimed. A packet reordered on the way therefore
// also reads as a discontinuity (the packets after it are not counted twice). Pure and single-threaded.
#include <cmath>
#include <cstdint>
#include <optional>

namespace thermolio::drivers {

class TimestampGapCounter {
 public:
  TimestampGapCounter(double expected_gap_ns, double max_gap_ns)
      : expected_gap_ns_(expected_gap_ns), max_gap_ns_(max_gap_ns) {}

  // The number of packets missing just before this one.
  std::uint64_t observe(std::int64_t stamp_ns) {
    const std::optional<std::int64_t> last = last_;
    last_ = stamp_ns;
    if (!last) return 0;
    // In double: two hostile int64 stamps must not overflow a subtraction.
    const double step_ns = static_cast<double>(stamp_ns) - static_cast<double>(*last);
    if (step_ns < 0.5 * expected_gap_ns_ || step_ns > max_gap_ns_) {
      ++discontinuities_;
      return 0;
    }
    const double periods = std::round(step_ns / expected_gap_ns_);
    return periods > 1.0 ? static_cast<std::uint64_t>(periods) - 1 : 0;
  }

  void set_expected_gap_ns(double expected_gap_ns) { expected_gap_ns_ = expected_gap_ns; }
  void forget() { last_.reset(); }
  std::uint64_t discontinuities() const { return discontinuities_; }

 private:
  double expected_gap_ns_;
  double max_gap_ns_;
  std::optional<std::int64_t> last_;
  std::uint64_t discontinuities_ = 0;
};

}  // namespace thermolio::drivers
