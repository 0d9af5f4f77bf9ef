#pragma once
// What waits to be sent to one page, in three lanes (PROTOCOL.md):
//   control    small JSON messages (hello, rigs, health, pose, calibration, replies); a message with a
//              coalescing key replaces the one of that key still waiting (only the newest pose matters)
//   tiles      the model: map tiles in order, with the late-join `model` markers among them; a newer
//              revision of a tile still waiting replaces it in place; never dropped
//   droppable  scans and thermal previews: per stream (rig + kind) at most `capacity` wait; pushing more
//              drops the oldest of that stream (a slow link sees fewer scans, never stale ones)
// pop() serves control first, then alternates tiles and droppables so a late join does not freeze the live
// scan and the live scan does not starve the model. Thread-safe: the DDS thread pushes, the socket's thread
// pops.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

#include "clients/view/Frame.hpp"

namespace thermolio::view {

struct ClientQueueCounters {
  std::uint64_t frames_sent = 0;
  std::uint64_t bytes_sent = 0;
  std::uint64_t tiles_sent = 0;
  std::uint64_t tiles_replaced = 0;     // a newer revision overtook one still waiting
  std::uint64_t droppable_dropped = 0;  // scans and previews dropped for a slow link
  std::uint64_t control_coalesced = 0;  // poses/health replaced by a newer one while waiting
  std::uint64_t tiles_paced = 0;        // times a live tile waited for the page's tile budget
  std::size_t waiting_frames = 0;
  std::size_t waiting_bytes = 0;
};

class ClientQueue {
 public:
  void push_control(FramePtr frame, const std::string& coalesce_key = {});
  // `in_place`: a waiting frame of the key is replaced where it waits (a live update); otherwise it is
  // removed and the new one queued last (a tile of a `model` sequence, which must come after its `begin`
  // marker).
  // `paced`: a live update, subject to the tile budget; a tile of a model sequence is not.
  void push_tile(FramePtr frame, const std::string& tile_key, bool in_place = true, bool paced = false);
  // A marker in the tile lane (the model's begin/end), kept in order with the tiles.
  void push_marker(FramePtr frame);
  void push_droppable(FramePtr frame, const std::string& stream_key, std::size_t capacity);

  using Clock = std::chrono::steady_clock;
  // Live tiles at most this many bytes per second on average (bursts up to one second's worth); 0: unpaced.
  void set_live_tile_budget(double bytes_per_s);

  // The next frame to send, or nullptr when nothing may be sent now. Counts it as sent.
  FramePtr pop(Clock::time_point now = Clock::now());
  // When pop() returned nullptr with paced tiles waiting: how long until the budget lets one go.
  std::optional<Clock::duration> paced_wait(Clock::time_point now = Clock::now()) const;
  bool empty() const;
  ClientQueueCounters counters() const;

 private:
  struct Entry {
    std::string key;  // coalescing / tile / stream key; empty: none
    FramePtr frame;
    bool paced = false;
  };
  void refill(Clock::time_point now);
  bool tile_front_ready(Clock::time_point now);
  void add_waiting(const FramePtr& frame);
  void remove_waiting(const FramePtr& frame);

  mutable std::mutex mutex_;
  std::list<Entry> control_;
  std::unordered_map<std::string, std::list<Entry>::iterator> control_by_key_;
  std::list<Entry> tiles_;
  std::unordered_map<std::string, std::list<Entry>::iterator> tiles_by_key_;
  std::deque<Entry> droppable_;
  bool last_was_tile_ = false;
  double budget_bytes_per_s_ = 0;
  double tokens_bytes_ = 0;
  Clock::time_point refilled_{};
  ClientQueueCounters counters_;
};

}  // namespace thermolio::view
