#include "daemon/fusion/MapTilePublisher.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/dds/Message.hpp"
#include "common/fusion/ThermalVoxelMap.hpp"

namespace thermolio::daemon {
namespace {

// Bytes per round of the budget; throws naming the key for a value its declaration refuses.
double budget_bytes_per_round(const MapTilePublisherConfig& c) {
  c.validate();
  return c.tile_budget_kbit_s * 1000.0 / 8.0 / c.tile_rate_hz;
}

fusion::TileCodecConfig codec_of(const MapTilePublisherConfig& c) {
  fusion::TileCodecConfig codec;
  codec.include_statistics = c.tile_statistics;
  codec.include_times = c.tile_statistics;
  return codec;
}

}  // namespace

MapTilePublisher::MapTilePublisher(dds::Participant& participant, std::string device_id, FusionStage& stage,
                                   MapTilePublisherConfig config)
    : device_id_(std::move(device_id)),
      stage_(stage),
      config_(std::move(config)),
      writer_(participant),
      codec_(codec_of(config_)),
      schedule_(budget_bytes_per_round(config_)) {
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
  round(true);
  const TileScheduleCounters c = counters();
  spdlog::info("map tiles: {} sent, {:.1f} MB ({} kbit/s budget, {} tiles), {} pending, longest wait {:.1f} s, {} "
               "write errors",
               c.tiles_sent, double(c.bytes_sent) / 1e6, config_.tile_budget_kbit_s,
               config_.tile_statistics ? "full" : "light", c.pending_tiles, c.longest_wait_s, write_errors());
  try {
    writer_.wait_for_acks(ack_timeout_s);
  } catch (const std::exception& e) {
    spdlog::warn("map tiles: not all acknowledged at exit: {}", e.what());
  }
}

TileScheduleCounters MapTilePublisher::counters() const {
  std::lock_guard lock(counters_mutex_);
  return counters_;
}

double MapTilePublisher::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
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
    // A long round: start again from now rather than catch up (the budget is per round, so a skipped round is
    // budget not spent, never a burst).
    if (next < now) next = now + period;
    round(false);
  }
}

MapTilePublisher::Encoded MapTilePublisher::encode(const fusion::TileKey& key) {
  Encoded e;
  e.key = key;
  std::vector<fusion::VoxelRecord> voxels;
  // Copy under the map lock, encode outside it.
  stage_.with_map([&](fusion::ThermalVoxelMap& map) {
    e.revision = map.tile_revision(key);
    if (held_ && held_->key == key && held_->revision == e.revision) return;
    voxels = map.tile_voxels(key);
    e.stamp_ns = map.tile_stamp_ns(key);
  });
  if (held_ && held_->key == key && held_->revision == e.revision) {
    e = std::move(*held_);
    held_.reset();
    return e;
  }
  held_.reset();
  e.bytes = fusion::encode_tile(voxels, e.stamp_ns, codec_);
  float voxel_size = std::numeric_limits<float>::max();
  for (const fusion::VoxelRecord& v : voxels) voxel_size = std::min(voxel_size, v.voxel_size_m);
  e.voxel_size_m = voxels.empty() ? 0.0f : voxel_size;  // the finest voxel in the tile
  e.voxel_count = static_cast<uint32_t>(voxels.size());
  return e;
}

void MapTilePublisher::write(const Encoded& e) {
  thermolio_msg_MapTile m{};
  m.device_id = dds::borrow(device_id_);
  m.session_id = dds::borrow(config_.session_id);
  m.tile_ix = e.key.ix;
  m.tile_iy = e.key.iy;
  m.tile_iz = e.key.iz;
  m.stamp_ns = e.stamp_ns;
  m.revision = e.revision;
  m.tile_size_m = static_cast<float>(config_.tile_size_m);
  m.voxel_size_m = e.voxel_size_m;
  m.voxel_count = e.voxel_count;
  m.draco = dds::borrow_sequence<dds_sequence_octet>(std::span(e.bytes));
  writer_.write(m, e.stamp_ns);
}

void MapTilePublisher::round(bool flush) {
  std::lock_guard round_lock(round_mutex_);
  std::vector<fusion::TileKey> changed;
  stage_.with_map([&](fusion::ThermalVoxelMap& map) { changed = map.take_changed_tiles(); });
  schedule_.add_changed(changed, now_s());
  schedule_.begin_round();
  while (flush ? schedule_.front().has_value() : schedule_.round_open()) {
    const fusion::TileKey key = *schedule_.front();
    try {
      Encoded e = encode(key);
      if (!flush && !schedule_.may_send(e.bytes.size())) {
        held_ = std::move(e);  // over this round's budget: it leads the next round
        break;
      }
      write(e);
      schedule_.sent(key, e.bytes.size(), now_s());
      ++tiles_written_;
      bytes_written_ += e.bytes.size();
    } catch (const std::exception& e) {
      schedule_.drop(key);  // it comes back when it changes again, rather than block the queue
      if (write_errors_++ == 0) spdlog::warn("map tiles: {} (further errors are only counted)", e.what());
    }
  }
  std::lock_guard lock(counters_mutex_);
  counters_ = schedule_.counters(now_s());
}

}  // namespace thermolio::daemon
