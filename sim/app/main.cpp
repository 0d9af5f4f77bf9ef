// thermolio-sim: simulated scenes and sensors that speak the real wire protocols, with ground truth.
#include <signal.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <thread>

#include "common/rig/RigCalibration.hpp"
#include "common/util/Logging.hpp"
#include "common/util/TextCells.hpp"
#include "common/util/Version.hpp"
#include "sim/app/BlackbodyBenchRun.hpp"
#include "sim/app/CheckerboardViewsRun.hpp"
#include "sim/app/SimRuns.hpp"
#include "sim/app/SimulatedWorld.hpp"
#include "sim/app/TruthFolder.hpp"

namespace {

constexpr int kExitUsage = 2;

std::atomic<bool> g_stop{false};

// How far in front of a surface point the truth looks back at it for the component column: further than the
// 1 cm between a glass pane and the wall behind it, nearer than anything that stands in front of a surface.
constexpr float kComponentLookBackM = 0.03f;

// The structural class of what a sensor in front of the surface point `c` sees there: a ray from
// kComponentLookBackM out along the surface's normal back to it. Mostly c's own surface; where two surfaces
// lie closer than the voxels' noise (a window 1 cm in front of its wall) it is the front one, whichever of
// the two is nearer to the point, since only the front one is ever measured.
std::string seen_component(const thermolio::sim::SimulatedWorld& world,
                           const thermolio::sim::ClosestSurfacePoint& c) {
  using namespace thermolio::sim;
  std::size_t id = std::size_t(c.surface_id);
  const Ray back{c.point + kComponentLookBackM * c.normal, -c.normal};
  if (const RayHit hit = world.caster().intersect(back, 2.0f * kComponentLookBackM); hit.hit())
    id = std::size_t(hit.surface_id);
  return kSurfaceComponentNames.name_of(world.scene().surface(id).component);
}

// Answers "stamp_ns x y z" lines (world metres) with the true surface temperature there and then, the
// surface (the nearest within the tolerance) and the structural class seen there (seen_component).
int truth_temperature(const std::string& truth_dir, double tolerance_m) {
  using namespace thermolio;
  const sim::TruthRun run = sim::read_truth_run(truth_dir);
  sim::SimulatedWorldConfig wc{run.scene_path, run.trajectory_path, run.time_of_day_override_h};
  const sim::SimulatedWorld world(wc, rig::RigCalibration::load_file(truth_dir + "/rig.yaml"));
  std::string line;
  std::printf("# stamp_ns x_m y_m z_m temperature_c surface distance_m component\n");
  while (std::getline(std::cin, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    long long stamp = 0;
    float x = 0, y = 0, z = 0;
    if (!(in >> stamp >> x >> y >> z)) {
      std::fprintf(stderr, "thermolio-sim truth-temperature: bad line '%s' (want: stamp_ns x y z)\n", line.c_str());
      return kExitUsage;
    }
    const double t_s = double(stamp - run.epoch_ns) * 1e-9;
    const auto truth = world.field().true_temperature({x, y, z}, world.time_of_day_h(t_s), float(tolerance_m));
    if (!truth) {
      std::printf("%lld %g %g %g nan - - -\n", stamp, x, y, z);
    } else {
      std::printf("%lld %g %g %g %.4f %s %.4f %s\n", stamp, x, y, z, truth->sample.temperature_c,
                  world.scene().surface(std::size_t(truth->where.surface_id)).name.c_str(), truth->where.distance_m,
                  seen_component(world, truth->where).c_str());
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace thermolio;
  sim::SimOptions o;
  std::string log_level = "info";
  std::string time_of_day;
  CLI::App app{
      "thermolio-sim: a simulated Thermo-LIO rig (Livox LiDAR + IMU, LWIR camera) moving through a scene.\n"
      "  --record FILE.mcap  as fast as possible: raw/lidar, raw/imu, raw/thermal into FILE.mcap and the ground\n"
      "                      truth (trajectory.tum, rig.yaml, run.yaml) into FILE.truth/\n"
      "  --live              real time on the wire: a Livox SDK1 device over UDP and a GigE Vision camera\n"
      "                      (Aravis) on --interface, for thermolio-daemon -c deploy/config/sim.yaml\n"
      "Same options and seed: the same data, in both modes."};
  app.set_version_flag("--version", std::string(util::software_version()));
  app.add_option("--scene", o.world.scene, "Scene: overpass, hall, or a scene YAML file (sim/scenes/README.md)")
      ->capture_default_str();
  app.add_option("--trajectory", o.world.trajectory,
                 "Trajectory: walk, hold, drone, hall-walk, or a YAML file (sim/trajectories/README.md)")
      ->capture_default_str();
  app.add_option("--duration", o.duration_s, "Seconds to simulate (--live: 0 = until interrupted)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 86400.0));
  auto* record = app.add_option("--record", o.record_path, "Record as fast as possible into this MCAP file");
  auto* live = app.add_flag("--live", o.live, "Serve the sensors on the wire in real time");
  record->excludes(live);
  app.add_option("--truth", o.truth_directory, "Ground-truth folder (default for --record: FILE.truth)");
  app.add_option("--time-of-day", time_of_day, "Start at this local time (HH:MM) instead of the trajectory's");
  app.add_option("--device-id", o.device_id, "device_id of recorded samples")->capture_default_str();
  app.add_option("--seed", o.seed, "Seed of every noise source")->capture_default_str();
  app.add_option("--lidar", o.lidar_model, "LiDAR model: avia, mid70, horizon")
      ->capture_default_str()
      ->check(CLI::IsMember({"avia", "mid70", "horizon"}));
  app.add_option("--lidar-data-type", o.lidar_data_type, "Livox point data type 0..5")
      ->capture_default_str()
      ->check(CLI::Range(0, 5));
  app.add_option("--lidar-range-noise-m", o.lidar_range_noise_m, "Range noise, 1 sigma")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--lidar-clock-offset-s", o.lidar_clock_offset_s, "LiDAR device clock at power-on")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--lidar-clock-drift-ppm", o.lidar_clock_drift_ppm, "LiDAR clock rate error")
      ->capture_default_str()
      ->check(CLI::Range(-500.0, 500.0));
  app.add_option("--broadcast-code", o.broadcast_code, "Livox broadcast code (serial), at most 15 characters")
      ->capture_default_str();
  app.add_option("--lidar-packet-loss", o.lidar_packet_loss,
                 "Fraction of LiDAR point packets lost on the way to the host (which ones follows from --seed)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--imu", o.imu,
                 "IMU: auto (the LiDAR's built-in one, else --record: external; --live: none), builtin, external "
                 "(a separate 200 Hz IMU at the body origin, rig.yaml's T_imu_lidar from the LiDAR; --live: a "
                 "flight controller's MAVLink stream to --mavlink-port), none")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "builtin", "external", "none"}));
  app.add_option("--thermal-rate-hz", o.thermal_frame_rate_hz,
                 "Thermal frame rate (the paper: 50 Hz); 0: no camera (no raw/thermal, no GigE camera live)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& v) {
            double hz = -1;
            try {
              hz = std::stod(v);
            } catch (const std::exception&) {
            }
            return hz == 0.0 || (hz >= 0.1 && hz <= 200.0) ? std::string() : "0 (no camera) or 0.1 .. 200";
          },
          "0 or 0.1..200"));
  app.add_option("--thermal-format", o.thermal_pixel_format, "Mono16 or Mono14")
      ->capture_default_str()
      ->check(CLI::IsMember({"Mono16", "Mono14"}));
  app.add_option("--netd-mk", o.thermal_netd_mk, "Camera NETD in mK (0: no temporal noise)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  app.add_option("--fpn-sigma-dn", o.thermal_fpn_sigma_dn, "Slow fixed-pattern noise, DN (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  app.add_option("--offset-drift-dn-per-min", o.thermal_offset_drift_dn_per_min, "Camera offset drift")
      ->capture_default_str();
  app.add_flag("--thermal-edge-integration", o.thermal_edge_integration,
               "Pixels on edges between surfaces integrate their area (4 sub-pixel rays), as a detector does: "
               "edges to 1/8 px instead of to the pixel; for calibration scenes (costs CPU)");
  app.add_option("--camera-clock-offset-s", o.camera_clock_offset_s, "Camera device clock at start")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--camera-clock-drift-ppm", o.camera_clock_drift_ppm, "Camera clock rate error")
      ->capture_default_str()
      ->check(CLI::Range(-500.0, 500.0));
  app.add_option("--camera-serial", o.camera_serial, "GigE camera serial number")->capture_default_str();
  std::string blackbody_set_points;
  app.add_option("--blackbody-set-points", blackbody_set_points,
                 "Blackbody mode: the camera sees a simulated extended blackbody (emissivity --blackbody-emissivity, "
                 "80 % of the view, in a room at --blackbody-ambient-c) stepping through these set temperatures, "
                 "from:step:to and/or a,b,c in C, each held --blackbody-dwell-s, instead of the scene (LiDAR and IMU "
                 "go on in the scene). The schedule goes into the truth folder as blackbody-schedule.csv "
                 "(thermolio-calib radiometric --references). --record without --duration: the schedule's length");
  app.add_option("--blackbody-dwell-s", o.blackbody.dwell_s, "Blackbody mode: seconds at each set point")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 86400.0));
  app.add_option("--blackbody-time-constant-s", o.blackbody.time_constant_s,
                 "Blackbody mode: the source's first-order settling time constant")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 86400.0));
  app.add_option("--blackbody-emissivity", o.blackbody.source_emissivity, "Blackbody mode: the source's emissivity")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1.0));
  app.add_option("--blackbody-ambient-c", o.blackbody.ambient_temperature_c,
                 "Blackbody mode: the room's temperature (the background, and what the source reflects)")
      ->capture_default_str()
      ->check(CLI::Range(-50.0, 100.0));
  app.add_option("--interface", o.interface, "Live: address (or interface name) to serve on")->capture_default_str();
  app.add_option("--broadcast-address", o.broadcast_address,
                 "Live: where Livox discovery broadcasts go (255.255.255.255 on a LAN; loopback has no broadcast)")
      ->capture_default_str();
  app.add_option("--broadcast-port", o.broadcast_port, "Live: Livox broadcast port")->capture_default_str();
  app.add_option("--command-port", o.command_port, "Live: Livox command port")->capture_default_str();
  app.add_option("--mavlink-port", o.mavlink_port,
                 "Live, --imu external: UDP port of the companion computer the flight controller streams MAVLink "
                 "to (on --interface; PX4's onboard link: 14540)")
      ->capture_default_str();
  app.add_option("--mavlink-message", o.mavlink_message,
                 "Live, --imu external: the IMU message streamed, highres_imu (PX4) or scaled_imu (ArduPilot)")
      ->capture_default_str()
      ->check(CLI::IsMember({"highres_imu", "scaled_imu"}));
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->capture_default_str();
  auto* truth = app.add_subcommand("truth-temperature",
                                   "Read 'stamp_ns x y z' lines on stdin, print the true surface temperature "
                                   "there at that time (from a run's truth folder)");
  std::string truth_dir;
  double tolerance_m = 0.05;
  truth->add_option("--truth", truth_dir, "The run's FILE.truth folder")->required()->check(CLI::ExistingDirectory);
  truth->add_option("--tolerance-m", tolerance_m, "Largest distance from a surface")->capture_default_str();
  auto* bench = app.add_subcommand("blackbody-bench",
                                   "The radiometric calibration bench (an extended blackbody stepping "
                                   "through set points, sim/calib/blackbody) "
                                   "into folders of 16-bit PNG frames with references.csv (the input of "
                                   "thermolio-calib radiometric --images), "
                                   "the camera's truth in OUT/truth/rig.yaml");
  sim::BlackbodyBenchOptions bb;
  std::vector<std::string> bench_series;
  bench->add_option("--out", bb.out_dir, "Folder for the series and the truth")->required();
  bench
      ->add_option(
          "--series", bench_series,
          "NAME=LIST: a series into OUT/NAME, LIST the set points in order (from:step:to and/or a,b,c in "
          "C; repeats allowed); several --series run one after the other on the same bench")
      ->required();
  bench->add_option("--seed", bb.seed, "Seed of the camera's noise")->capture_default_str();
  bench->add_option("--netd-mk", bb.netd_mk, "Camera NETD")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  bench->add_option("--fpn-sigma-dn", bb.fpn_sigma_dn, "Fixed-pattern noise")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  bench->add_option("--offset-drift-dn-per-min", bb.offset_drift_dn_per_min, "Camera offset drift")
      ->capture_default_str();
  bench->add_option("--source-emissivity", bb.source_emissivity, "The blackbody's emissivity")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1.0));
  bench->add_option("--ambient-c", bb.ambient_temperature_c, "The room's temperature")
      ->capture_default_str()
      ->check(CLI::Range(-50.0, 100.0));
  bench
      ->add_option("--time-constant-s", bb.time_constant_s, "The source's first-order settling time constant")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  bench->add_option("--dwell-s", bb.dwell_s, "Time at each set point")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  bench->add_option("--frame-interval-s", bb.frame_interval_s, "One frame every this long during a dwell")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  auto* views = app.add_subcommand(
      "checkerboard-views",
      "A heated checkerboard at random poses through the simulator's true camera (sim/calib/checkerboard) "
      "into "
      "OUT/frames/*.png (the input of thermolio-calib intrinsic --images), the truth (rig, true corners) in "
      "OUT/truth/");
  sim::CheckerboardViewsOptions cv_options;
  std::string board_squares = "9x7";
  views->add_option("--out", cv_options.out_dir, "Folder for the frames and the truth")->required();
  views->add_option("--views", cv_options.views, "Number of views")
      ->capture_default_str()
      ->check(CLI::Range(1, 500));
  views->add_option("--seed", cv_options.seed, "Seed of the poses and the noise")->capture_default_str();
  views->add_option("--netd-mk", cv_options.netd_mk, "Camera NETD")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  views->add_option("--board-squares", board_squares, "Squares COLSxROWS (8x6 inner corners: 9x7)")
      ->capture_default_str();
  views->add_option("--square-m", cv_options.board.square_m, "Square size")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
    if (!time_of_day.empty()) o.world.time_of_day_override_h = sim::parse_time_of_day_h(time_of_day);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-sim: --time-of-day: %s\n", e.what());
    return kExitUsage;
  }
  try {
    if (!blackbody_set_points.empty()) {
      o.blackbody.set_points_c = sim::parse_blackbody_set_points(blackbody_set_points);
      o.blackbody.validate();
      if (o.thermal_frame_rate_hz <= 0) throw std::invalid_argument("--blackbody-set-points needs a camera (--thermal-rate-hz > 0)");
      if (app.count("--duration") == 0 && !o.record_path.empty()) o.duration_s = sim::blackbody_schedule_end_s(o.blackbody);
    } else if (app.count("--blackbody-dwell-s") + app.count("--blackbody-time-constant-s") +
                   app.count("--blackbody-emissivity") + app.count("--blackbody-ambient-c") > 0) {
      throw std::invalid_argument("the --blackbody-* options need --blackbody-set-points");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-sim: %s\n", e.what());
    return kExitUsage;
  }
  try {
    util::setup_logging("thermolio-sim", log_level);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-sim: --log-level: %s\n", e.what());
    return kExitUsage;
  }
  try {
    if (*truth) return truth_temperature(truth_dir, tolerance_m);
    if (*bench) {
      for (const std::string& text : bench_series) {
        const std::size_t eq = text.find('=');
        if (eq == std::string::npos || eq == 0) {
          std::fprintf(stderr, "thermolio-sim blackbody-bench: --series '%s': want NAME=LIST\n",
                       text.c_str());
          return kExitUsage;
        }
        bb.series.push_back({text.substr(0, eq),
                             util::parse_number_list(text.substr(eq + 1), "--series " + text.substr(0, eq))});
      }
      const sim::BlackbodyBenchReport r = sim::run_blackbody_bench(bb);
      spdlog::info("blackbody bench: {} frames in {}, truth {}", r.frames, bb.out_dir, r.truth_rig);
      return 0;
    }
    if (*views) {
      int cols = 0, rows = 0;
      char x = 0;
      std::istringstream in(board_squares);
      const std::string allowed = sim::checkerboard_squares_check().allowed();
      if (!(in >> cols >> x >> rows) || x != 'x' || !in.eof() ||
          !sim::checkerboard_squares_check().refusal(cols).empty() ||
          !sim::checkerboard_squares_check().refusal(rows).empty()) {
        std::fprintf(stderr,
                     "thermolio-sim checkerboard-views: --board-squares '%s': want COLSxROWS, each %s\n",
                     board_squares.c_str(), allowed.c_str());
        return kExitUsage;
      }
      cv_options.board.squares_cols = cols;
      cv_options.board.squares_rows = rows;
      sim::run_checkerboard_views(cv_options);
      return 0;
    }
    if (o.record_path.empty() && !o.live) {
      std::fprintf(stderr, "thermolio-sim: say --record FILE.mcap or --live (see --help)\n");
      return kExitUsage;
    }
    if (!o.record_path.empty()) {
      if (o.duration_s <= 0) {
        std::fprintf(stderr, "thermolio-sim: --record needs --duration > 0\n");
        return kExitUsage;
      }
      const sim::RecordReport r = sim::record_run(o);
      spdlog::info("{}: {:.1f} s simulated in {:.1f} s ({:.1f}x real time, {:.1f} s CPU): {} LiDAR packets ({} lost), "
                   "{} IMU samples, {} thermal frames, {:.1f} MB; truth in {}",
                   o.record_path, r.simulated_s, r.wall_s, r.simulated_s / std::max(r.wall_s, 1e-9), r.cpu_s,
                   r.lidar_packets, r.lidar_packets_lost, r.imu_samples, r.thermal_frames, double(r.file_bytes) / 1e6,
                   o.truth_directory.empty() ? o.record_path + ".truth" : o.truth_directory);
      return 0;
    }
    // Live: SIGINT/SIGTERM end the run cleanly (the truth is written at the end).
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);
    std::thread waiter([&] {
      int sig = 0;
      sigwait(&signals, &sig);
      spdlog::info("signal {}: stopping", sig);
      g_stop = true;
    });
    waiter.detach();
    return sim::live_run(o, g_stop);
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 1;
  }
}
