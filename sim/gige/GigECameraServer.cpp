#include "sim/gige/GigECameraServer.hpp"

#include <arpa/inet.h>
#include <arv.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <pthread.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include <spdlog/spdlog.h>

namespace thermolio::sim::gige {
namespace {

static_assert(std::endian::native == std::endian::little,
              "GVSP Mono16 is little-endian; the frame source writes native words");

// GigE Vision bootstrap registers (GigE Vision 2.0, table "Bootstrap registers"), as Aravis's fake camera
// lays them out in its memory.
constexpr guint32 kManufacturerNameAddress = 0x0048;
constexpr guint32 kModelNameAddress = 0x0068;
constexpr guint32 kBootstrapStringBytes = 32;
constexpr size_t kSerialNumberBytes = 16;
constexpr uint16_t kGvcpPort = 3956;
static_assert(kFakeCameraSensorMaxPx == ARV_FAKE_CAMERA_SENSOR_WIDTH &&
              kFakeCameraSensorMaxPx == ARV_FAKE_CAMERA_SENSOR_HEIGHT);
static_assert(kSerialNumberBytes == 16 && kBootstrapStringBytes == 32,
              "bootstrap_string_check's lengths in GigECameraServer.hpp");

std::optional<ArvPixelFormat> pixel_format_value(std::string_view name) {
  if (name == "Mono16") return ARV_PIXEL_FORMAT_MONO_16;
  if (name == "Mono14") return ARV_PIXEL_FORMAT_MONO_14;
  return std::nullopt;
}

// The IPv4 address Aravis will bind for an interface given by address or name (it tries both, in this
// order); nullopt when none matches.
std::optional<in_addr> interface_address(const std::string& interface) {
  in_addr address{};
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return std::nullopt;
  std::optional<in_addr> found;
  const bool is_address = inet_pton(AF_INET, interface.c_str(), &address) == 1;
  for (ifaddrs* entry = list; entry != nullptr && !found; entry = entry->ifa_next) {
    if (entry->ifa_addr == nullptr || entry->ifa_addr->sa_family != AF_INET) continue;
    const in_addr entry_address = reinterpret_cast<const sockaddr_in*>(entry->ifa_addr)->sin_addr;
    if (is_address ? entry_address.s_addr == address.s_addr : interface == entry->ifa_name) {
      found = entry_address;
    }
  }
  freeifaddrs(list);
  return found;
}

// Aravis's fake camera only warns when it cannot bind GVCP and then serves nothing: find out first. The
// probe binds as the camera will (no SO_REUSEADDR) and releases the port at once.
void check_gvcp_port_free(const std::string& interface, in_addr address) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) throw std::runtime_error("GigECameraServer: cannot create a UDP socket: " + std::string(strerror(errno)));
  sockaddr_in bind_address{};
  bind_address.sin_family = AF_INET;
  bind_address.sin_port = htons(kGvcpPort);
  bind_address.sin_addr = address;
  const int result = ::bind(fd, reinterpret_cast<const sockaddr*>(&bind_address), sizeof bind_address);
  const int error = errno;
  ::close(fd);
  if (result != 0) {
    char text[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &address, text, sizeof text);
    throw std::runtime_error("GigECameraServer: cannot listen on GVCP port 3956 of interface '" + interface +
                             "' (" + text + "): " + strerror(error) +
                             (error == EADDRINUSE ? " (another GigE Vision camera or arv-fake-gv-camera-0.8 "
                                                    "is serving this interface)"
                                                  : ""));
  }
}

// Aravis's fake-camera GenICam XML with a Mono14 entry beside Mono16: the fake camera handles any pixel
// format value whose bits-per-pixel field it can size (PayloadSize = Width * Height * bpp / 8).
std::string genicam_xml_with_mono14(const std::string& serial_number) {
  ArvFakeCamera* probe = arv_fake_camera_new(serial_number.c_str());
  if (probe == nullptr) throw std::runtime_error("GigECameraServer: Aravis cannot create a fake camera");
  size_t size = 0;
  const char* text = arv_fake_camera_get_genicam_xml(probe, &size);
  std::string xml = text != nullptr ? std::string(text, size) : std::string();
  g_object_unref(probe);
  const size_t mono16 = xml.find("<EnumEntry Name=\"Mono16\"");
  const size_t end = mono16 == std::string::npos ? mono16 : xml.find("</EnumEntry>", mono16);
  if (end == std::string::npos) {
    throw std::runtime_error("GigECameraServer: Aravis's fake-camera GenICam XML has no Mono16 entry to add "
                             "Mono14 beside");
  }
  const std::string mono14 = "\n\t\t<EnumEntry Name=\"Mono14\" NameSpace=\"Standard\">\n\t\t\t<Value>" +
                             std::to_string(static_cast<guint32>(ARV_PIXEL_FORMAT_MONO_14)) +
                             "</Value>\n\t\t</EnumEntry>";
  xml.insert(end + std::strlen("</EnumEntry>"), mono14);
  return xml;
}

