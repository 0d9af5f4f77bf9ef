#pragma once
// A GigE Vision thermal camera through Aravis 0.8: finds the camera (by serial number, IP address or device
// id), configures pixel format, frame rate and region, streams into a pool of buffers, and delivers each
// complete frame through the ThermalCallback on the driver's thread with its device timestamp and the host
// time mapped through a ClockSync.
//
// Link states (Health): SEARCHING until the camera is found; CONNECTING while it is configured;
// CONNECTED after acquisition started until the first frame; STREAMING; STALLED when no complete frame came
// for stall_timeout_s; LOST after lost_timeout_s without frames or when Aravis reports the control channel
// lost (heartbeat failed), and while searching for it again; ERROR while the camera refuses the
// configuration (e.g. does not offer the pixel format), retried every reconnect_period_s.
// Counters: received = complete frames delivered; dropped = incomplete buffers (missing packets, timeouts)
// + frames missing from the block id sequence (never got a buffer: lost leader, pool exhausted);
// malformed = complete buffers that are not a usable image (wrong format or size); reconnects = streams
// started again after a loss.
//
// Stamps (see SensorDriver.hpp): device_stamp_ns is the GVSP leader timestamp in ns (Aravis converts ticks
// with the camera's tick frequency); host_receive_ns is Aravis's system timestamp of the buffer (host
// CLOCK_REALTIME when its stream thread took the frame's first packet).
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "daemon/drivers/SensorDriver.hpp"
#include "daemon/drivers/camera/AravisCameraConfig.hpp"

namespace thermolio::drivers::camera {

class AravisCamera final : public SensorDriver {
 public:
  // Throws std::invalid_argument (see validate()) or when on_frame is empty.
  AravisCamera(AravisCameraConfig config, ThermalCallback on_frame);
  ~AravisCamera() override;
  AravisCamera(const AravisCamera&) = delete;
  AravisCamera& operator=(const AravisCamera&) = delete;

  void start() override;
  void stop() override;
  // One entry, named config.name. Callable from any thread.
  std::vector<SensorLinkStatus> status() const override;

  const AravisCameraConfig& config() const { return config_; }

 private:
  struct Session;  // one open camera with its stream (Aravis objects)

  void run();
  // Finds and opens the camera; nullptr (with the status updated) when not found or not configurable.
  std::unique_ptr<Session> open_session();
  // Streams until stop or loss; returns the reason it ended ("" on stop).
  std::string stream(Session& session);
  void handle_buffer(Session& session, void* buffer);
  void set_state(thermolio_msg_SensorState state, std::string detail);
  void sleep_unless_stopped(double seconds);

  AravisCameraConfig config_;
  ThermalCallback on_frame_;

  mutable std::mutex status_mutex_;
  SensorLinkStatus status_;
  std::string last_error_detail_;  // logged once while the same refusal repeats (guarded by status_mutex_)
  bool was_streaming_ = false;  // a loss after this makes the next stream a reconnect (driver thread only)

  std::atomic<bool> stop_requested_{false};
  std::thread thread_;
};

}  // namespace thermolio::drivers::camera
