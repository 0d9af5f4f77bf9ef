#include "daemon/fusion/FusedCloudPublisher.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "common/codec/ThermalCloudCodec.hpp"
#include "common/dds/Message.hpp"
#include "daemon/lio/LioMessages.hpp"

namespace thermolio::daemon {

FusedCloudPublisher::FusedCloudPublisher(dds::Participant& participant, std::string device_id,
                                         FusedCloudPublisherConfig config)
    : device_id_(std::move(device_id)),
      config_(std::move(config)),
      writer_(participant),
      queue_("fusion/cloud", config_.queue_scans) {
  thread_ = std::thread([this] { loop(); });
}

FusedCloudPublisher::~FusedCloudPublisher() { stop(); }

void FusedCloudPublisher::stop() {
  stop_ = true;
  queue_.close();
  if (thread_.joinable()) thread_.join();
}

void FusedCloudPublisher::push(FusedScan&& scan) {
  if (stop_) return;
  queue_.push(std::move(scan));
}

bool FusedCloudPublisher::drain(double timeout_s) { return queue_.drain(timeout_s); }

bool FusedCloudPublisher::backlogged() const { return queue_.more_than_half_full(); }

void FusedCloudPublisher::loop() {
  queue_.serve(stop_, [this](const FusedScan& scan) { write(scan); });
}

void FusedCloudPublisher::write(const FusedScan& scan) {
  try {
    if (scan.cloud.empty()) return;
    const codec::EncodedCloud encoded = codec::encode(scan.cloud, config_.encoding);
    writer_.write(
        cloud_message(scan.state, scan.cloud, encoded.bytes, device_id_, config_.frame_id, sequence_++),
        scan.state.stamp_ns);
    ++written_;
  } catch (const std::exception& e) {
    if (errors_++ == 0) spdlog::warn("fusion: cloud: {} (further errors are only counted)", e.what());
  }
}

}  // namespace thermolio::daemon
