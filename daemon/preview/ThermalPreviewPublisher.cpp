#include "daemon/preview/ThermalPreviewPublisher.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

#include "common/dds/Message.hpp"
#include "common/preview/ThermalPreview.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "common/util/Time.hpp"

namespace thermolio::daemon {

namespace {

std::shared_ptr<const radiometry::RadiometricModel> model_of(const radiometry::RadiometricParameters& p) {
  try {
    return std::make_shared<const radiometry::RadiometricModel>(p);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("preview: the rig's camera.radiometry: ") + e.what());
  }
}

}  // namespace

ThermalPreviewPublisher::ThermalPreviewPublisher(dds::Participant& participant, std::string device_id,
                                                 ThermalPreviewPublisherConfig config,
                                                 const radiometry::RadiometricParameters& radiometry)
    : device_id_(std::move(device_id)),
      config_(std::move(config)),
      writer_(participant),
      queue_("preview/frames", config_.queue_frames),
      schedule_(config_.rate_hz) {
  config_.validate();  // config::KeyRefused (an invalid_argument) naming preview.<key>
  model_ = model_of(radiometry);
  thread_ = std::thread([this] { queue_.serve(stop_, [this](const Job& job) { write(job); }); });
}

ThermalPreviewPublisher::~ThermalPreviewPublisher() { stop(); }

void ThermalPreviewPublisher::stop() {
  stop_ = true;
  queue_.close();
  if (thread_.joinable()) thread_.join();
}

void ThermalPreviewPublisher::offer(const drivers::ThermalFrame& frame) {
  if (stop_ || !schedule_.admit(util::monotonic_ns())) return;
  Job job;
  job.stamp_ns = frame.host_stamp_ns;
  job.frame_number = frame.frame_number;
  job.width = frame.width;
  job.height = frame.height;
  job.dn = frame.pixels;
  {
    std::lock_guard lock(model_mutex_);
    job.model = model_;
  }
  queue_.push(std::move(job));
}

void ThermalPreviewPublisher::set_radiometry(const radiometry::RadiometricParameters& radiometry) {
  std::shared_ptr<const radiometry::RadiometricModel> next = model_of(radiometry);
  std::lock_guard lock(model_mutex_);
  model_ = std::move(next);
}

void ThermalPreviewPublisher::write(const Job& job) {
  try {
    const radiometry::TemperatureImage celsius = radiometry::temperature_image(
        job.dn, static_cast<int>(job.width), static_cast<int>(job.height), *job.model, config_.correction);
    const preview::EncodedPreview image = preview::encode_preview(celsius, config_.image);
    thermolio_msg_ThermalImage m{};
    m.device_id = dds::borrow(device_id_);
    m.stamp_ns = job.stamp_ns;
    m.frame_number = job.frame_number;
    m.width = static_cast<uint32_t>(image.width_px);
    m.height = static_cast<uint32_t>(image.height_px);
    m.encoding = dds::borrow(image.encoding);
    m.min_temperature_c = image.range.min_temperature_c;
    m.max_temperature_c = image.range.max_temperature_c;
    m.data = dds::borrow_sequence<dds_sequence_octet>(std::span(image.bytes));
    writer_.write(m, job.stamp_ns);
    ++written_;
  } catch (const std::exception& e) {
    if (errors_++ == 0)
      spdlog::warn("preview: frame {}: {} (further errors are only counted)", job.frame_number, e.what());
  }
}

}  // namespace thermolio::daemon
