#pragma once
// Live thermal anomalies (issue 13 §5): every anomaly.interval_s this thread looks at which map tiles have
// new observations (their latest stamp moved), copies the voxels of those tiles and of their neighbours
// (each voxel's background reaches background_radius_m beyond its tile) under the fusion stage's map lock,
// runs common/anomaly's detector on them, and keeps what it finds in the changed tiles; AnomalyTracker gives
// each anomaly a stable id across examinations, and every new or re-measured one is written to
// thermolio/anomaly (reliable, transient local: a viewer that joins late gets the current set). finish()
// examines the whole map once more. The thread runs at a raised niceness so the LIO and the fusion come
// first on a loaded rig.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/anomaly/AnomalyTracker.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/Writer.hpp"
#include "daemon/analysis/AnomalyPublisherConfig.hpp"
#include "daemon/fusion/FusionStage.hpp"

namespace thermolio::daemon {

struct AnomalyPublisherCounters {
  std::uint64_t examinations = 0, anomalies_written = 0, write_errors = 0;
  std::size_t tracked = 0;
  double last_examination_s = 0, last_voxels = 0;  // duration and input size of the last examination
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
  void write(const anomaly::TrackedAnomaly& t);

  std::string device_id_, session_id_;
  FusionStage& stage_;
  AnomalyPublisherConfig config_;
  dds::Writer<thermolio_msg_Anomaly> writer_;
  std::mutex examine_mutex_;  // one examination at a time; guards tracker_ and seen_stamps_
  anomaly::AnomalyTracker tracker_;
  std::map<fusion::TileKey, std::int64_t> seen_stamps_;  // newest observation stamp examined, per tile
  mutable std::mutex counters_mutex_;
  AnomalyPublisherCounters counters_;
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace thermolio::daemon
