#pragma once
// Publishes the sensor streams on thermolio/raw/{lidar,imu,thermal} from its own thread, fed through
// bounded queues so that DDS (a slow reliable reader, a full writer cache) never holds up a driver.
#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "common/dds/Participant.hpp"
#include "common/dds/Writer.hpp"
#include "daemon/pipeline/BoundedQueue.hpp"
#include "daemon/sensors/RawSamples.hpp"

namespace thermolio::daemon {

struct RawPublisherConfig {
  // Queue capacities: ~2 s of Avia packets (240 000 pts/s in 96-point type-2 packets = 2500 packets/s),
  // 2 s of IMU at 200 Hz, and a few thermal frames (640x512x2 bytes each).
  size_t lidar_queue_packets = 5000;
  size_t imu_queue_samples = 400;
  size_t thermal_queue_frames = 8;
  // A sample a reader holds up is retried this long before it is counted as lost.
  double write_retry_limit_s = 10.0;
};

class RawPublisher {
 public:
  RawPublisher(dds::Participant& participant, std::string device_id, const RawPublisherConfig& config = {});
  ~RawPublisher();
  RawPublisher(const RawPublisher&) = delete;
  RawPublisher& operator=(const RawPublisher&) = delete;

  void push(RawLidarSample sample) { lidar_.push(std::move(sample)); wake(); }
  void push(RawImuSample sample) { imu_.push(std::move(sample)); wake(); }
  void push(RawThermalSample frame) { thermal_.push(std::move(frame)); wake(); }

  // Waits until everything queued so far was written (replay and tests), at most timeout_s.
  bool drain(double timeout_s);

  // Waits until every matched reliable reader acknowledged what was written (before exiting).
  void wait_for_acks(double timeout_s);

  std::vector<status::QueueStatus> queue_health() const;
  // A queue is more than half full (a source that can wait, like a replay, should).
  bool backlogged() const;
  uint64_t write_errors() const { return write_errors_.load(); }

 private:
  void wake();
  void run();
  template <class Sample>
  void write_lossless(const Sample& s);
  void write(const RawLidarSample& s);
  void write(const RawImuSample& s);
  void write(const RawThermalSample& s);

  std::string device_id_;
  dds::Writer<thermolio_msg_RawLidarPacket> lidar_writer_;
  dds::Writer<thermolio_msg_RawImu> imu_writer_;
  dds::Writer<thermolio_msg_RawThermalFrame> thermal_writer_;
  BoundedQueue<RawLidarSample> lidar_;
  BoundedQueue<RawImuSample> imu_;
  BoundedQueue<RawThermalSample> thermal_;
  std::mutex wake_mutex_;
  std::condition_variable wake_cv_;
  std::atomic<uint64_t> pending_wakes_{0};
  std::atomic<bool> busy_{false};
  std::atomic<uint64_t> write_errors_{0};
  double write_retry_limit_s_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace thermolio::daemon
