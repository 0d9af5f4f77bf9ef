#include "daemon/lio/LioPublisher.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "common/codec/ThermalCloudCodec.hpp"
#include "common/dds/Message.hpp"
#include "daemon/lio/LioMessages.hpp"

namespace thermolio::daemon {

LioPublisher::LioPublisher(dds::Participant& participant, std::string device_id, const LioStage& stage,
                           LioPublisherConfig config)
    : device_id_(std::move(device_id)),
      stage_(stage),
      config_(std::move(config)),
      pose_writer_(participant),
      cloud_writer_(participant),
      clouds_("lio/cloud", config_.cloud_queue_scans) {
  config_.validate();
  pose_thread_ = std::thread([this] { pose_loop(); });
  if (config_.publish_cloud) cloud_thread_ = std::thread([this] { cloud_loop(); });
}

LioPublisher::~LioPublisher() { stop(); }

void LioPublisher::stop() {
  {
    std::lock_guard lock(stop_mutex_);
    stop_ = true;
  }
  stop_cv_.notify_all();
  clouds_.close();
  if (pose_thread_.joinable()) pose_thread_.join();
  if (cloud_thread_.joinable()) cloud_thread_.join();
}

void LioPublisher::push_scan(lio::ScanResult&& result) {
  if (!config_.publish_cloud || stop_) return;
  clouds_.push(std::move(result));
}

bool LioPublisher::drain(double timeout_s) { return clouds_.drain(timeout_s); }

bool LioPublisher::backlogged() const { return clouds_.more_than_half_full(); }

void LioPublisher::count_error(const char* what, const std::exception& e) {
  if (write_errors_++ == 0) spdlog::warn("lio: {}: {} (further errors are only counted)", what, e.what());
}

void LioPublisher::pose_loop() {
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / config_.pose_rate_hz));
  auto next = std::chrono::steady_clock::now();
  int64_t last_stamp_ns = 0;
  uint64_t sequence = 0;
  while (true) {
    {
      std::unique_lock lock(stop_mutex_);
      if (stop_cv_.wait_until(lock, next, [this] { return stop_.load(); })) return;
    }
    // Fixed-rate ticks; after a stall (a suspended process) start again from now rather than catch up.
    next += period;
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now + period;
    const LioSnapshot snap = stage_.latest();
    if (!snap.valid || snap.state.stamp_ns <= last_stamp_ns) continue;
    last_stamp_ns = snap.state.stamp_ns;
    try {
      pose_writer_.write(pose_message(snap.state, device_id_, config_.frame_id, sequence++), snap.state.stamp_ns);
      ++poses_written_;
    } catch (const std::exception& e) {
      count_error("pose", e);
    }
  }
}

void LioPublisher::cloud_loop() {
  clouds_.serve(stop_, [this](const lio::ScanResult& result) { write_cloud(result); });
}

void LioPublisher::write_cloud(const lio::ScanResult& result) {
  try {
    const codec::ThermalCloud cloud = cloud_of(result);
    if (cloud.empty()) return;  // nothing to show (a scan whose points were all refused)
    const codec::EncodedCloud encoded = codec::encode(cloud, config_.cloud_encoding);
    // No temperature: cloud_of gives none (the fusion stage paints it).
    cloud_writer_.write(
        cloud_message(result.state, cloud, encoded.bytes, device_id_, config_.frame_id, cloud_sequence_++),
        result.state.stamp_ns);
    ++clouds_written_;
  } catch (const std::exception& e) {
    count_error("cloud", e);
  }
}

}  // namespace thermolio::daemon
