#include "daemon/drivers/camera/AravisCamera.hpp"

#include <arv.h>
#include <pthread.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include <spdlog/spdlog.h>

#include "common/timesync/ClockSync.hpp"
#include "daemon/drivers/camera/FrameIdTracker.hpp"

namespace thermolio::drivers::camera {
namespace {

static_assert(std::endian::native == std::endian::little, "GVSP Mono16 words are little-endian");

using SteadyClock = std::chrono::steady_clock;

// Aravis's device list (arv_update_device_list / arv_get_device_*) is process-global and unlocked.
std::mutex& discovery_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::string take_message(GError*& error) {
  std::string message = error != nullptr && error->message != nullptr ? error->message : "unknown error";
  g_clear_error(&error);
  return message;
}

std::string text_or_empty(const char* text) { return text != nullptr ? std::string(text) : std::string(); }

int64_t realtime_now_ns() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

std::string describe(const CameraSelector& selector) {
  std::string text;
  const auto add = [&](const char* what, const std::string& value) {
    if (value.empty()) return;
    if (!text.empty()) text += ", ";
    text += std::string(what) + " '" + value + "'";
  };
  add("serial", selector.serial_number);
  add("IP", selector.ip_address);
  add("device id", selector.device_id);
  return text;
}

// What a discovered or opened camera says about itself.
struct CameraIdentity {
  std::string device_id;
  std::string serial_number;
  std::string model;
  std::string address;
};

// Empty when the camera matches every field the selector sets, else what differs.
std::string mismatch(const CameraSelector& selector, const CameraIdentity& camera) {
  if (!selector.serial_number.empty() && camera.serial_number != selector.serial_number) {
    return "serial '" + camera.serial_number + "'";
  }
  if (!selector.ip_address.empty() && !camera.address.empty() && camera.address != selector.ip_address) {
    return "address '" + camera.address + "'";
  }
  if (!selector.device_id.empty() && camera.device_id != selector.device_id && camera.model != selector.device_id) {
    return "device id '" + camera.device_id + "'";
  }
  return {};
}

const char* pixel_format_name(ArvPixelFormat format) {
  if (format == ARV_PIXEL_FORMAT_MONO_16) return "Mono16";
  if (format == ARV_PIXEL_FORMAT_MONO_14) return "Mono14";
  return nullptr;
}

void on_control_lost(ArvGvDevice* /*device*/, gpointer flag) {
  static_cast<std::atomic<bool>*>(flag)->store(true);
}

}  // namespace

struct AravisCamera::Session {
  ArvCamera* camera = nullptr;
  ArvStream* stream = nullptr;
  gulong control_lost_handler = 0;
  std::atomic<bool> control_lost{false};
  bool acquiring = false;
  bool device_responsive = true;  // false once lost: don't wait on GVCP timeouts to stop acquisition
  // Closing a camera object makes Aravis release control over GVCP, retrying for seconds when the camera
  // has gone silent. On the way out (driver stop, daemon shutdown) such a camera is left unreleased: the
  // GigE Vision heartbeat timeout frees it on the device side, and the small object is not worth holding
  // up a shutdown for. While the driver runs it is closed properly (reconnects need that).
  bool abandon_if_silent = false;

  std::string description;  // "Vendor-Model-Serial at 1.2.3.4"
  timesync::ClockSync sync;
  FrameIdTracker ids;
  SteadyClock::time_point last_buffer;    // any buffer, complete or not: the link is alive
  SteadyClock::time_point last_complete;  // a delivered frame
  bool first_frame_seen = false;

