#pragma once
// Publishes the fusion stage's completed scans on thermolio/cloud (has_temperature when painted), Draco-
// encoded by common/codec on this publisher's own thread, so encoding never holds up the fusion. Scans wait
// in a bounded queue (drop-oldest, counted in Health as "fusion/cloud"); a replay waits while it is
// backlogged. The same message as the LIO publisher's cloud otherwise (frame, pose at the scan end, order).
#include <atomic>
#include <string>
#include <thread>

#include "common/codec/EncodeOptions.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/Writer.hpp"
#include "daemon/fusion/FusionStage.hpp"
#include "daemon/pipeline/PublishQueue.hpp"

namespace thermolio::daemon {

struct FusedCloudPublisherConfig {
  std::size_t queue_scans = 8;     // ~0.8 s of 10 Hz scans
  std::string frame_id = "world";  // the LIO world frame
  codec::EncodeOptions encoding = [] {
    codec::EncodeOptions o;
    o.keep_order = true;  // scans are in acquisition order (EncodeOptions.hpp)
    return o;
  }();
};

class FusedCloudPublisher {
 public:
  FusedCloudPublisher(dds::Participant& participant, std::string device_id,
                      FusedCloudPublisherConfig config = {});
  ~FusedCloudPublisher();
  FusedCloudPublisher(const FusedCloudPublisher&) = delete;
  FusedCloudPublisher& operator=(const FusedCloudPublisher&) = delete;

  // The fusion stage's cloud callback (any thread; never blocks).
  void push(FusedScan&& scan);
  bool drain(double timeout_s);
  bool backlogged() const;
  status::QueueStatus queue_health() const { return queue_.health(); }
  uint64_t clouds_written() const { return written_.load(); }
  uint64_t write_errors() const { return errors_.load(); }
  void stop();

 private:
  void loop();
  void write(const FusedScan& scan);

  std::string device_id_;
  FusedCloudPublisherConfig config_;
  dds::Writer<thermolio_msg_Cloud> writer_;
  PublishQueue<FusedScan> queue_;
  std::atomic<uint64_t> written_{0}, errors_{0};
  uint64_t sequence_ = 0;  // publisher thread only
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace thermolio::daemon
