#include "daemon/drivers/camera/FrameIdTracker.hpp"

#include <cstdint>

namespace thermolio::drivers::camera {
namespace {
constexpr uint64_t kShortIdCount = 0xFFFF;  // 16-bit ids run 1..65535
}

uint64_t FrameIdTracker::observe(uint64_t block_id) {
  if (block_id == 0) return 0;  // invalid in GigE Vision; nothing to learn from it
  if (!has_last_) {
    has_last_ = true;
    last_ = block_id;
    return 0;
  }
  uint64_t forward = 0;   // how far ahead of last_ block_id is
  uint64_t backward = 0;  // how far behind
  if (last_ <= kShortIdCount && block_id <= kShortIdCount) {
    // A ring of 65535 values (0 skipped): index = id - 1.
    forward = (block_id + kShortIdCount - last_) % kShortIdCount;
    backward = forward == 0 ? 0 : kShortIdCount - forward;
  } else if (block_id >= last_) {
    forward = block_id - last_;
    backward = block_id == last_ ? 0 : UINT64_MAX;
  } else {
    forward = UINT64_MAX;
    backward = last_ - block_id;
  }
  if (forward == 0) return 0;                   // duplicate
  if (forward <= kMaxPlausibleGap) {
    last_ = block_id;
    return forward - 1;
  }
  if (backward <= kMaxReorder) return 0;        // a late buffer: the sequence stays where it is
  ++restarts_;
  last_ = block_id;
  return 0;
}

}  // namespace thermolio::drivers::camera
