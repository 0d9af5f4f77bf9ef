#pragma once
// The tunables of AravisCamera (a GigE Vision thermal camera through Aravis), with units in their names.
#include <cstdint>
#include <string>

#include "common/timesync/ClockSyncConfig.hpp"

namespace thermolio::drivers::camera {

// Which camera to open. Set at least one field; every field set must match (e.g. serial and IP together
// pin one camera at one address).
struct CameraSelector {
  std::string serial_number;  // the GigE Vision serial number (bootstrap register, DeviceID)
  std::string ip_address;     // current IPv4 address, "192.168.1.64"; opened directly, without discovery
  std::string device_id;      // Aravis's device id "<vendor>-<model>-<serial>", or the model name alone
};

struct AravisCameraConfig {
  // Sensor name in Health.
  std::string name = "thermal";
  CameraSelector selector;
  // "Mono16" or "Mono14" (both arrive as 16-bit words; Mono14 in the low 14 bits). The camera must offer it.
  std::string pixel_format = "Mono16";
  // Acquisition rate; the paper's camera runs at 50 Hz. AcquisitionFrameRateEnable is set when present.
  double frame_rate_hz = 50.0;
  // Region size; 0 keeps what the camera has (its full sensor on most thermal cameras).
  uint32_t width_px = 0;
  uint32_t height_px = 0;
  // Buffers queued to Aravis's stream: a frame arriving while all are held is lost (counted as dropped).
  // 16 buffers = 0.32 s of slack at 50 Hz for a consumer that falls behind.
  int buffer_count = 16;
  // GVSP packet size; 0 keeps the camera's. Jumbo frames (8000-9000) cut per-packet CPU where the NIC and
  // switch allow them.
  uint32_t packet_size_bytes = 0;
  // Inter-packet delay the camera inserts, to spread bursts on shared links; 0 keeps the camera's.
  int64_t packet_delay_ns = 0;
  // No complete frame for this long while streaming: STALLED (the link may still be alive).
  double stall_timeout_s = 0.5;
  // No frame for this long, or Aravis reports the control channel lost (heartbeat failed): LOST, the
  // camera is closed and searched for again.
  double lost_timeout_s = 3.0;
  // Pause between searches (and between attempts to reopen a camera that failed to configure).
  double reconnect_period_s = 1.0;
  // Device clock -> host clock mapping (device stamps from the GVSP leader, host receive times from
  // Aravis's stream thread).
  timesync::ClockSyncConfig clock_sync;
};

// Throws std::invalid_argument naming the first field that is out of range and its value.
void validate(const AravisCameraConfig& config);

}  // namespace thermolio::drivers::camera
