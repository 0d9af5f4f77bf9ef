#pragma once
// A simulated thermal camera served as a real GigE Vision device: Aravis's ArvGvFakeCamera answers GVCP
// (discovery, register access, heartbeat) on UDP port 3956 of one interface and streams GVSP, so any GigE
// Vision client (our AravisCamera driver, arv-viewer) sees a camera. Each frame's pixels come from a frame
// source the simulator supplies.
//
//   GigECameraServer server(config, [&](const FrameRequest& frame) { render(frame.pixels); });
//   server.start();            // throws if the interface is unknown or port 3956 is taken there
//   ...                        // a client connects, sets PixelFormat/frame rate, starts acquisition
//   server.stop();
//
// What the camera looks like on the wire (measured with Aravis 0.8.26):
//   - GenICam features are those of Aravis's fake camera (Width, Height, PixelFormat, AcquisitionFrameRate,
//     AcquisitionStart/Stop, ...; no AcquisitionFrameRateEnable). Its XML offers Mono16 but not Mono14; the
//     server adds a Mono14 entry (PFNC 0x01100025) to a copy of that XML, so a client may choose either; both
//     are sent as 16-bit little-endian words (Mono14 in the low 14 bits, which the frame source must keep).
//   - Vendor and model strings are written into the bootstrap registers: discovery and DeviceVendorName /
//     DeviceModelName report them; Aravis's device id is "<vendor>-<model>-<serial>".
//   - Frames are paced by the fake camera's own thread: it sleeps to the next multiple of the frame period
//     (AcquisitionFramePeriod, integer microseconds) on the host's real-time clock, then fills and sends.
//   - Block (frame) ids are 16 bit: they wrap from 65535 to 1 (0 is invalid in GigE Vision), and start at
//     65401 after each server start (Aravis starts there to exercise wrap-around bugs early).
//   - Device timestamps (GVSP leader, tick frequency 1 GHz so ticks are ns): Aravis stamps each frame with
//     the host CLOCK_REALTIME (microsecond resolution) when it wakes for it, just before asking for its
//     pixels. The server takes the frame period boundary that wake-up was for (the stamp rounded down to a
//     multiple of AcquisitionFramePeriod, in free-running mode) as the frame's true host time, and replaces
//     the stamp with DeviceClock::device_ns() of it, which is what the leader then carries. So
//     host_time_ns is an exact multiple of the period (predictable: a renderer may work ahead) and
//     device_stamp_ns = device_clock.device_ns(host_time_ns) exactly; host_time_ns is the exposure instant
//     for truth files. The frame leaves after the source returns: wake-up latency plus render time is
//     latency a ClockSync on the receiver sees as delay.
// Only one GigE Vision device can listen on port 3956 of an interface: one server (or arv-fake-gv-camera)
// per interface at a time.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "common/config/Key.hpp"
#include "sim/gige/DeviceClock.hpp"