void write_bootstrap_string(ArvFakeCamera* camera, guint32 address, const std::string& value) {
  char field[kBootstrapStringBytes] = {};
  std::memcpy(field, value.data(), std::min<size_t>(value.size(), kBootstrapStringBytes - 1));
  arv_fake_camera_write_memory(camera, address, kBootstrapStringBytes, field);
}

// Distinct temporary XML files for servers started concurrently in one process (on different interfaces).
std::atomic<uint64_t> xml_file_counter{0};

int64_t realtime_now_ns() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

}  // namespace

void validate(const GigECameraServerConfig& config, const std::string& where) {
  config::validate_keys(config, where);
}

struct GigECameraServer::Impl {
  FrameSource source;
  ArvGvFakeCamera* gv_camera = nullptr;  // owned; its thread calls fill()
  ArvFakeCamera* camera = nullptr;       // gv_camera's register model

  mutable std::mutex clock_mutex;  // guards clock against device_clock() readers
  DeviceClock clock;               // written only while no camera thread runs

  uint64_t frame_index = 0;  // camera thread only
  std::atomic<uint64_t> frames_served{0};
  std::atomic<uint64_t> source_errors{0};

  static void fill_trampoline(ArvBuffer* buffer, void* self, guint32 /*exposure_time_us*/, guint32 /*gain*/,
                              ArvPixelFormat pixel_format) {
    static_cast<Impl*>(self)->fill(buffer, pixel_format);
  }

  // On Aravis's camera thread. The fake camera has set the buffer's size fields, frame id and timestamp
  // (g_get_real_time, right after waking for the frame) and checked that its data holds Width * Height * bpp / 8 bytes (it calls us only
  // then); it sends the buffer's data and timestamp after we return.
  void fill(ArvBuffer* buffer, ArvPixelFormat pixel_format) noexcept {
    if (frame_index == 0) pthread_setname_np(pthread_self(), "gige-sim-cam");  // for top -H and profiles
    int64_t host_ns = static_cast<int64_t>(arv_buffer_get_timestamp(buffer));
    // Free running, the fake camera wakes at multiples of the frame period on CLOCK_REALTIME: the frame's
    // true time is that boundary (the wake-up latency is transport, not exposure), which a renderer can
    // also predict ahead of time.
    guint32 period_us = 0;
    if (arv_fake_camera_is_in_free_running_mode(camera) &&
        arv_fake_camera_read_register(camera, ARV_FAKE_CAMERA_REGISTER_ACQUISITION_FRAME_PERIOD_US, &period_us) &&
        period_us > 0) {
      host_ns -= host_ns % (static_cast<int64_t>(period_us) * 1000);
    }
    const int64_t device_ns = clock.device_ns(host_ns);
    arv_buffer_set_timestamp(buffer, static_cast<guint64>(std::max<int64_t>(device_ns, 0)));

    const int width = arv_buffer_get_image_width(buffer);
    const int height = arv_buffer_get_image_height(buffer);
    size_t reported_size = 0;  // Aravis reports the received size here, still 0 while filling
    void* data = const_cast<void*>(arv_buffer_get_data(buffer, &reported_size));
    if (data == nullptr || width <= 0 || height <= 0) return;
    const size_t pixel_count = static_cast<size_t>(width) * static_cast<size_t>(height);

    const char* format_name = pixel_format == ARV_PIXEL_FORMAT_MONO_16   ? "Mono16"
                              : pixel_format == ARV_PIXEL_FORMAT_MONO_14 ? "Mono14"
                                                                         : nullptr;
    if (format_name == nullptr) {
      // A client chose one of the fake camera's other formats (Mono8, Bayer, RGB8): black frames.
      std::memset(data, 0, pixel_count * ARV_PIXEL_FORMAT_BIT_PER_PIXEL(pixel_format) / 8);
    } else {
      FrameRequest request;
      request.frame_index = frame_index;
      request.block_id = arv_buffer_get_frame_id(buffer);
      request.host_time_ns = host_ns;
      request.device_stamp_ns = device_ns;
      request.width_px = static_cast<uint32_t>(width);
      request.height_px = static_cast<uint32_t>(height);
      request.pixel_format = format_name;
      // g_malloc'ed, so aligned for uint16_t.
      request.pixels = std::span<uint16_t>(static_cast<uint16_t*>(data), pixel_count);
      try {
        source(request);
      } catch (const std::exception& error) {
        if (source_errors.fetch_add(1) == 0) spdlog::error("GigECameraServer: frame source threw: {}", error.what());
      } catch (...) {
        if (source_errors.fetch_add(1) == 0) spdlog::error("GigECameraServer: frame source threw");
      }
    }
    ++frame_index;
    frames_served.fetch_add(1);
  }
};

