#pragma once
// Counts frames that never arrived from the GigE Vision block ids of those that did. GigE Vision 1.x block
// ids are 16 bit and skip 0 (..., 65534, 65535, 1, 2, ...); GigE Vision 2 extended ids are 64 bit and do not
// wrap in practice. Every buffer Aravis hands back carries an id, complete or not, so a gap between two
// consecutive ids is frames of which not even an incomplete buffer came (lost leader, no free buffer).
#include <cstdint>

namespace thermolio::drivers::camera {

class FrameIdTracker {
 public:
  // A jump forward larger than this is taken as the camera restarting its count (not counted as missing).
  static constexpr uint64_t kMaxPlausibleGap = 10'000;
  // An id at most this far behind the newest is a late (reordered) buffer, ignored; further behind, a restart.
  static constexpr uint64_t kMaxReorder = 64;

  // Frames missing between the newest id so far and this one (0 for the first id, a duplicate, a late id
  // or a restart).
  uint64_t observe(uint64_t block_id);
  // Forget the sequence (a new connection).
  void reset() { has_last_ = false; }

  uint64_t restarts() const { return restarts_; }  // implausible jumps seen (either way)

 private:
  bool has_last_ = false;
  uint64_t last_ = 0;
  uint64_t restarts_ = 0;
};

}  // namespace thermolio::drivers::camera
