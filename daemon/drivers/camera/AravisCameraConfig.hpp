#pragma once
// The tunables of AravisCamera (a GigE Vision thermal camera through Aravis), with units in their names.
#include <cstdint>
#include <string>

#include "common/config/Key.hpp"
#include "common/config/TextRules.hpp"
#include "common/timesync/ClockSyncConfig.hpp"

namespace thermolio::drivers::camera {

// Which camera to open. Set at least one field; every field set must match (e.g. serial and IP together
// pin one camera at one address).
// Which camera to open. Set at least one field; every field set must match (e.g. serial and IP together
// pin one camera at one address).
struct CameraSelector {
  // The GigE Vision serial number (bootstrap register, DeviceID).
  std::string serial_number =
      config::key(&serial_number, "serial_number", "",
                  {"empty or 1..15 printable characters without spaces", is_empty_or_serial},
                  "Open the camera with this GigE Vision serial number; empty: any (set at least one of "
                  "serial_number, ip_address, device_id)");
  // Opened directly, without discovery.
  std::string ip_address = config::key(
      &ip_address, "ip_address", "", {"empty or an IPv4 address (a.b.c.d)", config::is_empty_or_ipv4_address},
      "Open the camera at this IPv4 address, directly, without broadcast discovery; empty: any");
  // Aravis's device id "<vendor>-<model>-<serial>", or the model name alone.
  std::string device_id = config::key(
      &device_id, "device_id", "",
      {"empty or 1..128 printable characters without spaces", is_empty_or_aravis_id},
      "Open the camera with this Aravis device id (vendor-model-serial) or model name; empty: any");

  static bool is_empty_or_serial(const std::string& v) {
    return v.empty() || config::is_visible_ascii(v, 15);
  }
  static bool is_empty_or_aravis_id(const std::string& v) {
    return v.empty() || config::is_visible_ascii(v, 128);
  }
};

struct AravisCameraConfig {
  // Sensor name in Health.
  std::string name = "thermal";
  CameraSelector selector = config::group(&selector, "");
  std::string pixel_format = config::key(&pixel_format, "pixel_format", "Mono16", {"Mono16", "Mono14"},
                                         "Pixel format to set (both arrive as 16-bit words; Mono14 in the "
                                         "low 14 bits); the camera must offer it");
  // The paper's camera runs at 50 Hz. AcquisitionFrameRateEnable is set when present.
  double frame_rate_hz = config::key(&frame_rate_hz, "frame_rate_hz", 50.0, {config::positive, 1000.0},
                                     "Acquisition frame rate in Hz");
  // Region size; 0 keeps what the camera has (its full sensor on most thermal cameras).
  uint32_t width_px = config::key(&width_px, "width_px", 0, {0, 16384},
                                  "Image width in pixels; 0 (with height_px 0) keeps the camera's");
  uint32_t height_px = config::key(&height_px, "height_px", 0, {0, 16384},
                                   "Image height in pixels; 0 (with width_px 0) keeps the camera's");
  // 16 buffers = 0.32 s of slack at 50 Hz for a consumer that falls behind.
  int buffer_count =
      config::key(&buffer_count, "buffer_count", 16, {2, 1024},
                  "Frame buffers queued to the stream; a frame arriving while all are held is dropped");
  // Jumbo frames (8000-9000) cut per-packet CPU where the NIC and switch allow them.
  uint32_t packet_size_bytes = config::key(
      &packet_size_bytes, "packet_size_bytes", 0, config::Check<uint32_t>{576, 65000}.or_exactly(0),
      "GVSP packet size in bytes (0 keeps the camera's; jumbo 8000-9000 where the network allows)");
  int64_t packet_delay_ns = config::key(&packet_delay_ns, "packet_delay_ns", 0, {0, 10'000'000},
                                        "Delay between GVSP packets the camera inserts, ns, to spread bursts "
                                        "on shared links; 0 keeps the camera's");
  // No complete frame for this long while streaming: STALLED (the link may still be alive).
  double stall_timeout_s = config::key(&stall_timeout_s, "stall_timeout_s", 0.5, {config::positive, 60.0},
                                       "Seconds without a complete frame while streaming before the camera "
                                       "is reported stalled; longer than a frame period");
  // Or Aravis reports the control channel lost (heartbeat failed): LOST, closed and searched for again.
  double lost_timeout_s = config::key(&lost_timeout_s, "lost_timeout_s", 3.0, {config::positive, 600.0},
                                      "Seconds without a frame after which the camera is lost, closed and "
                                      "searched for again; at least stall_timeout_s");
  double reconnect_period_s = config::key(
      &reconnect_period_s, "reconnect_period_s", 1.0, {config::positive, 60.0},
      "Seconds between searches for the camera, and between attempts to configure one that refused");
  // Device clock -> host clock mapping (device stamps from the GVSP leader, host receive times from
  // Aravis's stream thread).
  timesync::ClockSyncConfig clock_sync = config::group(&clock_sync, "clock_sync");
};

// The keys' own checks and the rules across keys (a selector set, width and height together, the lost
// timeout at least the stall timeout); throws config::KeyRefused (an std::invalid_argument) naming
// `where`.<key>.
void validate(const AravisCameraConfig& config, const std::string& where = "AravisCameraConfig");
// The same without the selector: what a configuration must hold whether or not the camera is opened.
void validate_settings(const AravisCameraConfig& config, const std::string& where = "AravisCameraConfig");

}  // namespace thermolio::drivers::camera