namespace thermolio::sim::gige {

// The fake camera's sensor (Aravis's ARV_FAKE_CAMERA_SENSOR_WIDTH/HEIGHT): Width and Height cannot exceed it.
inline constexpr uint32_t kFakeCameraSensorMaxPx = 2048;

// A GigE Vision bootstrap string of at most max_chars printable ASCII characters (not empty). Inline: the
// config is used without the server (the daemon's tests build one for their emulated camera).
inline config::Check<std::string> bootstrap_string_check(std::size_t max_chars) {
  return {"1 .. " + std::to_string(max_chars) + " printable ASCII characters",
          [max_chars](const std::string& text) {
            if (text.empty() || text.size() > max_chars) return false;
            for (unsigned char c : text) {
              if (c < 0x20 || c > 0x7e) return false;
            }
            return true;
          }};
}

struct GigECameraServerConfig {
  // Interface to listen on, by name ("lo", "eth0") or IPv4 address ("127.0.0.1"), as Aravis accepts.
  std::string interface = config::key(&interface, "interface", "127.0.0.1",
                                      {"not empty", [](const std::string& name) { return !name.empty(); }},
                                      "Interface to serve the camera on, by name (lo, eth0) or IPv4 address");
  // GigE Vision strings (bootstrap register sizes: serial < 16, vendor and model < 32 characters).
  std::string serial_number = config::key(&serial_number, "serial_number", "TLSIM0001",
                                          bootstrap_string_check(15), "The camera's serial number");
  std::string vendor_name = config::key(&vendor_name, "vendor_name", "Thermo-LIO", bootstrap_string_check(31),
                                        "The camera's vendor name, as discovery reports it");
  std::string model_name = config::key(&model_name, "model_name", "SimLWIR-640", bootstrap_string_check(31),
                                       "The camera's model name, as discovery reports it");
  // Defaults a client finds before it configures the camera (the paper's MV-CI003-GL-N6: 640 x 512, 50 Hz).
  // A client may change them through GenICam; frames follow what the client set.
  uint32_t width_px = config::key(&width_px, "width_px", 640, {1, kFakeCameraSensorMaxPx},
                                  "Image width a client finds before it configures the camera, pixels");
  uint32_t height_px = config::key(&height_px, "height_px", 512, {1, kFakeCameraSensorMaxPx},
                                   "Image height a client finds before it configures the camera, pixels");
  std::string pixel_format = config::key(&pixel_format, "pixel_format", "Mono16", {"Mono16", "Mono14"},
                                         "Pixel format a client finds before it configures the camera");
  // The fake camera's AcquisitionFramePeriod range.
  double frame_rate_hz = config::key(&frame_rate_hz, "frame_rate_hz", 50.0, {0.1, 1000.0},
                                     "Frame rate a client finds before it configures the camera, Hz");
  DeviceClockConfig device_clock = config::group(&device_clock, "device_clock");
  // Fraction of GVSP packets the camera drops on purpose (0 .. 1), for tests of incomplete frames.
  double gvsp_lost_packet_ratio =
      config::key(&gvsp_lost_packet_ratio, "gvsp_lost_packet_ratio", 0.0, {0.0, 1.0},
                  "Fraction of GVSP packets the camera drops on purpose (tests of incomplete frames)");
};

// Throws config::KeyRefused (an std::invalid_argument) naming the field that is wrong and its value.
void validate(const GigECameraServerConfig& config, const std::string& where = "GigECameraServerConfig");

// One frame the camera is about to send.
struct FrameRequest {
  uint64_t frame_index = 0;     // 0, 1, 2, ... since start() (the simulator's counter; never wraps)
  uint64_t block_id = 0;        // the GigE Vision block id the frame goes out with (wraps, see above)
  int64_t host_time_ns = 0;     // true instant of the frame on the host CLOCK_REALTIME (a period boundary)
  int64_t device_stamp_ns = 0;  // what the GVSP leader carries (DeviceClock of host_time_ns)
  uint32_t width_px = 0;
  uint32_t height_px = 0;
  std::string_view pixel_format;  // "Mono16" or "Mono14" (frames in any other format get no source call)
  std::span<uint16_t> pixels;     // width_px * height_px, row-major; fill every one
};

// Called on Aravis's camera thread, once per frame, while the frame waits to be sent: a source slower than
// the frame period lowers the frame rate. Exceptions are caught, counted and the frame is sent as rendered.
using FrameSource = std::function<void(const FrameRequest& frame)>;

class GigECameraServer {
 public:
  // Throws std::invalid_argument (see validate()) or if source is empty.
  GigECameraServer(GigECameraServerConfig config, FrameSource source);
  ~GigECameraServer();
  GigECameraServer(const GigECameraServer&) = delete;
  GigECameraServer& operator=(const GigECameraServer&) = delete;

  // Starts listening. Throws std::runtime_error naming the interface when no interface has that name or
  // address, when GVCP port 3956 is already taken there (another camera or arv-fake-gv-camera), or when
  // Aravis fails to start. The device clock starts now. Calling start() while running does nothing.
  void start();
  // Stops answering and streaming (a connected client loses the camera); idempotent. start() again is a
  // power cycle: new device clock start, block ids from 65401 again.
  void stop();
  bool running() const;

  const GigECameraServerConfig& config() const { return config_; }
  // The clock of the current (or last) run; default-constructed before the first start().
  DeviceClock device_clock() const;
  uint64_t frames_served() const;  // frames handed to the source since construction
  uint64_t source_errors() const;  // frames whose source call threw

 private:
  struct Impl;
  GigECameraServerConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace thermolio::sim::gige
