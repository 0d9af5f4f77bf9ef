#pragma once
// Which thermal frames become previews: at most rate_hz of them per second of exposure time, on average
// rate_hz whenever the camera is faster (a 10 Hz camera and 4 Hz give frames 0, 0.3, 0.5, 0.8, 1.0 s, ...,
// not every third one). Paced by the frames' stamps, so a replay previews the same frames whatever the
// machine's speed; besides, never two within half a period of the caller's clock (now_ns), so a replay as
// fast as possible does not convert hundreds a second. A stamp earlier than the last one admitted (a clock
// step, a replay started again) starts the schedule afresh. Single-threaded; every time is an argument.
#include <cmath>
#include <cstdint>

namespace thermolio::preview {

class PreviewSchedule {
 public:
  // rate_hz 0: admits nothing.
  explicit PreviewSchedule(double rate_hz)
      : period_ns_(rate_hz > 0.0 ? static_cast<int64_t>(std::llround(1e9 / rate_hz)) : 0) {}

  // Whether the frame exposed at stamp_ns becomes a preview; now_ns: the caller's monotonic clock.
  bool admit(int64_t stamp_ns, int64_t now_ns) {
    if (period_ns_ == 0) return false;
    if (started_ && stamp_ns >= last_stamp_ns_) {
      if (stamp_ns < next_due_ns_) return false;
      if (now_ns - last_now_ns_ < period_ns_ / 2) return false;
      next_due_ns_ += period_ns_;
      // After a gap (the camera was away) the schedule restarts from this frame, not with a burst.
      if (next_due_ns_ <= stamp_ns) next_due_ns_ = stamp_ns + period_ns_;
    } else {
      next_due_ns_ = stamp_ns + period_ns_;
    }
    started_ = true;
    last_stamp_ns_ = stamp_ns;
    last_now_ns_ = now_ns;
    return true;
  }

  int64_t period_ns() const { return period_ns_; }

 private:
  int64_t period_ns_;
  bool started_ = false;  // a frame was admitted: last_stamp_ns_ and next_due_ns_ hold
  int64_t last_stamp_ns_ = 0;
  int64_t next_due_ns_ = 0;
  int64_t last_now_ns_ = 0;
};

}  // namespace thermolio::preview
