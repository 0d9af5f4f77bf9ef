#include "daemon/analysis/AnomalyPublisher.hpp"

#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "common/anomaly/AnomalyDetector.hpp"
#include "common/dds/Message.hpp"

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
  spdlog::info("anomaly: {} examinations, {} anomalies tracked, {} samples written ({} errors); the last of {} "
               "voxels took {:.2f} s",
               c.examinations, c.tracked, c.anomalies_written, c.write_errors, static_cast<std::size_t>(c.last_voxels),
               c.last_examination_s);
}

AnomalyPublisherCounters AnomalyPublisher::counters() const {
  std::lock_guard lock(counters_mutex_);
  return counters_;
}

void AnomalyPublisher::loop() {
  // Linux: a thread's niceness is its own (setpriority on its thread id).
  if (setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), config_.thread_nice) != 0)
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

void AnomalyPublisher::examine(bool all) {
  std::lock_guard examine_lock(examine_mutex_);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<fusion::TileKey> changed;
  std::vector<anomaly::SurfaceVoxel> voxels;
  double tile_size_m = 4.0, voxel_size_m = 0.02;
  std::int64_t latest_stamp_ns = 0;  // data time (a replay's, not the wall clock's): when it was seen
  // Which tiles have new observations, then their voxels and their neighbours' (the background's reach).
  stage_.read_map([&](const fusion::ThermalVoxelMap& map) {
    tile_size_m = map.tile_size_m();
    voxel_size_m = map.config().voxel_size_m;
    for (const fusion::TileKey& key : map.tiles()) {
      const std::int64_t stamp = map.tile_stamp_ns(key);
      auto [it, inserted] = seen_stamps_.try_emplace(key, 0);
      if (all || stamp > it->second) {
        if (map.tile_voxel_count(key) > 0) changed.push_back(key);
        latest_stamp_ns = std::max(latest_stamp_ns, stamp);
        it->second = stamp;
      }
    }
    if (changed.empty()) return;
    const int reach = static_cast<int>(std::ceil(config_.detection.background_radius_m / tile_size_m));
    std::set<fusion::TileKey> wanted;
    for (const fusion::TileKey& k : changed)
      for (int dx = -reach; dx <= reach; ++dx)
        for (int dy = -reach; dy <= reach; ++dy)
          for (int dz = -reach; dz <= reach; ++dz) wanted.insert({k.ix + dx, k.iy + dy, k.iz + dz});
    for (const fusion::TileKey& k : wanted)
      for (const fusion::VoxelRecord& r : map.tile_voxels(k))
        voxels.push_back({r.position_m, r.temperature_c, r.temperature_std_c, r.observations,
                          r.observations > 0 ? r.weight_sum / float(r.observations) : 1.0f});
  });
  if (changed.empty()) return;
  const anomaly::DetectionResult result = anomaly::AnomalyDetector(config_.detection, voxel_size_m).detect(voxels);
  std::vector<Eigen::AlignedBox3d> region;
  for (const fusion::TileKey& k : changed) {
    const Eigen::Vector3d lo(k.ix * tile_size_m, k.iy * tile_size_m, k.iz * tile_size_m);
    region.emplace_back(lo, lo + Eigen::Vector3d::Constant(tile_size_m));
  }
  const anomaly::TrackerUpdate update = tracker_.update(region, result.anomalies, latest_stamp_ns);
  for (std::uint32_t id : update.changed)
    if (const anomaly::TrackedAnomaly* t = tracker_.find(id)) write(*t);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  spdlog::debug("anomaly: examined {} tiles ({} voxels) in {:.2f} s: {} anomalies there, {} dropped, {} tracked",
                changed.size(), voxels.size(), seconds, update.changed.size(), update.dropped.size(),
                tracker_.tracked().size());
  std::lock_guard lock(counters_mutex_);
  ++counters_.examinations;
  counters_.tracked = tracker_.tracked().size();
  counters_.last_examination_s = seconds;
  counters_.last_voxels = static_cast<double>(voxels.size());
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
