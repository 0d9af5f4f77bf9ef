#pragma once
// Publishes the thermal camera's frames as previews on thermolio/thermal_image (issue 12): the frames
// preview::PreviewSchedule admits (preview.rate_hz of wall time) are copied from the camera callback
// into a small queue (drop-oldest, Health queue "preview/frames"); this publisher's own thread converts
// each to degrees Celsius through the rig's radiometric model in force and the fusion's surface correction
// (radiometry::temperature_image), draws and encodes it (preview::encode_preview: PNG or JPEG with its
// temperature range) and writes one ThermalImage, stamped with the frame's exposure. The camera thread never
// waits for more than the queue's lock; nothing here holds up the fusion or the replay.
//
// Tapped at the camera (SensorHub), not in the fusion: a preview is wanted whenever a camera runs (the LIO
// off, at a blackbody bench), and a frame the fusion holds for its scans would come late.
// Thread-safety: offer() from the camera thread (one at a time); the rest from any thread.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/Participant.hpp"
#include "common/dds/Writer.hpp"
#include "common/preview/PreviewSchedule.hpp"
#include "common/radiometry/RadiometricParameters.hpp"
#include "common/status/HealthSnapshot.hpp"
#include "daemon/drivers/SensorDriver.hpp"
#include "daemon/pipeline/PublishQueue.hpp"
#include "daemon/preview/ThermalPreviewPublisherConfig.hpp"

namespace thermolio::radiometry {
class RadiometricModel;
}

namespace thermolio::daemon {

class ThermalPreviewPublisher {
 public:
  // Validates the config and builds the model (std::invalid_argument naming the key or the radiometry's
  // field); starts the thread.
  ThermalPreviewPublisher(dds::Participant& participant, std::string device_id,
                          ThermalPreviewPublisherConfig config,
                          const radiometry::RadiometricParameters& radiometry);
  ~ThermalPreviewPublisher();
  ThermalPreviewPublisher(const ThermalPreviewPublisher&) = delete;
  ThermalPreviewPublisher& operator=(const ThermalPreviewPublisher&) = delete;

  // The camera callback: copies the frame's pixels when a preview is due, else returns at once.
  void offer(const drivers::ThermalFrame& frame);
  // Frames offered from now on are converted with this radiometry (a calibration change). The model is built
  // here: a bad one throws std::invalid_argument and the one in use stays.
  void set_radiometry(const radiometry::RadiometricParameters& radiometry);

  bool drain(double timeout_s) { return queue_.drain(timeout_s); }
  status::QueueStatus queue_health() const { return queue_.health(); }
  uint64_t images_written() const { return written_.load(); }
  uint64_t write_errors() const { return errors_.load(); }
  // Stops the thread (idempotent); frames still queued are not published.
  void stop();

 private:
  struct Job {
    int64_t stamp_ns = 0;
    uint64_t frame_number = 0;
    uint32_t width = 0, height = 0;
    std::vector<uint16_t> dn;
    std::shared_ptr<const radiometry::RadiometricModel> model;
  };
  void write(const Job& job);

  std::string device_id_;
  ThermalPreviewPublisherConfig config_;
  dds::Writer<thermolio_msg_ThermalImage> writer_;
  PublishQueue<Job> queue_;
  preview::PreviewSchedule schedule_;  // camera thread only
  mutable std::mutex model_mutex_;
  std::shared_ptr<const radiometry::RadiometricModel> model_;
  std::atomic<uint64_t> written_{0}, errors_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace thermolio::daemon
