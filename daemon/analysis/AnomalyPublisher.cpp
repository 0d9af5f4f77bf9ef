#include "daemon/analysis/AnomalyPublisher.hpp"

#include <spdlog/spdlog.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "common/anomaly/AnomalyDetector.hpp"
#include "common/dds/Message.hpp"
#include "common/util/ThreadPriority.hpp"

namespace thermolio::daemon {

namespace {

thermolio_msg_AnomalyKind kind_of(anomaly::AnomalyKind k) {
  switch (k) {
    case anomaly::AnomalyKind::kMoisture: return thermolio_msg_ANOMALY_MOISTURE;
    case anomaly::AnomalyKind::kCrack: return thermolio_msg_ANOMALY_CRACK;
    case anomaly::AnomalyKind::kDelamination: return thermolio_msg_ANOMALY_DELAMINATION;
    case anomaly::AnomalyKind::kThermalBridge: return thermolio_msg_ANOMALY_THERMAL_BRIDGE;
    case anomaly::AnomalyKind::kUnknown: break;
  }
  return thermolio_msg_ANOMALY_UNKNOWN;
}

thermolio_msg_Vector3 vector3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

AnomalyPublisher::AnomalyPublisher(dds::Participant& participant, std::string device_id, std::string session_id,
                                   FusionStage& stage, AnomalyPublisherConfig config)
    : device_id_(std::move(device_id)),
      session_id_(std::move(session_id)),
      stage_(stage),
      config_(std::move(config)),
      writer_(participant),
      thread_([this] { loop(); }) {}

AnomalyPublisher::~AnomalyPublisher() { stop(); }

void AnomalyPublisher::stop() {
  {
    std::lock_guard lock(wake_mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void AnomalyPublisher::finish() {
  stop();
  examine(true);
  const AnomalyPublisherCounters c = counters();
  spdlog::info("anomaly: {} examinations, {} anomalies tracked, {} samples written ({} errors); the last, of {} "
               "voxels ({} changed), took {:.3f} s, the longest {:.3f} s",
               c.examinations, c.tracked, c.anomalies_written, c.write_errors, static_cast<std::size_t>(c.last_voxels),
               static_cast<std::size_t>(c.last_changed_voxels), c.last_examination_s, c.max_examination_s);
}

AnomalyPublisherCounters AnomalyPublisher::counters() const {
  std::lock_guard lock(counters_mutex_);
  return counters_;
}

void AnomalyPublisher::loop() {
  if (!util::lower_this_thread_priority(config_.thread_nice))
    spdlog::debug("anomaly: could not lower the thread's priority");
  const auto interval = std::chrono::duration<double>(config_.interval_s);
  while (true) {
    {
      std::unique_lock lock(wake_mutex_);
      if (wake_.wait_for(lock, interval, [this] { return stopping_; })) return;
    }
    try {
      examine(false);
    } catch (const std::exception& e) {
      spdlog::error("anomaly: examination failed: {}", e.what());
    }
  }
}

// A voxel's identity in its tile: its cell at its own level (the map keys voxels so; a record's mean position
// lies in its cell), packed with 21 bits an axis (+-1 M cells) and the level.
std::uint64_t AnomalyPublisher::voxel_id(const fusion::VoxelRecord& r, double map_voxel_size_m) {
  const double size_m = r.voxel_size_m > 0 ? r.voxel_size_m : map_voxel_size_m;
  const auto axis = [&](float x) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(double(x) / size_m))) & 0x1FFFFFu;
  };
  const std::uint64_t fine = size_m < map_voxel_size_m ? 1 : 0;
  return (axis(r.position_m.x()) << 43) | (axis(r.position_m.y()) << 22) | (axis(r.position_m.z()) << 1) | fine;
}

void AnomalyPublisher::examine(bool all) {
  std::lock_guard examine_lock(examine_mutex_);
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_s();
  struct ChangedTile {
    fusion::TileKey key;
    std::int64_t examined_stamp_ns;  // the tile's newest stamp at the previous examination
    std::vector<fusion::VoxelRecord> voxels;
  };
  std::vector<ChangedTile> changed;
  double voxel_size_m = 0.02;
  std::int64_t latest_stamp_ns = 0;  // data time (a replay's, not the wall clock's): when it was seen
  // The voxels of the tiles with new observations (their latest stamp moved) or otherwise changed (their
  // revision moved: a cleared map empties tiles without new stamps), copied under the map's lock.
  stage_.read_map([&](const fusion::ThermalVoxelMap& map) {
    voxel_size_m = map.config().voxel_size_m;
    for (const fusion::TileKey& key : map.tiles()) {
      const std::int64_t stamp = map.tile_stamp_ns(key);
      const std::uint64_t revision = map.tile_revision(key);
      auto [it, inserted] = seen_tiles_.try_emplace(key, SeenTile{std::numeric_limits<std::int64_t>::min(), 0});
      if (all || inserted || stamp > it->second.stamp_ns || revision != it->second.revision) {
        changed.push_back({key, it->second.stamp_ns, map.tile_voxels(key)});
        latest_stamp_ns = std::max(latest_stamp_ns, stamp);
        it->second = {stamp, revision};
      }
    }
  });
  const auto t1 = std::chrono::steady_clock::now();
  if (changed.empty()) return;
  if (!detector_) detector_.emplace(config_.detection, voxel_size_m);
  // Each voxel of those tiles keeps its detector index across examinations; the detector ignores the ones
  // that did not change and forgets the ones that went.
  std::size_t records = 0;
  for (ChangedTile& tile : changed) {
    records += tile.voxels.size();
    std::unordered_map<std::uint64_t, std::uint32_t>& held = tile_indices_[tile.key];
    const auto new_index = [&] {
      if (free_indices_.empty()) return next_index_++;
      const std::uint32_t index = free_indices_.back();
      free_indices_.pop_back();
      return index;
    };
    // Usually only voxels are added and observed again: those last observed after the previous
    // examination are looked up, the rest are held already. Anything else (voxels gone: the map was
    // cleared; two records of one cell; an observation older than that examination) shows in the count.
    if (!all && tile.voxels.size() >= held.size()) {
      for (const fusion::VoxelRecord& r : tile.voxels) {
        if (r.last_ns <= tile.examined_stamp_ns) continue;
        const auto [it, inserted] = held.try_emplace(voxel_id(r, voxel_size_m), 0);
        if (inserted) it->second = new_index();
        detector_->set(it->second, anomaly::surface_voxel(r));
      }
      if (held.size() == tile.voxels.size()) continue;
    }
    std::unordered_map<std::uint64_t, std::uint32_t> now;
    now.reserve(tile.voxels.size());
    for (const fusion::VoxelRecord& r : tile.voxels) {
      std::uint64_t id = voxel_id(r, voxel_size_m);
      while (now.count(id)) id = id * 0x9E3779B97F4A7C15ULL + 1;  // two records of one cell: rounding at its edge
      std::uint32_t index;
      if (const auto it = held.find(id); it != held.end()) {
        index = it->second;
        held.erase(it);
      } else {
        index = new_index();
      }
      now.emplace(id, index);
      detector_->set(index, anomaly::surface_voxel(r));
    }
    for (const auto& [id, index] : held) {
      detector_->erase(index);
      free_indices_.push_back(index);
    }
    held.swap(now);
  }
  const anomaly::ExaminationWork work = detector_->update();
  const auto t2 = std::chrono::steady_clock::now();
  const double cpu_s = thread_cpu_s() - cpu0;  // the thread is niced: on a busy rig its wall time is longer
  // The tracker matches what changed against what it holds there.
  anomaly::TrackerUpdate update;
  if (!detector_->changed_region().empty()) {
    update = tracker_.update(detector_->changed_region(), detector_->anomalies(), latest_stamp_ns);
    for (std::uint32_t id : update.changed)
      if (const anomaly::TrackedAnomaly* t = tracker_.find(id)) write(*t);
    for (std::uint32_t id : update.dropped) dispose(id);  // a viewer removes its marker
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  spdlog::debug("anomaly: {} tiles ({} voxels, {} changed) copied in {:.3f} s, examined in {:.3f} s (CPU {:.3f} s "
                "with the copy; {} cells refitted, {} backgrounds, {} voxels re-examined, {} re-clustered): {} "
                "anomalies changed, {} dropped, {} tracked",
                changed.size(), records, work.changed_voxels, std::chrono::duration<double>(t1 - t0).count(),
                std::chrono::duration<double>(t2 - t1).count(), cpu_s, work.refitted_cells, work.background_patches,
                work.reexamined_voxels, work.reclustered_voxels, update.changed.size(), update.dropped.size(),
                tracker_.tracked().size());
  std::lock_guard lock(counters_mutex_);
  ++counters_.examinations;
  counters_.tracked = tracker_.tracked().size();
  counters_.last_examination_s = seconds;
  counters_.last_voxels = static_cast<double>(detector_->voxel_count());
  counters_.last_changed_voxels = static_cast<double>(work.changed_voxels);
  counters_.max_examination_s = std::max(counters_.max_examination_s, seconds);
}

void AnomalyPublisher::dispose(std::uint32_t id) {
  // The instance's key is all a dispose needs: the anomaly is no longer found where the map changed.
  thermolio_msg_Anomaly m{};
  m.device_id = dds::borrow(device_id_);
  m.anomaly_id = id;
  m.session_id = dds::borrow(session_id_);
  writer_.dispose(m);
}

void AnomalyPublisher::write(const anomaly::TrackedAnomaly& t) {
  const anomaly::Anomaly& a = t.anomaly;
  thermolio_msg_Anomaly m{};
  m.device_id = dds::borrow(device_id_);
  m.anomaly_id = t.id;
  m.session_id = dds::borrow(session_id_);
  m.first_seen_ns = t.first_seen_ns;
  m.last_seen_ns = t.last_seen_ns;
  m.kind = kind_of(a.kind);
  m.centroid_m = vector3(a.centroid_m);
  m.extent_m = vector3(a.extent_m);
  m.area_m2 = a.area_m2;
  m.delta_temperature_c = a.delta_temperature_c;
  m.confidence = a.confidence;
  m.observations = t.observations;
  try {
    writer_.write(m);
    std::lock_guard lock(counters_mutex_);
    ++counters_.anomalies_written;
  } catch (const std::exception& e) {
    std::lock_guard lock(counters_mutex_);
    ++counters_.write_errors;
    spdlog::warn("anomaly: writing anomaly {}: {}", t.id, e.what());
  }
}

}  // namespace thermolio::daemon
