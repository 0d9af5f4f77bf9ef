#pragma once
// Publishes the LIO stage's results: thermolio/pose at a fixed rate (wall clock) from the stage's latest
// IMU-propagated state, and thermolio/cloud once per processed scan (the deskewed world-frame points,
// Draco-encoded by common/codec on this publisher's own thread, so encoding never holds up the estimator).
//
// A pose is written only when its stamp advanced: while no IMU arrives (acquisition stopped) the topic is
// silent and its 1 s deadline tells readers so. Scans wait in a bounded queue (drop-oldest, counted in
// Health as "lio/cloud"); a replay waits while it is backlogged.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "common/dds/Participant.hpp"
#include "common/dds/Writer.hpp"
#include "daemon/lio/LioPublisherConfig.hpp"
#include "daemon/lio/LioStage.hpp"
#include "daemon/pipeline/PublishQueue.hpp"

namespace thermolio::daemon {

class LioPublisher {
 public:
  // `stage` must outlive the publisher. Starts the pose thread (and the cloud thread when publish_cloud).
  LioPublisher(dds::Participant& participant, std::string device_id, const LioStage& stage,
               LioPublisherConfig config = {});
  ~LioPublisher();
  LioPublisher(const LioPublisher&) = delete;
  LioPublisher& operator=(const LioPublisher&) = delete;

  // The stage's scan callback hands its results here (any thread; never blocks).
  void push_scan(lio::ScanResult&& result);

  // Waits until every queued scan was encoded and written, at most timeout_s.
  bool drain(double timeout_s);
  bool backlogged() const;
  status::QueueStatus queue_health() const { return clouds_.health(); }
  uint64_t poses_written() const { return poses_written_.load(); }
  uint64_t clouds_written() const { return clouds_written_.load(); }
  uint64_t write_errors() const { return write_errors_.load(); }

  void stop();

 private:
  void pose_loop();
  void cloud_loop();
  void write_cloud(const lio::ScanResult& result);
  void count_error(const char* what, const std::exception& e);

  std::string device_id_;
  const LioStage& stage_;
  LioPublisherConfig config_;
  dds::Writer<thermolio_msg_Pose> pose_writer_;
  dds::Writer<thermolio_msg_Cloud> cloud_writer_;
  PublishQueue<lio::ScanResult> clouds_;
  std::atomic<uint64_t> poses_written_{0}, clouds_written_{0}, write_errors_{0};
  uint64_t cloud_sequence_ = 0;  // cloud thread only
  std::mutex stop_mutex_;
  std::condition_variable stop_cv_;
  std::atomic<bool> stop_{false};
  std::thread pose_thread_;
  std::thread cloud_thread_;
};

}  // namespace thermolio::daemon
