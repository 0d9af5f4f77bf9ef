#include "daemon/fusion/MapTilePublisher.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <vector>

#include "common/dds/Message.hpp"
#include "common/fusion/ThermalVoxelMap.hpp"
#include "common/fusion/TileCodec.hpp"

namespace thermolio::daemon {

MapTilePublisher::MapTilePublisher(dds::Participant& participant, std::string device_id, FusionStage& stage,
                                   MapTilePublisherConfig config)
    : device_id_(std::move(device_id)), stage_(stage), config_(std::move(config)), writer_(participant) {
  if (!(config_.tile_rate_hz > 0)) throw std::invalid_argument("map.tile_rate_hz must be > 0");
  thread_ = std::thread([this] { loop(); });
}

MapTilePublisher::~MapTilePublisher() { stop(); }

void MapTilePublisher::stop() {
  {
    std::lock_guard lock(stop_mutex_);
    stop_ = true;
  }
  stop_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void MapTilePublisher::finish(double ack_timeout_s) {
  stop();
  round();
  try {
    writer_.wait_for_acks(ack_timeout_s);
  } catch (const std::exception& e) {
    spdlog::warn("map tiles: not all acknowledged at exit: {}", e.what());
  }
}

void MapTilePublisher::loop() {
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / config_.tile_rate_hz));
  auto next = std::chrono::steady_clock::now() + period;
  while (true) {
    {
      std::unique_lock lock(stop_mutex_);
      if (stop_cv_.wait_until(lock, next, [this] { return stop_; })) return;
    }
    next += period;
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now + period;  // a long round: start again from now rather than catch up
    round();
  }
}

void MapTilePublisher::round() {
  std::lock_guard round_lock(round_mutex_);
  struct Tile {
    fusion::TileKey key;
    std::vector<fusion::VoxelRecord> voxels;
    uint64_t revision = 0;
    int64_t stamp_ns = 0;
  };
  std::vector<Tile> tiles;
  // Copy under the map lock, encode outside it.
  stage_.with_map([&](fusion::ThermalVoxelMap& map) {
    for (const fusion::TileKey& key : map.take_changed_tiles()) {
      tiles.push_back({key, map.tile_voxels(key), map.tile_revision(key), map.tile_stamp_ns(key)});
    }
  });
  for (const Tile& t : tiles) {
    try {
      const std::vector<uint8_t> bytes = fusion::encode_tile(t.voxels, t.stamp_ns);
      float voxel_size = std::numeric_limits<float>::max();
      for (const fusion::VoxelRecord& v : t.voxels) voxel_size = std::min(voxel_size, v.voxel_size_m);
      thermolio_msg_MapTile m{};
      m.device_id = dds::borrow(device_id_);
      m.session_id = dds::borrow(config_.session_id);
      m.tile_ix = t.key.ix;
      m.tile_iy = t.key.iy;
      m.tile_iz = t.key.iz;
      m.stamp_ns = t.stamp_ns;
      m.revision = t.revision;
      m.tile_size_m = static_cast<float>(config_.tile_size_m);
      m.voxel_size_m = t.voxels.empty() ? 0.0f : voxel_size;  // the finest voxel in the tile
      m.voxel_count = static_cast<uint32_t>(t.voxels.size());
      m.draco = dds::borrow_sequence<dds_sequence_octet>(std::span(bytes));
      writer_.write(m, t.stamp_ns);
      ++tiles_written_;
      bytes_written_ += bytes.size();
    } catch (const std::exception& e) {
      if (write_errors_++ == 0) spdlog::warn("map tiles: {} (further errors are only counted)", e.what());
    }
  }
}

}  // namespace thermolio::daemon
