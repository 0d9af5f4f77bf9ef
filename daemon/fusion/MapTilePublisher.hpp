#pragma once
// Publishes the thermal map's changed tiles on thermolio/map_tile (issue 5 §2): at most map.tile_rate_hz
// rounds per second (wall clock), each round takes the tiles changed since the last one
// (ThermalVoxelMap::take_changed_tiles, with their voxels copied under the fusion stage's map lock), encodes
// them (fusion::encode_tile, Draco) and writes one MapTile per tile, keyed by (device, session, tile index),
// with the tile's revision. Encoding runs on this publisher's own thread, so the fusion never waits for it.
// The QoS is the catalogue's (reliable, transient local, keep last 1 per key): a viewer that joins late
// receives the newest revision of every tile, i.e. the whole current map.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "common/dds/Participant.hpp"
#include "common/dds/Writer.hpp"
#include "daemon/fusion/FusionStage.hpp"

namespace thermolio::daemon {

struct MapTilePublisherConfig {
  double tile_rate_hz = 1.0;  // map.tile_rate_hz
  std::string session_id;     // MapTile.session_id: the daemon's session (UTC start + device)
  double tile_size_m = 4.0;   // fusion.tile_size_m, sent in every tile
};

class MapTilePublisher {
 public:
  // `stage` must outlive the publisher. Starts the thread.
  MapTilePublisher(dds::Participant& participant, std::string device_id, FusionStage& stage,
                   MapTilePublisherConfig config = {});
  ~MapTilePublisher();
  MapTilePublisher(const MapTilePublisher&) = delete;
  MapTilePublisher& operator=(const MapTilePublisher&) = delete;

  // Stops the periodic rounds, publishes what changed since the last one on the caller's thread and waits up
  // to ack_timeout_s for the matched reliable readers to acknowledge (the end of a replay: nothing is lost).
  void finish(double ack_timeout_s);
  void stop();

  uint64_t tiles_written() const { return tiles_written_.load(); }
  uint64_t bytes_written() const { return bytes_written_.load(); }
  uint64_t write_errors() const { return write_errors_.load(); }

 private:
  void loop();
  void round();

  std::string device_id_;
  FusionStage& stage_;
  MapTilePublisherConfig config_;
  dds::Writer<thermolio_msg_MapTile> writer_;
  std::mutex round_mutex_;  // one round at a time (the thread's, or finish()'s)
  std::atomic<uint64_t> tiles_written_{0}, bytes_written_{0}, write_errors_{0};
  std::mutex stop_mutex_;
  std::condition_variable stop_cv_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace thermolio::daemon
