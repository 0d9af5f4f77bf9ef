#pragma once
// Live thermal anomalies (issue 13 §5, §8): every anomaly.interval_s this thread looks at which map tiles have
// new observations (their latest stamp moved), copies those tiles' voxels under the fusion stage's map lock,
// and hands them to one common/anomaly IncrementalAnomalyDetector that holds the whole map: it re-examines
// only what the changed voxels affect, and its result equals a full examination of the map as copied. The
// cost of an examination follows the voxels observed since the last one (the camera's footprint over
// interval_s, and 2 m around it: the backgrounds' reach), not the map's size. AnomalyTracker gives each
// anomaly a stable id across examinations (matched in the region where anomalies changed), and every new or
// re-measured one is written to thermolio/anomaly (reliable, transient local: a viewer that joins late gets
// the current set). finish() examines once more whatever changed since. The thread runs at a raised
// niceness so the LIO and the fusion come first on a loaded rig.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "common/anomaly/AnomalyDetector.hpp"
#include "common/anomaly/AnomalyTracker.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/Writer.hpp"
#include "daemon/analysis/AnomalyPublisherConfig.hpp"
#include "daemon/fusion/FusionStage.hpp"

namespace thermolio::daemon {

struct AnomalyPublisherCounters {
  std::uint64_t examinations = 0, anomalies_written = 0, write_errors = 0;
  std::size_t tracked = 0;
  double last_examination_s = 0, max_examination_s = 0;
  double last_voxels = 0, last_changed_voxels = 0;  // voxels held by the last examination, and changed in it
};

class AnomalyPublisher {
 public:
  // `stage` must outlive the publisher. Starts the thread.
  AnomalyPublisher(dds::Participant& participant, std::string device_id, std::string session_id, FusionStage& stage,
                   AnomalyPublisherConfig config);
  ~AnomalyPublisher();
  AnomalyPublisher(const AnomalyPublisher&) = delete;
  AnomalyPublisher& operator=(const AnomalyPublisher&) = delete;

  // Stops the periodic examinations, examines the whole map on the caller's thread and writes the result.
  void finish();
  void stop();
  AnomalyPublisherCounters counters() const;

 private:
  void loop();
  // Examines the tiles changed since the last call (all: every tile) and publishes.
  void examine(bool all);
  static std::uint64_t voxel_id(const fusion::VoxelRecord& r, double map_voxel_size_m);
  void write(const anomaly::TrackedAnomaly& t);
  void dispose(std::uint32_t id);

  std::string device_id_, session_id_;
  FusionStage& stage_;
  AnomalyPublisherConfig config_;
  dds::Writer<thermolio_msg_Anomaly> writer_;
  std::mutex examine_mutex_;  // one examination at a time; guards what follows up to counters_mutex_
  anomaly::AnomalyTracker tracker_;
  struct SeenTile {
    std::int64_t stamp_ns;  // newest observation stamp examined
    std::uint64_t revision;
  };
  std::map<fusion::TileKey, SeenTile> seen_tiles_;
  std::optional<anomaly::IncrementalAnomalyDetector> detector_;  // from the first examination (voxel size)
  // Per tile, the detector index of each of its voxels (by voxel_id); indices of voxels gone are reused.
  std::map<fusion::TileKey, std::unordered_map<std::uint64_t, std::uint32_t>> tile_indices_;
  std::vector<std::uint32_t> free_indices_;
  std::uint32_t next_index_ = 0;
  mutable std::mutex counters_mutex_;
  AnomalyPublisherCounters counters_;
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace thermolio::daemon