GigECameraServer::GigECameraServer(GigECameraServerConfig config, FrameSource source)
    : config_(std::move(config)), impl_(std::make_unique<Impl>()) {
  validate(config_);
  if (!source) throw std::invalid_argument("GigECameraServer: the frame source is empty");
  impl_->source = std::move(source);
}

GigECameraServer::~GigECameraServer() { stop(); }

void GigECameraServer::start() {
  if (impl_->gv_camera != nullptr) return;
  const std::optional<in_addr> address = interface_address(config_.interface);
  if (!address) {
    throw std::runtime_error("GigECameraServer: no IPv4 network interface named or addressed '" +
                             config_.interface + "'");
  }
  check_gvcp_port_free(config_.interface, *address);

  // The fake camera reads its XML from a file when given one: write the Mono14-enabled copy, construct,
  // and remove the file (Aravis has read it whole by then).
  const std::filesystem::path xml_path =
      std::filesystem::temp_directory_path() /
      ("thermolio-gige-" + std::to_string(::getpid()) + "-" + std::to_string(xml_file_counter.fetch_add(1)) + "-" +
       config_.serial_number + ".xml");
  {
    std::ofstream xml_file(xml_path, std::ios::binary | std::ios::trunc);
    xml_file << genicam_xml_with_mono14(config_.serial_number);
    if (!xml_file) throw std::runtime_error("GigECameraServer: cannot write " + xml_path.string());
  }
  {
    std::lock_guard lock(impl_->clock_mutex);
    impl_->clock = DeviceClock(config_.device_clock, realtime_now_ns());
  }
  impl_->frame_index = 0;
  ArvGvFakeCamera* gv_camera = arv_gv_fake_camera_new_full(config_.interface.c_str(),
                                                           config_.serial_number.c_str(), xml_path.c_str());
  std::error_code ignored;
  std::filesystem::remove(xml_path, ignored);
  if (gv_camera == nullptr) throw std::runtime_error("GigECameraServer: Aravis cannot create the GigE camera");
  if (!arv_gv_fake_camera_is_running(gv_camera)) {
    g_object_unref(gv_camera);
    throw std::runtime_error("GigECameraServer: Aravis cannot serve a GigE Vision camera on interface '" +
                             config_.interface + "'");
  }
  if (config_.gvsp_lost_packet_ratio > 0.0) {
    g_object_set(gv_camera, "gvsp-lost-ratio", config_.gvsp_lost_packet_ratio, nullptr);
  }

  ArvFakeCamera* camera = arv_gv_fake_camera_get_fake_camera(gv_camera);
  write_bootstrap_string(camera, kManufacturerNameAddress, config_.vendor_name);
  write_bootstrap_string(camera, kModelNameAddress, config_.model_name);
  arv_fake_camera_write_register(camera, ARV_FAKE_CAMERA_REGISTER_WIDTH, config_.width_px);
  arv_fake_camera_write_register(camera, ARV_FAKE_CAMERA_REGISTER_HEIGHT, config_.height_px);
  arv_fake_camera_write_register(camera, ARV_FAKE_CAMERA_REGISTER_PIXEL_FORMAT,
                                 *pixel_format_value(config_.pixel_format));
  arv_fake_camera_write_register(camera, ARV_FAKE_CAMERA_REGISTER_ACQUISITION_FRAME_PERIOD_US,
                                 static_cast<guint32>(std::lround(1e6 / config_.frame_rate_hz)));
  impl_->camera = camera;
  arv_fake_camera_set_fill_pattern(camera, &Impl::fill_trampoline, impl_.get());
  impl_->gv_camera = gv_camera;
  spdlog::info("GigECameraServer: camera '{}' ({} {}) on {}", config_.serial_number, config_.vendor_name,
               config_.model_name, config_.interface);
}

void GigECameraServer::stop() {
  if (impl_->gv_camera == nullptr) return;
  // Finalizing joins the camera thread and closes its sockets.
  g_object_unref(impl_->gv_camera);
  impl_->gv_camera = nullptr;
}

bool GigECameraServer::running() const { return impl_->gv_camera != nullptr; }

DeviceClock GigECameraServer::device_clock() const {
  std::lock_guard lock(impl_->clock_mutex);
  return impl_->clock;
}

uint64_t GigECameraServer::frames_served() const { return impl_->frames_served.load(); }
uint64_t GigECameraServer::source_errors() const { return impl_->source_errors.load(); }

}  // namespace thermolio::sim::gige
