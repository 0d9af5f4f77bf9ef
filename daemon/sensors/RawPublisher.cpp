#include "daemon/sensors/RawPublisher.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <stdexcept>

#include "common/dds/Error.hpp"
#include "common/recording/RawMessages.hpp"

namespace thermolio::daemon {

RawPublisher::RawPublisher(dds::Participant& participant, std::string device_id, const RawPublisherConfig& config)
    : device_id_(std::move(device_id)),
      lidar_writer_(participant),
      imu_writer_(participant),
      thermal_writer_(participant),
      lidar_("raw/lidar", config.lidar_queue_packets),
      imu_("raw/imu", config.imu_queue_samples),
      thermal_("raw/thermal", config.thermal_queue_frames),
      write_retry_limit_s_(config.write_retry_limit_s),
      thread_([this] { run(); }) {}

RawPublisher::~RawPublisher() {
  stop_ = true;
  wake();
  thread_.join();
}

void RawPublisher::wake() {
  {
    std::lock_guard lock(wake_mutex_);
    ++pending_wakes_;
  }
  wake_cv_.notify_one();
}

void RawPublisher::run() {
  while (true) {
    {
      std::unique_lock lock(wake_mutex_);
      wake_cv_.wait_for(lock, std::chrono::milliseconds(100), [&] { return stop_ || pending_wakes_ > 0; });
      pending_wakes_ = 0;
      busy_ = true;
    }
    // Round robin so a burst of packets cannot starve the frames, or the other way round.
    bool any = true;
    while (any) {
      any = false;
      if (auto s = lidar_.try_pop()) { write_lossless(*s); any = true; }
      if (auto s = imu_.try_pop()) { write_lossless(*s); any = true; }
      if (auto s = thermal_.try_pop()) { write_lossless(*s); any = true; }
    }
    busy_ = false;
    if (stop_) return;
  }
}

template <class Sample>
void RawPublisher::write_lossless(const Sample& s) {
  // Keep-all reliable writers block (up to the QoS max_blocking_time) while a reader is behind, then time
  // out: try again, so a slow reader slows this thread - and the drop-oldest queue in front of it absorbs
  // the overload, counted in Health - instead of losing the sample here. Give up only on other errors, on
  // shutdown, or after write_retry_limit_s.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(write_retry_limit_s_);
  while (true) {
    try {
      write(s);
      return;
    } catch (const dds::DdsError& e) {
      if (e.code() != DDS_RETCODE_TIMEOUT || stop_ || std::chrono::steady_clock::now() >= give_up) {
        if (write_errors_++ == 0) spdlog::warn("raw topics: {} (sample lost; further errors are only counted)", e.what());
        return;
      }
    } catch (const std::exception& e) {
      if (write_errors_++ == 0) spdlog::warn("raw topics: {} (sample lost; further errors are only counted)", e.what());
      return;
    }
  }
}

bool RawPublisher::drain(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (lidar_.empty() && imu_.empty() && thermal_.empty() && !busy_) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

void RawPublisher::wait_for_acks(double timeout_s) {
  try {
    lidar_writer_.wait_for_acks(timeout_s);
    imu_writer_.wait_for_acks(timeout_s);
    thermal_writer_.wait_for_acks(timeout_s);
  } catch (const std::exception& e) {
    spdlog::warn("raw topics: not every reader acknowledged: {}", e.what());
  }
}

bool RawPublisher::backlogged() const {
  for (const auto& q : queue_health()) {
    if (q.more_than_half_full()) return true;
  }
  return false;
}

std::vector<status::QueueStatus> RawPublisher::queue_health() const {
  return {lidar_.health(), imu_.health(), thermal_.health()};
}

void RawPublisher::write(const RawLidarSample& s) {
  lidar_writer_.write(recording::raw_lidar_message(device_id_, {s.stamp_ns, s.device_stamp_ns, s.receive_ns},
                                                   s.sensor_model, s.packet),
                      s.stamp_ns);
}

void RawPublisher::write(const RawImuSample& s) {
  imu_writer_.write(
      recording::raw_imu_message(device_id_, {s.stamp_ns, s.device_stamp_ns, s.receive_ns}, s.sample),
      s.stamp_ns);
}

void RawPublisher::write(const RawThermalSample& s) {
  thermal_writer_.write(
      recording::raw_thermal_message(device_id_, {s.host_stamp_ns, s.device_stamp_ns, s.host_receive_ns},
                                     s.frame_number, s.width, s.height, s.pixel_format, s.pixels),
      s.host_stamp_ns);
}

}  // namespace thermolio::daemon
