#pragma once
// Publishes the thermal map's changed tiles on thermolio/map_tile (issue 5 §2) within a bandwidth budget:
// map.tile_rate_hz rounds per second (wall clock); each round adds the tiles changed since the last one
// (ThermalVoxelMap::take_changed_tiles) to a pending set and sends pending tiles longest-waiting first until
// the round's share of map.tile_budget_kbit_s is spent (TileSchedule: the policy, the carry-over and the one
// oversized tile). A tile is read from the map when it is sent (its voxels copied under the fusion stage's map
// lock), so it goes out with its newest content and revision; it is encoded (fusion::encode_tile, Draco; light
// by default, position + temperature, map.tile_statistics for every statistic) and written as one MapTile
// keyed by (device, session, tile index). Encoding runs on this publisher's own thread, so the fusion never
// waits for it. finish() sends everything still pending, whatever the budget.
// The QoS is the catalogue's (reliable, transient local, keep last 1 per key): a viewer that joins late
// receives the newest revision of every tile, i.e. the whole current map.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/Participant.hpp"
#include "common/dds/Writer.hpp"
#include "common/fusion/TileCodec.hpp"
#include "daemon/fusion/FusionStage.hpp"
#include "daemon/fusion/MapTilePublisherConfig.hpp"
#include "daemon/fusion/TileSchedule.hpp"

namespace thermolio::daemon {

class MapTilePublisher {
 public:
  // `stage` must outlive the publisher. Starts the thread.
  MapTilePublisher(dds::Participant& participant, std::string device_id, FusionStage& stage,
                   MapTilePublisherConfig config = {});
  ~MapTilePublisher();
  MapTilePublisher(const MapTilePublisher&) = delete;
  MapTilePublisher& operator=(const MapTilePublisher&) = delete;

  // Stops the periodic rounds, publishes every pending tile and what changed since the last round on the
  // caller's thread, regardless of the budget (a late joiner and the recording get the whole map), logs the
  // counters and waits up to ack_timeout_s for the matched reliable readers to acknowledge.
  void finish(double ack_timeout_s);
  void stop();

  uint64_t tiles_written() const { return tiles_written_.load(); }
  uint64_t bytes_written() const { return bytes_written_.load(); }
  uint64_t write_errors() const { return write_errors_.load(); }
  // For health and logs: tiles and encoded bytes sent, tiles pending now, the longest any tile has waited (s,
  // as of the last round).
  TileScheduleCounters counters() const;

 private:
  struct Encoded {
    fusion::TileKey key;
    uint64_t revision = 0;
    int64_t stamp_ns = 0;
    float voxel_size_m = 0.0f;
    uint32_t voxel_count = 0;
    std::vector<uint8_t> bytes;
  };
  void loop();
  void round(bool flush);
  double now_s() const;
  // The tile as it is in the map now (reuses `held_` when its revision has not moved).
  Encoded encode(const fusion::TileKey& key);
  void write(const Encoded& e);

  std::string device_id_;
  FusionStage& stage_;
  MapTilePublisherConfig config_;
  dds::Writer<thermolio_msg_MapTile> writer_;
  fusion::TileCodecConfig codec_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::mutex round_mutex_;  // one round at a time (the thread's, or finish()'s); guards schedule_ and held_
  TileSchedule schedule_;
  std::optional<Encoded> held_;  // the front tile encoded but over this round's budget: sent next round if unchanged
  mutable std::mutex counters_mutex_;
  TileScheduleCounters counters_;  // schedule_'s, copied after each round
  std::atomic<uint64_t> tiles_written_{0}, bytes_written_{0}, write_errors_{0};
  std::mutex stop_mutex_;
  std::condition_variable stop_cv_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace thermolio::daemon