  explicit Session(const timesync::ClockSyncConfig& sync_config) : sync(sync_config) {
    last_buffer = last_complete = SteadyClock::now();
  }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  ~Session() {
    if (camera != nullptr && control_lost_handler != 0) {
      g_signal_handler_disconnect(arv_camera_get_device(camera), control_lost_handler);
    }
    // A camera that sent nothing for a while (switched off, cable pulled, not yet declared lost) would only
    // make AcquisitionStop time out after seconds of GVCP retries, holding up the daemon's shutdown.
    if (SteadyClock::now() - last_buffer > std::chrono::milliseconds(500)) device_responsive = false;
    if (acquiring && device_responsive) {
      GError* error = nullptr;
      arv_camera_stop_acquisition(camera, &error);
      if (error != nullptr) spdlog::warn("AravisCamera: stopping acquisition of {}: {}", description, take_message(error));
    }
    // Both closings write GVCP registers (the stream's channel, then control), each retried for seconds
    // against a silent camera.
    if (camera != nullptr && abandon_if_silent && !device_responsive) {
      spdlog::info("AravisCamera: {} is silent; leaving it without closing its stream and control", description);
      return;
    }
    // The stream's thread is joined here, then the device leaves control (one GVCP write).
    if (stream != nullptr) g_object_unref(stream);
    if (camera != nullptr) g_object_unref(camera);
  }
};

AravisCamera::AravisCamera(AravisCameraConfig config, ThermalCallback on_frame)
    : config_(std::move(config)), on_frame_(std::move(on_frame)) {
  validate(config_);
  if (!on_frame_) throw std::invalid_argument("AravisCamera: the frame callback is empty");
  status_.name = config_.name;
  status_.state = thermolio_msg_SENSOR_NOT_CONFIGURED;
}

AravisCamera::~AravisCamera() { stop(); }

void AravisCamera::start() {
  if (thread_.joinable()) return;
  stop_requested_ = false;
  was_streaming_ = false;  // a driver restart is not a reconnect
  set_state(thermolio_msg_SENSOR_SEARCHING, "searching for camera " + describe(config_.selector));
  thread_ = std::thread([this] { run(); });
}

void AravisCamera::stop() {
  stop_requested_ = true;
  if (thread_.joinable()) thread_.join();
}

std::vector<SensorLinkStatus> AravisCamera::status() const {
  std::lock_guard lock(status_mutex_);
  return {status_};
}

void AravisCamera::set_state(thermolio_msg_SensorState state, std::string detail) {
  std::lock_guard lock(status_mutex_);
  // A camera that keeps refusing the configuration is retried every reconnect_period_s: log its
  // CONNECTING -> ERROR cycle once, not on every retry.
  const bool retry_after_error = status_.state == thermolio_msg_SENSOR_ERROR && state == thermolio_msg_SENSOR_CONNECTING;
  const bool same_error = state == thermolio_msg_SENSOR_ERROR && detail == last_error_detail_;
  if ((status_.state != state || status_.detail != detail) && !retry_after_error && !same_error) {
    if (state == thermolio_msg_SENSOR_ERROR || state == thermolio_msg_SENSOR_LOST) {
      spdlog::warn("AravisCamera {}: {} ({})", config_.name, detail, status::to_string(state));
    } else {
      spdlog::info("AravisCamera {}: {} ({})", config_.name, detail, status::to_string(state));
    }
  }
  if (state == thermolio_msg_SENSOR_ERROR) {
    last_error_detail_ = detail;
  } else if (state != thermolio_msg_SENSOR_CONNECTING) {
    last_error_detail_.clear();
  }
  status_.state = state;
  status_.detail = std::move(detail);
}

void AravisCamera::sleep_unless_stopped(double seconds) {
  const auto until = SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                              std::chrono::duration<double>(seconds));
  while (!stop_requested_ && SteadyClock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void AravisCamera::run() {
  pthread_setname_np(pthread_self(), "arv-camera");  // visible in top -H beside Aravis's own threads
  while (!stop_requested_) {
    std::unique_ptr<Session> session;
    try {
      session = open_session();
    } catch (const std::exception& error) {
      set_state(thermolio_msg_SENSOR_ERROR, std::string("opening the camera: ") + error.what());
    }
    if (session == nullptr) {
      sleep_unless_stopped(config_.reconnect_period_s);
      continue;
    }
    const std::string reason = stream(*session);
    if (!reason.empty()) {
      session->device_responsive = false;
      set_state(thermolio_msg_SENSOR_LOST,
                "lost " + session->description + ": " + reason + "; searching again");
    }
    session->abandon_if_silent = stop_requested_;
    session.reset();  // closes the camera (may wait on GVCP timeouts when the camera is gone)
  }
  std::lock_guard lock(status_mutex_);
  status_.state = thermolio_msg_SENSOR_NOT_CONFIGURED;
  status_.detail = "stopped";
}

std::unique_ptr<AravisCamera::Session> AravisCamera::open_session() {
  const CameraSelector& selector = config_.selector;
  // After a loss the state stays LOST until frames flow again.
  thermolio_msg_SensorState searching_state;
  {
    std::lock_guard lock(status_mutex_);
    searching_state = status_.state == thermolio_msg_SENSOR_LOST ? thermolio_msg_SENSOR_LOST
                                                                 : thermolio_msg_SENSOR_SEARCHING;
  }
  const std::string lost_prefix =
      searching_state == thermolio_msg_SENSOR_LOST ? "camera lost, still searching: " : "";

  // Which Aravis id to open: an IP address opens directly (a unicast discovery to it), which also works
  // where broadcast discovery does not reach; otherwise search the discovered devices.
  std::string open_name;
  if (!selector.ip_address.empty()) {
    open_name = selector.ip_address;
  } else {
    std::vector<std::string> seen;
    std::lock_guard lock(discovery_mutex());
    arv_update_device_list();  // waits about 1 s for discovery answers
    const unsigned count = arv_get_n_devices();
    for (unsigned index = 0; index < count && open_name.empty(); ++index) {
      CameraIdentity identity{text_or_empty(arv_get_device_id(index)), text_or_empty(arv_get_device_serial_nbr(index)),
                              text_or_empty(arv_get_device_model(index)), text_or_empty(arv_get_device_address(index))};
      if (mismatch(selector, identity).empty()) {
        open_name = identity.device_id;
      } else {
        seen.push_back(identity.device_id + " at " + identity.address);
      }
    }
    if (open_name.empty()) {
      std::string found;
      for (const std::string& entry : seen) found += (found.empty() ? "" : ", ") + entry;
      set_state(searching_state, lost_prefix + "no camera with " + describe(selector) + " found (" +
                                     (found.empty() ? std::string("no GenICam device answered discovery")
                                                    : "found " + found) +
                                     ")");
      return nullptr;
    }
  }

  GError* error = nullptr;
  ArvCamera* camera = arv_camera_new(open_name.c_str(), &error);
  if (camera == nullptr) {
    set_state(searching_state, lost_prefix + "cannot open camera " + describe(selector) + ": " + take_message(error));
    return nullptr;
  }
  auto session = std::make_unique<Session>(config_.clock_sync);
  session->camera = camera;

  CameraIdentity identity;
  identity.device_id = text_or_empty(arv_camera_get_device_id(camera, nullptr));
  identity.serial_number = text_or_empty(arv_camera_get_device_serial_number(camera, nullptr));
  identity.model = text_or_empty(arv_camera_get_model_name(camera, nullptr));
  const std::string vendor = text_or_empty(arv_camera_get_vendor_name(camera, nullptr));
  // Aravis's device id of a GigE camera is "<vendor>-<model>-<serial>"; its DeviceID feature is the serial.
  identity.device_id = vendor + "-" + identity.model + "-" + identity.serial_number;
  session->description = identity.device_id + " (" + open_name + ")";
  if (const std::string differs = mismatch(selector, identity); !differs.empty()) {
    set_state(searching_state, lost_prefix + "camera at " + open_name + " has " + differs + ", not " + describe(selector));
    return nullptr;
  }

  set_state(thermolio_msg_SENSOR_CONNECTING, "configuring " + session->description);
  const auto refuse = [&](const std::string& what) {
    set_state(thermolio_msg_SENSOR_ERROR, session->description + ": " + what);
    return nullptr;
  };

  if (config_.width_px != 0) {
    arv_camera_set_region(camera, 0, 0, static_cast<gint>(config_.width_px), static_cast<gint>(config_.height_px),
                          &error);
    if (error != nullptr) {
      return refuse("cannot set region " + std::to_string(config_.width_px) + " x " +
                    std::to_string(config_.height_px) + ": " + take_message(error));
    }
  }

  guint n_formats = 0;
  const char** formats = arv_camera_dup_available_pixel_formats_as_strings(camera, &n_formats, &error);
  if (error != nullptr) g_clear_error(&error);
  bool offered = false;
  std::string offered_list;
  for (guint index = 0; formats != nullptr && index < n_formats; ++index) {
    const std::string name = text_or_empty(formats[index]);
    offered = offered || name == config_.pixel_format;
    offered_list += (offered_list.empty() ? "" : ", ") + name;
  }
  g_free(formats);
  if (!offered) return refuse("does not offer pixel format " + config_.pixel_format + " (offers " + offered_list + ")");
  arv_camera_set_pixel_format_from_string(camera, config_.pixel_format.c_str(), &error);
  if (error != nullptr) return refuse("cannot set pixel format " + config_.pixel_format + ": " + take_message(error));

  std::string warnings;
  if (arv_camera_is_feature_available(camera, "AcquisitionFrameRateEnable", nullptr)) {
    arv_camera_set_boolean(camera, "AcquisitionFrameRateEnable", TRUE, &error);
    if (error != nullptr) warnings += "; AcquisitionFrameRateEnable: " + take_message(error);
  }
  if (arv_camera_is_frame_rate_available(camera, nullptr)) {
    arv_camera_set_frame_rate(camera, config_.frame_rate_hz, &error);
    if (error != nullptr) return refuse("cannot set frame rate " + std::to_string(config_.frame_rate_hz) + " Hz: " +
                                        take_message(error));
    const double actual_hz = arv_camera_get_frame_rate(camera, &error);
    if (error != nullptr) g_clear_error(&error);
    if (std::abs(actual_hz - config_.frame_rate_hz) > 0.01 * config_.frame_rate_hz) {
      warnings += "; runs at " + std::to_string(actual_hz) + " Hz, asked " + std::to_string(config_.frame_rate_hz);
    }
  } else {
    warnings += "; frame rate not settable (camera paces itself)";
  }
  arv_camera_set_acquisition_mode(camera, ARV_ACQUISITION_MODE_CONTINUOUS, &error);
  if (error != nullptr) return refuse("cannot set continuous acquisition: " + take_message(error));

  if (arv_camera_is_gv_device(camera)) {
    if (config_.packet_size_bytes != 0) {
      arv_camera_gv_set_packet_size(camera, static_cast<gint>(config_.packet_size_bytes), &error);
      if (error != nullptr) return refuse("cannot set packet size: " + take_message(error));
    }
    if (config_.packet_delay_ns != 0) {
      arv_camera_gv_set_packet_delay(camera, config_.packet_delay_ns, &error);
      if (error != nullptr) warnings += "; packet delay: " + take_message(error);
    }
  }

  const guint payload = arv_camera_get_payload(camera, &error);
  if (error != nullptr || payload == 0) {
    return refuse("cannot read PayloadSize: " + (error != nullptr ? take_message(error) : std::string("0 bytes")));
  }
  session->stream = arv_camera_create_stream(camera, nullptr, nullptr, &error);
  if (session->stream == nullptr) return refuse("cannot create the stream: " + take_message(error));
  for (int index = 0; index < config_.buffer_count; ++index) {
    arv_stream_push_buffer(session->stream, arv_buffer_new_allocate(payload));
  }
  session->control_lost_handler = g_signal_connect(arv_camera_get_device(camera), "control-lost",
                                                   G_CALLBACK(on_control_lost), &session->control_lost);
  arv_camera_start_acquisition(camera, &error);
  if (error != nullptr) return refuse("cannot start acquisition: " + take_message(error));
  session->acquiring = true;
  session->last_buffer = session->last_complete = SteadyClock::now();

  set_state(thermolio_msg_SENSOR_CONNECTED, "acquiring from " + session->description + " (" + config_.pixel_format +
                                                ", " + std::to_string(config_.frame_rate_hz) + " Hz" + warnings +
                                                "), waiting for the first frame");
  return session;
}

std::string AravisCamera::stream(Session& session) {
  constexpr guint64 kPopTimeoutUs = 50'000;  // how often stop/loss are checked when no frame comes
  const auto stall_after = std::chrono::duration<double>(config_.stall_timeout_s);
  const auto lost_after = std::chrono::duration<double>(config_.lost_timeout_s);
  while (!stop_requested_) {
    if (ArvBuffer* buffer = arv_stream_timeout_pop_buffer(session.stream, kPopTimeoutUs); buffer != nullptr) {
      handle_buffer(session, buffer);
      arv_stream_push_buffer(session.stream, buffer);
    }
    if (session.control_lost.load()) return "control channel lost (heartbeat failed)";
    const auto now = SteadyClock::now();
    if (now - session.last_buffer > lost_after) {
      return "no frame for " + std::to_string(config_.lost_timeout_s) + " s";
    }
    if (session.first_frame_seen && now - session.last_complete > stall_after) {
      std::lock_guard lock(status_mutex_);
      if (status_.state == thermolio_msg_SENSOR_STREAMING) {
        status_.state = thermolio_msg_SENSOR_STALLED;
        status_.detail = "no complete frame from " + session.description + " for " +
                         std::to_string(config_.stall_timeout_s) + " s";
        spdlog::warn("AravisCamera {}: {}", config_.name, status_.detail);
      }
    }
  }
  return {};
}

void AravisCamera::handle_buffer(Session& session, void* opaque_buffer) {
  ArvBuffer* buffer = static_cast<ArvBuffer*>(opaque_buffer);
  session.last_buffer = SteadyClock::now();
  const uint64_t block_id = arv_buffer_get_frame_id(buffer);
  const uint64_t missing = session.ids.observe(block_id);
  const ArvBufferStatus buffer_status = arv_buffer_get_status(buffer);

  const auto count = [&](uint64_t dropped, uint64_t malformed, const std::string& why) {
    std::lock_guard lock(status_mutex_);
    status_.dropped += dropped;
    status_.malformed += malformed;
    if (!why.empty() && ((status_.dropped + status_.malformed) % 100 == 1 || malformed != 0)) {
      spdlog::warn("AravisCamera {}: frame {}: {} (dropped {}, malformed {} so far)", config_.name, block_id, why,
                   status_.dropped, status_.malformed);
    }
  };
  if (buffer_status != ARV_BUFFER_STATUS_SUCCESS) {
    if (block_id == 0) {
      // Block id 0 is invalid in GigE Vision: no frame was assembled into this buffer. Aravis 0.8 hands such
      // buffers out at stream start under load (status CLEARED or MISSING_PACKETS, seen on loopback) while
      // its own statistics report no failure. Not a camera frame, so not a dropped one: a frame really lost
      // shows as a gap in the ids of the next buffers.
      spdlog::debug("AravisCamera {}: buffer without a frame (status {}) ignored", config_.name,
                    static_cast<int>(buffer_status));
      return;
    }
    count(missing + 1, 0, "incomplete buffer, status " + std::to_string(static_cast<int>(buffer_status)));
    return;
  }

  size_t size = 0;
  const auto* data = static_cast<const uint8_t*>(arv_buffer_get_image_data(buffer, &size));
  const ArvPixelFormat format = arv_buffer_get_image_pixel_format(buffer);
  const char* format_name = pixel_format_name(format);
  const int width = arv_buffer_get_image_width(buffer);
  const int height = arv_buffer_get_image_height(buffer);
  gint x_padding = 0;
  gint y_padding = 0;
  arv_buffer_get_image_padding(buffer, &x_padding, &y_padding);
  const size_t row_bytes = static_cast<size_t>(std::max(width, 0)) * 2;
  const size_t stride = row_bytes + static_cast<size_t>(std::max(x_padding, 0));
  if (data == nullptr || format_name == nullptr || width <= 0 || height <= 0 ||
      size < stride * static_cast<size_t>(height - 1) + row_bytes) {
    count(missing, 1,
          "not a usable Mono16/Mono14 image (format 0x" + fmt::format("{:08x}", static_cast<uint32_t>(format)) +
              ", " + std::to_string(width) + " x " + std::to_string(height) + ", " + std::to_string(size) + " bytes)");
    return;
  }

  ThermalFrame frame;
  const guint64 system_stamp = arv_buffer_get_system_timestamp(buffer);
  const int64_t receive_ns = system_stamp != 0 ? static_cast<int64_t>(system_stamp) : realtime_now_ns();
  const auto device_stamp_ns = static_cast<int64_t>(arv_buffer_get_timestamp(buffer));
  session.sync.add(device_stamp_ns, receive_ns);
  set_stamps(frame, receive_ns, device_stamp_ns, session.sync.to_host(device_stamp_ns));
  frame.frame_number = block_id;
  frame.width = static_cast<uint32_t>(width);
  frame.height = static_cast<uint32_t>(height);
  frame.pixel_format = format_name;
  frame.pixels.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
  if (stride == row_bytes) {
    std::memcpy(frame.pixels.data(), data, row_bytes * static_cast<size_t>(height));
  } else {
    for (int row = 0; row < height; ++row) {
      std::memcpy(frame.pixels.data() + static_cast<size_t>(row) * static_cast<size_t>(width),
                  data + static_cast<size_t>(row) * stride, row_bytes);
    }
  }

  session.last_complete = session.last_buffer;
  const bool first = !session.first_frame_seen;
  session.first_frame_seen = true;
  {
    std::lock_guard lock(status_mutex_);
    status_.dropped += missing;
    ++status_.received;
    status_.sync_offset_s = session.sync.offset_s();
    status_.sync_drift_ppm = session.sync.drift_ppm();
    status_.sync_residual_s = session.sync.residual_s();
    if (first && was_streaming_) ++status_.reconnects;
    if (status_.state != thermolio_msg_SENSOR_STREAMING) {
      status_.state = thermolio_msg_SENSOR_STREAMING;
      status_.detail = "streaming from " + session.description + " (" + format_name + " " + std::to_string(width) +
                       " x " + std::to_string(height) + ")";
      spdlog::info("AravisCamera {}: {}", config_.name, status_.detail);
    }
  }
  was_streaming_ = true;
  try {
    on_frame_(std::move(frame));
  } catch (const std::exception& error) {
    spdlog::error("AravisCamera {}: frame callback threw: {}", config_.name, error.what());
  } catch (...) {
    spdlog::error("AravisCamera {}: frame callback threw", config_.name);
  }
}

}  // namespace thermolio::drivers::camera
