#pragma once
// Which thermal frames become previews: at most rate_hz a second of the caller's clock (wall time, as
// thermolio/pose and thermolio/map_tile are paced), and on average rate_hz whenever the camera is faster:
// a 10 Hz camera and 4 Hz give the frames at 0, 0.3, 0.5, 0.8, 1.0 s, ..., not every third one. A preview
// is for watching, so a replay as fast as possible is previewed at rate_hz of wall time too, not at
// hundreds a second. After a gap (the camera was away) the schedule starts again from the next frame, with
// no burst. Single-threaded; the time is an argument.
#include <cmath>
#include <cstdint>

namespace thermolio::preview {

class PreviewSchedule {
 public:
  // rate_hz 0: admits nothing.
  explicit PreviewSchedule(double rate_hz)
      : period_ns_(rate_hz > 0.0 ? static_cast<int64_t>(std::llround(1e9 / rate_hz)) : 0) {}

  // Whether the frame that arrives at now_ns (a monotonic clock) becomes a preview.
  bool admit(int64_t now_ns) {
    if (period_ns_ == 0) return false;
    if (started_ && now_ns < next_due_ns_) return false;
    next_due_ns_ = started_ ? next_due_ns_ + period_ns_ : now_ns + period_ns_;
    if (next_due_ns_ <= now_ns) next_due_ns_ = now_ns + period_ns_;  // more than a period late: a gap
    started_ = true;
    return true;
  }

  int64_t period_ns() const { return period_ns_; }

 private:
  int64_t period_ns_;
  bool started_ = false;
  int64_t next_due_ns_ = 0;
};

}  // namespace thermolio::preview
