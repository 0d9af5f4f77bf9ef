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
  while (true) {
    std::optional<FusedScan> s = queue_.pop(std::chrono::milliseconds(100));
    if (!s) {
      if (stop_) return;
      continue;
    }
    write(*s);
    queue_.done();
  }
}

void FusedCloudPublisher::write(const FusedScan& scan) {
  try {
    if (scan.cloud.empty()) return;
    const codec::EncodedCloud encoded = codec::encode(scan.cloud, config_.encoding);
    thermolio_msg_Cloud m{};
    m.device_id = dds::borrow(device_id_);
    m.stamp_ns = scan.state.stamp_ns;
    m.sequence_number = sequence_++;
    m.frame_id = dds::borrow(config_.frame_id);
    m.body_to_world = transform_of(scan.state);
    m.point_count = static_cast<uint32_t>(scan.cloud.size());
    m.has_temperature = scan.cloud.has_temperature();
    m.has_point_time = scan.cloud.has_time();
    m.draco = dds::borrow_sequence<dds_sequence_octet>(std::span(encoded.bytes));
    writer_.write(m, scan.state.stamp_ns);
    ++written_;
  } catch (const std::exception& e) {
    if (errors_++ == 0) spdlog::warn("fusion: cloud: {} (further errors are only counted)", e.what());
  }
}

}  // namespace thermolio::daemon
