#include "daemon/sensors/SensorHub.hpp"

#include "daemon/calib/OnlineRefinementStage.hpp"
#include "daemon/fusion/FusionStage.hpp"
#include "daemon/lio/LioStage.hpp"
#include "daemon/preview/ThermalPreviewPublisher.hpp"
#include "daemon/sensors/RawPublisher.hpp"
#include "daemon/sensors/RawSamples.hpp"

namespace thermolio::daemon {

SensorHub::SensorHub(RawPublisher* raw, LioStage* lio, FusionStage* fusion, ThermalPreviewPublisher* preview,
                     OnlineRefinementStage* online_calibration)
    : raw_(raw), lio_(lio), fusion_(fusion), preview_(preview), online_calibration_(online_calibration) {}

SensorHub::~SensorHub() { stop(); }

drivers::LidarCallbacks SensorHub::lidar_callbacks() {
  drivers::LidarCallbacks callbacks;
  callbacks.on_points = [this](const drivers::LidarPacket& packet) {
    ++lidar_packets_;
    if (raw_) raw_->push(copy_of(packet));
    if (lio_ && packet.parsed) {
      if (packet.host_stamp_mapped) {
        lio_->push_lidar(packet.host_stamp_ns, *packet.parsed);
      } else {
        ++lio_unmapped_;
      }
    }
  };
  callbacks.on_imu = [this](const drivers::ImuReading& reading) {
    ++imu_samples_;
    if (raw_) raw_->push(copy_of(reading));
    if (lio_) {
      if (reading.host_stamp_mapped) {
        lio_->push_imu(reading.host_stamp_ns, reading.sample);
      } else {
        ++lio_unmapped_;
      }
    }
  };
  return callbacks;
}

drivers::ThermalCallback SensorHub::thermal_callback() {
  return [this](drivers::ThermalFrame&& frame) {
    ++thermal_frames_;
    if (preview_) preview_->offer(frame);  // copies the pixels only when a preview is due
    if (online_calibration_) online_calibration_->push_frame(frame);  // copies only a keyframe (every ~2 s)
    // Both take the frame: the fusion gets a copy when the raw topic needs it too.
    if (fusion_) fusion_->push_frame(raw_ ? drivers::ThermalFrame(frame) : std::move(frame));
    if (raw_) raw_->push(std::move(frame));
  };
}

void SensorHub::add(std::unique_ptr<drivers::SensorDriver> driver) {
  std::lock_guard lock(mutex_);
  drivers_.push_back(std::move(driver));
}

void SensorHub::add_not_configured(std::string name, std::string detail) {
  status::SensorStatus s;
  s.name = std::move(name);
  s.detail = std::move(detail);
  std::lock_guard lock(mutex_);
  not_configured_.push_back(std::move(s));
}

void SensorHub::start() {
  std::lock_guard lock(mutex_);
  if (running_) return;
  size_t started = 0;
  try {
    for (; started < drivers_.size(); ++started) drivers_[started]->start();
  } catch (...) {
    while (started > 0) drivers_[--started]->stop();
    throw;
  }
  running_ = true;
}

void SensorHub::stop() {
  std::lock_guard lock(mutex_);
  if (!running_) return;
  for (auto& d : drivers_) d->stop();
  running_ = false;
}

void SensorHub::update_rates(int64_t now_mono_ns) {
  std::lock_guard lock(mutex_);
  for (const auto& d : drivers_) {
    for (const auto& s : d->status()) {
      RateWindow& w = rates_[s.name];
      if (w.at_mono_ns > 0 && now_mono_ns > w.at_mono_ns && s.received >= w.received) {
        w.rate_hz = double(s.received - w.received) * 1e9 / double(now_mono_ns - w.at_mono_ns);
      } else {
        w.rate_hz = 0;  // first window, or the driver restarted its counters
      }
      w.received = s.received;
      w.at_mono_ns = now_mono_ns;
    }
  }
}

std::vector<status::SensorStatus> SensorHub::status() const {
  std::lock_guard lock(mutex_);
  std::vector<status::SensorStatus> out;
  for (const auto& d : drivers_) {
    for (auto s : d->status()) {
      const auto it = rates_.find(s.name);
      s.rate_hz = it == rates_.end() ? 0.0 : it->second.rate_hz;
      out.push_back(std::move(s));
    }
  }
  out.insert(out.end(), not_configured_.begin(), not_configured_.end());
  return out;
}

}  // namespace thermolio::daemon
