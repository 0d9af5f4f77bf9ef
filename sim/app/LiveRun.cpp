// thermolio-sim --live: the Livox SDK1 emulator and the GigE Vision camera on the wire, in real time.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "common/util/Time.hpp"
#include "sim/app/AheadRenderer.hpp"
#include "sim/app/SimRuns.hpp"
#include "sim/app/SimulatedSensors.hpp"
#include "sim/app/TruthFolder.hpp"
#include "sim/gige/GigECameraServer.hpp"
#include "sim/livox/LivoxEmulator.hpp"
#include "sim/mavlink/FlightControllerEmulator.hpp"

namespace thermolio::sim {

int live_run(const SimOptions& o, const std::atomic<bool>& stop) {
  const SimulatedWorld world(o.world, simulated_rig(o));
  if (!o.truth_directory.empty()) {
    // The rig is stated at once (the daemon of a demo takes it as its calibration: `--rig DIR/rig.yaml`);
    // the end of the run writes it again with the camera clock as it was measured.
    std::filesystem::create_directories(o.truth_directory);
    world.rig().save_file(o.truth_directory + "/rig.yaml");
  }
  SimulatedSensors sensors(world, o);
  const LivoxSetup& livox = sensors.livox;
  ThermalRenderer& thermal = sensors.thermal;

  // Power-on: the emulator's true time 0 is the run's t = 0; its realtime instant anchors the camera too.
  LivoxEmulator emulator(livox.emulator, sensors.points, sensors.livox_imu());
  // An external IMU live is a flight controller's (a drone rig): its MAVLink stream to the companion
  // computer. It boots with the LiDAR (within microseconds: both clocks start here), so the IMU source is
  // asked on the same time axis.
  std::optional<FlightControllerEmulator> flight_controller;
  if (ImuSource* external = sensors.external_imu()) {
    FlightControllerConfig fc;
    fc.bind_address = o.interface;
    fc.bind_port = 0;
    fc.target_address = o.interface;
    fc.target_port = o.mavlink_port;
    fc.imu_message = o.mavlink_message;
    fc.imu_rate_hz = sensors.imu.noise().config().sample_rate_hz;
    flight_controller.emplace(fc, *external);
  }
  const int64_t t0_ns = emulator.true_realtime_ns(std::llround(o.lidar_clock_offset_s * 1e9));
  if (sensors.blackbody) {
    // The controller's schedule, at once: an operator (or a test) needs it while the run goes on.
    const std::string csv = blackbody_schedule_csv(o.blackbody, t0_ns);
    if (!o.truth_directory.empty()) {
      const std::string path = o.truth_directory + "/blackbody-schedule.csv";
      const std::string partial = path + ".partial";
      {
        std::ofstream out(partial, std::ios::trunc);
        out << csv;
        if (!out.flush()) throw std::runtime_error(partial + ": cannot write the blackbody schedule");
      }
      std::filesystem::rename(partial, path);
      spdlog::info("live: blackbody mode, {} set points of {:.0f} s, schedule in {}", o.blackbody.set_points_c.size(),
                   o.blackbody.dwell_s, path);
    } else {
      spdlog::warn("live: blackbody mode without --truth: the schedule is only in this log:\n{}", csv);
    }
  }

  gige::GigECameraServerConfig camera;
  camera.interface = o.interface;
  camera.serial_number = o.camera_serial;
  camera.pixel_format = o.thermal_pixel_format;
  camera.frame_rate_hz = o.thermal_frame_rate_hz;
  camera.width_px = uint32_t(thermal.width_px());
  camera.height_px = uint32_t(thermal.height_px());
  camera.device_clock = {o.camera_clock_offset_s, o.camera_clock_drift_ppm};
  std::mutex render_mutex;
  uint64_t frames_rendered = 0, frames_refused = 0;
  // Blackbody mode: the source's transient is stepped frame by frame (BlackbodyCamera), so while nobody streams
  // the main loop below keeps it up with the clock once a second; otherwise the first request after a long idle
  // time would render every frame period since (minutes of frames while the client waits).
  std::mutex blackbody_mutex;
  std::vector<uint16_t> blackbody_scratch(sensors.blackbody ? std::size_t(thermal.width_px()) * thermal.height_px() : 0);
  AheadRenderer ahead(std::size_t(thermal.width_px()) * std::size_t(thermal.height_px()),
                      [&](int64_t host_time_ns, std::span<uint16_t> pixels) {
                        std::lock_guard lock(blackbody_mutex);
                        sensors.render_thermal(std::max(0.0, double(host_time_ns - t0_ns) * 1e-9), pixels);
                      });
  // Frame rate 0: no camera on the wire at all.
  const bool with_camera = o.thermal_frame_rate_hz > 0;
  const auto default_period_ns = with_camera ? std::llround(1e9 / o.thermal_frame_rate_hz) : 0;
  if (!with_camera) camera.frame_rate_hz = 1.0;  // never served; keeps the config valid
  gige::GigECameraServer server(camera, [&](const gige::FrameRequest& request) {
    std::lock_guard lock(render_mutex);
    if (request.width_px != uint32_t(thermal.width_px()) || request.height_px != uint32_t(thermal.height_px())) {
      // A client changed the region: the simulated sensor has no other size. Send black, say so once.
      if (frames_refused++ == 0) {
        spdlog::warn("camera: client asked for {}x{}, the simulated sensor renders {}x{} only", request.width_px,
                     request.height_px, thermal.width_px(), thermal.height_px());
      }
      std::fill(request.pixels.begin(), request.pixels.end(), uint16_t{0});
      return;
    }
    ahead.frame(request.host_time_ns, default_period_ns, request.pixels);
    ++frames_rendered;
  });

  emulator.start();
  if (flight_controller) {
    flight_controller->start();
    spdlog::info("live: flight controller (PX4, system 1) streaming MAVLink {} at {} Hz from {}:{} to {}:{}",
                 o.mavlink_message, sensors.imu.noise().config().sample_rate_hz, o.interface, flight_controller->port(),
                 o.interface, o.mavlink_port);
  }
  if (with_camera) server.start();
  spdlog::info("live: {} {} broadcasting to {}:{} (commands on {}:{}), IMU {}, packet loss {}, {}; scene {}, "
               "trajectory {}", livox.model.name, o.broadcast_code, o.broadcast_address, o.broadcast_port,
               o.interface, emulator.command_port(), to_string(livox.imu), o.lidar_packet_loss,
               with_camera ? fmt::format("GigE camera {} on {} at {} Hz{}", o.camera_serial, o.interface,
                                         o.thermal_frame_rate_hz, sensors.blackbody ? " looking at the blackbody" : "")
                           : std::string("no camera"),
               world.scene().name(), world.trajectory_path());

  const auto started = std::chrono::steady_clock::now();
  auto next_report = started + std::chrono::seconds(5);
  auto next_blackbody_step = started + std::chrono::seconds(1);
  while (!stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto now = std::chrono::steady_clock::now();
    if (o.duration_s > 0 && now - started >= std::chrono::duration<double>(o.duration_s)) break;
    if (sensors.blackbody && now >= next_blackbody_step) {
      next_blackbody_step += std::chrono::seconds(1);
      std::lock_guard lock(blackbody_mutex);
      sensors.render_thermal(std::max(0.0, double(util::now_ns() - t0_ns) * 1e-9), blackbody_scratch);
    }
    if (now >= next_report) {
      next_report += std::chrono::seconds(5);
      const auto c = emulator.counters();
      const auto host = emulator.connected_host();
      std::lock_guard lock(render_mutex);
      spdlog::info("live: t {:.0f} s, LiDAR host {}, {} point and {} IMU packets sent ({} late, {} lost on "
                   "purpose), camera {} frames ({} rendered ahead, {} while the camera waited)",
                   std::chrono::duration<double>(now - started).count(), host ? host->host_ip : "none",
                   c.point_packets_sent, c.imu_packets_sent, c.packets_skipped_late, c.packets_lost_simulated,
                   frames_rendered,
                   ahead.predicted(), ahead.on_demand());
      if (sensors.blackbody) {
        const double t = double(util::now_ns() - t0_ns) * 1e-9;
        spdlog::info("live: blackbody set point {:.2f} C (t {:.1f} s of the schedule's {:.1f} s)",
                     blackbody_set_point_at(o.blackbody, t), t, blackbody_schedule_end_s(o.blackbody));
      }
    }
  }
  if (with_camera) server.stop();
  if (flight_controller) flight_controller->stop();
  emulator.stop();
  const double elapsed_s = double(util::now_ns() - t0_ns) * 1e-9;
  if (!o.truth_directory.empty()) {
    // The camera's clock started with its server, a little after power-on: state it on the run's time axis.
    SimOptions truth_options = o;
    const gige::DeviceClock clock = server.device_clock();
    if (with_camera) truth_options.camera_clock_offset_s =
        double(clock.device_start_ns()) * 1e-9 -
        double(clock.host_start_ns() - t0_ns) * 1e-9 * (1.0 + o.camera_clock_drift_ppm * 1e-6);
    const SimulatedWorld truth_world(o.world, simulated_rig(truth_options));
    TruthFolder truth(o.truth_directory, truth_world, truth_options, t0_ns);
    for (int64_t k = 0; double(k) / 200.0 <= elapsed_s; ++k) {
      const double t = double(k) / 200.0;
      truth.add_pose(t0_ns + std::llround(t * 1e9), world.T_world_body(t));
    }
    truth.close();
    spdlog::info("ground truth of the live run in {}", o.truth_directory);
  }
  return 0;
}

}  // namespace thermolio::sim
