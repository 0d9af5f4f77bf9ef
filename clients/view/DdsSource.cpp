#include "clients/view/DdsSource.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "clients/view/Frame.hpp"
#include "common/dds/Message.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/WaitSet.hpp"

namespace thermolio::view {

struct DdsSource::Readers {
  explicit Readers(dds::Participant& p)
      : health(p), pose(p), cloud(p), tile(p), image(p), calibration(p), anomaly(p), waitset(p) {
    waitset.attach(health.read_condition(), 0);
    waitset.attach(pose.read_condition(), 1);
    waitset.attach(cloud.read_condition(), 2);
    waitset.attach(tile.read_condition(), 3);
    waitset.attach(image.read_condition(), 4);
    waitset.attach(calibration.read_condition(), 5);
    waitset.attach(anomaly.read_condition(), 6);
  }
  dds::Reader<thermolio_msg_Health> health;
  dds::Reader<thermolio_msg_Pose> pose;
  dds::Reader<thermolio_msg_Cloud> cloud;
  dds::Reader<thermolio_msg_MapTile> tile;
  dds::Reader<thermolio_msg_ThermalImage> image;
  dds::Reader<thermolio_msg_Calibration> calibration;
  dds::Reader<thermolio_msg_Anomaly> anomaly;
  dds::WaitSet waitset;
};

DdsSource::DdsSource(dds::Participant& participant, Hub& hub)
    : hub_(hub), readers_(std::make_unique<Readers>(participant)) {
  thread_ = std::thread([this] { loop(); });
}

DdsSource::~DdsSource() { stop(); }

void DdsSource::stop() {
  stop_ = true;
  if (readers_) readers_->waitset.wake();
  if (thread_.joinable()) thread_.join();
}

void DdsSource::loop() {
  Readers& r = *readers_;
  auto next_tick = std::chrono::steady_clock::now();
  const auto stamps = [](const dds::SampleMeta& meta) { return Stamps{meta.source_time_ns, realtime_ns()}; };
  while (!stop_) {
    try {
      r.waitset.wait(std::chrono::milliseconds(250));
      for (const auto& s : r.health.take_reusing(16)) {
        if (s.meta.valid_data) {
          hub_.on_health(*s.sample, r.health.participant_of(s.meta).value_or(dds_guid_t{}), stamps(s.meta));
        } else if (s.meta.instance_state != DDS_IST_ALIVE) {
          hub_.on_rig_lost(std::string(dds::view(s.sample->device_id)));
        }
      }
      for (const auto& s : r.pose.take_reusing(64))
        if (s.meta.valid_data) hub_.on_pose(*s.sample, stamps(s.meta));
      for (const auto& s : r.cloud.take_reusing(8))
        if (s.meta.valid_data) hub_.on_cloud(*s.sample, stamps(s.meta));
      for (const auto& s : r.tile.take_reusing(256))
        if (s.meta.valid_data) hub_.on_tile(*s.sample, stamps(s.meta));
      for (const auto& s : r.image.take_reusing(8))
        if (s.meta.valid_data) hub_.on_thermal_image(*s.sample, stamps(s.meta));
      for (const auto& s : r.calibration.take_reusing(8))
        if (s.meta.valid_data) hub_.on_calibration(*s.sample);
      for (const auto& s : r.anomaly.take_reusing(64))
        if (s.meta.valid_data) {
          hub_.on_anomaly(*s.sample);
        } else if (s.meta.instance_state == DDS_IST_NOT_ALIVE_DISPOSED) {
          hub_.on_anomaly_removed(std::string(dds::view(s.sample->device_id)), s.sample->anomaly_id);
        }
    } catch (const std::exception& e) {
      // A reader error is not worth losing the viewer for: say it, wait a little, go on.
      spdlog::warn("view: DDS: {}", e.what());
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    if (const auto now = std::chrono::steady_clock::now(); now >= next_tick) {
      hub_.tick();
      next_tick = now + std::chrono::seconds(1);
    }
  }
}

}  // namespace thermolio::view
