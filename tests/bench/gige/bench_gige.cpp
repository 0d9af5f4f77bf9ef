// The thermal stream end to end over loopback: our simulated GigE Vision camera (sim/gige) read by our
// Aravis driver (daemon/drivers/camera) in one process, at 640 x 512 Mono16 by default. Prints the
// delivered frame rate (frames over wall time, and from the device stamps), drops, and CPU per thread
// (the camera's Aravis thread, Aravis's stream and heartbeat threads, the driver thread), from
// /proc/self/task. It passes or fails on nothing.
#include <dirent.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "daemon/drivers/camera/AravisCamera.hpp"
#include "sim/gige/GigECameraServer.hpp"

namespace {

// CPU seconds (user + system) per thread name, summed over the threads that have that name.
std::map<std::string, double> cpu_by_thread_name() {
  std::map<std::string, double> cpu;
  const double ticks = static_cast<double>(sysconf(_SC_CLK_TCK));
  DIR* tasks = opendir("/proc/self/task");
  if (tasks == nullptr) return cpu;
  while (dirent* entry = readdir(tasks)) {
    if (entry->d_name[0] == '.') continue;
    std::ifstream stat(std::string("/proc/self/task/") + entry->d_name + "/stat");
    std::string line;
    std::getline(stat, line);
    const size_t open = line.find('(');
    const size_t close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    const std::string name = line.substr(open + 1, close - open - 1);
    std::istringstream fields(line.substr(close + 2));
    std::string field;
    double utime = 0;
    double stime = 0;
    for (int index = 3; fields >> field; ++index) {  // field 3 is the state; utime is 14, stime 15
      if (index == 14) utime = std::stod(field);
      if (index == 15) {
        stime = std::stod(field);
        break;
      }
    }
    cpu[name] += (utime + stime) / ticks;
  }
  closedir(tasks);
  return cpu;
}

double load_average_1min() {
  std::ifstream file("/proc/loadavg");
  double load = 0;
  file >> load;
  return load;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace thermolio;
  CLI::App app{"GigE Vision thermal stream over loopback: simulated camera -> Aravis driver"};
  double seconds = 10.0;
  double rate_hz = 50.0;
  uint32_t width = 640;
  uint32_t height = 512;
  uint32_t packet_size = 0;
  app.add_option("--seconds", seconds, "measurement time")->capture_default_str();
  app.add_option("--rate", rate_hz, "frame rate, Hz")->capture_default_str();
  app.add_option("--width", width)->capture_default_str();
  app.add_option("--height", height)->capture_default_str();
  app.add_option("--packet-size", packet_size, "GVSP packet size in bytes (0: the camera's 1400)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::warn);

  sim::gige::GigECameraServerConfig server_config;
  server_config.serial_number = "TLBENCH01";
  server_config.width_px = width;
  server_config.height_px = height;
  server_config.frame_rate_hz = rate_hz;
  // A cheap source, so the figures are the transport's: one add per pixel.
  sim::gige::GigECameraServer server(server_config, [](const sim::gige::FrameRequest& frame) {
    const auto base = static_cast<uint16_t>(frame.frame_index);
    for (size_t i = 0; i < frame.pixels.size(); ++i) frame.pixels[i] = static_cast<uint16_t>(base + i);
  });
  server.start();

  std::atomic<uint64_t> frames{0};
  std::atomic<int64_t> first_device_ns{0};
  std::atomic<int64_t> last_device_ns{0};
  drivers::camera::AravisCameraConfig driver_config;
  driver_config.selector.ip_address = "127.0.0.1";
  driver_config.frame_rate_hz = rate_hz;
  driver_config.width_px = width;
  driver_config.height_px = height;
  driver_config.packet_size_bytes = packet_size;
  drivers::camera::AravisCamera camera(driver_config, [&](drivers::ThermalFrame&& frame) {
    if (frames.fetch_add(1) == 0) first_device_ns = frame.device_stamp_ns;
    last_device_ns = frame.device_stamp_ns;
  });
  camera.start();
  const auto connect_until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (frames.load() < 5 && std::chrono::steady_clock::now() < connect_until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (frames.load() < 5) {
    std::fprintf(stderr, "no frames: %s\n", camera.status().front().detail.c_str());
    return 1;
  }

  const auto cpu_before = cpu_by_thread_name();
  const auto status_before = camera.status().front();
  const uint64_t frames_before = frames.load();
  const int64_t device_before = last_device_ns.load();
  const auto wall_before = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_before).count();
  const uint64_t delivered = frames.load() - frames_before;
  const double device_s = static_cast<double>(last_device_ns.load() - device_before) * 1e-9;
  const auto cpu_after = cpu_by_thread_name();
  const auto status_after = camera.status().front();
  camera.stop();
  server.stop();

  const double mbit_s = static_cast<double>(delivered) * width * height * 2 * 8 / wall_s / 1e6;
  std::printf("GigE loopback, %u x %u Mono16 at %.1f Hz, packet size %s, %.1f s (load average %.2f)\n", width,
              height, rate_hz, packet_size == 0 ? "1400 (camera default)" : std::to_string(packet_size).c_str(),
              wall_s, load_average_1min());
  std::printf("  delivered        %8.2f frames/s over wall time (%llu frames, %.1f Mbit/s of pixels)\n",
              static_cast<double>(delivered) / wall_s, static_cast<unsigned long long>(delivered), mbit_s);
  std::printf("  device stamps    %8.2f frames/s\n", device_s > 0 ? static_cast<double>(delivered) / device_s : 0.0);
  std::printf("  dropped          %8llu   malformed %llu\n",
              static_cast<unsigned long long>(status_after.dropped - status_before.dropped),
              static_cast<unsigned long long>(status_after.malformed - status_before.malformed));
  std::printf("  CPU per thread (%% of one core):\n");
  double total = 0;
  for (const auto& [name, after] : cpu_after) {
    const auto before = cpu_before.find(name);
    const double used = after - (before == cpu_before.end() ? 0.0 : before->second);
    total += used;
    if (used > 0) std::printf("    %-18s %6.1f %%\n", name.c_str(), 100.0 * used / wall_s);
  }
  std::printf("    %-18s %6.1f %%\n", "process total", 100.0 * total / wall_s);
  return 0;
}
