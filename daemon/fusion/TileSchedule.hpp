#pragma once
// Which map tiles MapTilePublisher sends in a round, under a byte budget (issue 5: thermolio/map_tile
// re-sent every changed tile whole each second, 17 Mbit/s at the Mid-70 rate; a tablet on Wi-Fi needs cloud +
// tiles <= 4 Mbit/s). The rate is bounded by construction: every round adds budget_bytes_per_round of credit
// (unused credit carries over, capped at one round, so an idle spell cannot become a burst), and tiles are sent
// longest-waiting first while the credit lasts. Tiles not sent stay pending (once each, however often they
// change: the publisher re-reads a tile from the map when it sends it, so it goes out with its newest content).
// A tile larger than the credit is sent anyway when it is first in line and the credit is clear of debt (it
// would starve otherwise); the overdraft is paid from the following rounds. So after n rounds the bytes sent are
// at most n * budget + (largest tile - budget), and a round sends more than two rounds' budget only as one tile.
// Header-only and free of DDS and of the map, so the policy is tested on its own (tests/unit/daemon/fusion).
// Not thread-safe: the publisher calls it under its round lock.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::daemon {

struct TileScheduleCounters {
  uint64_t tiles_sent = 0;
  uint64_t bytes_sent = 0;
  std::size_t pending_tiles = 0;
  double longest_wait_s = 0.0;  // longest any tile waited (since its last send, or since it first changed)
};

class TileSchedule {
 public:
  // Throws std::invalid_argument unless budget_bytes_per_round > 0 and finite.
  explicit TileSchedule(double budget_bytes_per_round) : budget_(budget_bytes_per_round) {
    if (!(budget_ > 0.0) || budget_ > 1e18) {
      throw std::invalid_argument("tile schedule: the budget per round must be > 0 bytes, got " +
                                  std::to_string(budget_bytes_per_round));
    }
  }

  // The map's changed tiles at `now_s` (any monotonic clock, seconds). A tile already pending keeps its place;
  // a new one waits from its last send, or from now if it was never sent.
  void add_changed(std::span<const fusion::TileKey> keys, double now_s) {
    for (const fusion::TileKey& key : keys) {
      if (pending_.count(key)) continue;
      const auto last = last_sent_s_.find(key);
      const double since = last == last_sent_s_.end() ? now_s : last->second;
      pending_.emplace(key, since);
      order_.emplace(since, key);
    }
  }

  // A new round: one round's budget more, the unused part of the last one kept up to one round (a debt is
  // kept whole).
  void begin_round() {
    credit_ = std::min(credit_, budget_) + budget_;
    round_tiles_ = 0;
    round_bytes_ = 0;
  }

  // The longest-waiting pending tile (ties by key), or nothing.
  std::optional<fusion::TileKey> front() const {
    if (order_.empty()) return std::nullopt;
    return order_.begin()->second;
  }
  // Whether this round may still send anything (worth encoding the front tile for).
  bool round_open() const { return !order_.empty() && credit_ > 0.0; }
  // Whether the front tile, encoded to `bytes`, goes out this round: it fits the credit, or it is the round's
  // first and the credit is clear of debt (a tile larger than the credit would otherwise never go).
  bool may_send(std::size_t bytes) const {
    return double(bytes) <= credit_ || (round_tiles_ == 0 && credit_ >= budget_);
  }

  // `key` went out with `bytes` at `now_s` (also when flushing regardless of the budget).
  void sent(const fusion::TileKey& key, std::size_t bytes, double now_s) {
    const auto it = pending_.find(key);
    if (it != pending_.end()) {
      longest_wait_s_ = std::max(longest_wait_s_, now_s - it->second);
      order_.erase({it->second, key});
      pending_.erase(it);
    }
    last_sent_s_[key] = now_s;
    credit_ -= double(bytes);
    ++round_tiles_;
    round_bytes_ += bytes;
    ++tiles_sent_;
    bytes_sent_ += bytes;
  }
  // `key` could not be sent (encoding or writing failed): it leaves the queue rather than block it, and comes
  // back when it changes again.
  void drop(const fusion::TileKey& key) {
    const auto it = pending_.find(key);
    if (it == pending_.end()) return;
    order_.erase({it->second, key});
    pending_.erase(it);
  }

  std::size_t pending_count() const { return pending_.size(); }
  bool pending(const fusion::TileKey& key) const { return pending_.count(key) != 0; }
  double credit_bytes() const { return credit_; }
  double budget_bytes_per_round() const { return budget_; }
  std::size_t round_tiles() const { return round_tiles_; }
  uint64_t round_bytes() const { return round_bytes_; }
  // Counters at `now_s`: the longest wait includes the tiles still waiting.
  TileScheduleCounters counters(double now_s) const {
    TileScheduleCounters c;
    c.tiles_sent = tiles_sent_;
    c.bytes_sent = bytes_sent_;
    c.pending_tiles = pending_.size();
    c.longest_wait_s = longest_wait_s_;
    if (!order_.empty()) c.longest_wait_s = std::max(c.longest_wait_s, now_s - order_.begin()->first);
    return c;
  }

 private:
  double budget_;
  double credit_ = 0.0;
  std::size_t round_tiles_ = 0;
  uint64_t round_bytes_ = 0;
  std::map<fusion::TileKey, double> pending_;              // pending tile -> waiting since, s
  std::set<std::pair<double, fusion::TileKey>> order_;     // the same, longest-waiting first
  std::map<fusion::TileKey, double> last_sent_s_;          // every tile ever sent -> when
  uint64_t tiles_sent_ = 0, bytes_sent_ = 0;
  double longest_wait_s_ = 0.0;
};

}  // namespace thermolio::daemon
