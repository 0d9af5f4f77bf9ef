// bench_sim_realtime: can the simulator keep up with real time on ONE core? (issue 3: "on one core,
// Avia-rate LiDAR plus the thermal stream in real time with >= 2x headroom".)
//
// On this one thread it computes, in time order, exactly what thermolio-sim computes per simulated second
// (the same objects, built by SimulatedSensors as the live and the record runs build them): every Livox
// point packet at the model's shot rate (LivoxPacketMaker::point_packet from the SceneLidarSource, data
// type 2), every IMU packet (200 Hz) and every thermal frame (ThermalRenderer::render, 640x512, at 50 Hz),
// for S simulated seconds. It prints this thread's CPU time (CLOCK_THREAD_CPUTIME_ID) per simulated second
// for each stream and in total, and headroom = simulated s / CPU s. The machine is shared, so wall time
// mostly measures the neighbours: it is printed, but the headroom is from CPU time. Never fails on time.
//
// Not included (other benches measure them): the sendto() of the Livox datagrams (bench_livox_udp) and the
// GVSP packetisation and sending of the frames (bench_gige), MCAP writing (bench_mcap).
//
// Then, on a separate pass over the first frames, the thermal frame's cost broken down with the public APIs
// (a replica of ThermalRenderer::render, checked bit for bit against it): the pose, the pixel rays rotated to
// world as they are cast (one pass), temperatures (with and without the sun-shadow rays), mirror rays and the
// SceneSample assembly, the edge pixels integrated over their area (EdgeSupersampler), and the imager (Planck
// look-ups, noise, DN); and the LiDAR packet's cost split into the SceneLidarSource's fill (pose
// interpolation, ray cast, range noise) and the packing of the datagram.
//
//   build-*/bin/bench_sim_realtime [--seconds S] [--scene overpass|hall] [--trajectory
//   walk|hold|drone|hall-walk]
//                                  [--time-of-day HH:MM] [--thermal-rate-hz R] [--lidar avia|mid70|horizon]
//                                  [--breakdown-frames N] [--digest]
//
// --digest prints a CRC-32 of every LiDAR packet, every IMU packet and every thermal frame, in the order
// made: two builds that print the same digests made the same output bit for bit (how a speed-up shows it
// changes nothing). The CRC is taken inside the timed loop, so leave it off for the time figures.
#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/camera/PinholeCamera.hpp"
#include "common/util/Crc32.hpp"
#include "sim/app/SimOptions.hpp"
#include "sim/app/SimulatedSensors.hpp"
#include "sim/app/SimulatedWorld.hpp"
#include "sim/livox/LivoxPacketMaker.hpp"
#include "sim/thermal/FastGaussian.hpp"
#include "sim/thermal/PixelRays.hpp"
#include "sim/thermal/ThermalImager.hpp"
#include "sim/trajectory/TrajectoryConfig.hpp"
#include "tests/bench/BenchSupport.hpp"

namespace {

using thermolio::bench::thread_cpu_s;

using namespace thermolio;
using namespace thermolio::sim;
using Clock = std::chrono::steady_clock;

double wall_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

// CPU and wall seconds spent on one stream, and how many items it made.
struct Cost {
  std::uint64_t count = 0;
  double cpu_s = 0, wall_s = 0;
};

template <typename F>
void timed(Cost& cost, F&& f) {
  const double c0 = thread_cpu_s(), w0 = wall_s();
  f();
  cost.cpu_s += thread_cpu_s() - c0;
  cost.wall_s += wall_s() - w0;
  ++cost.count;
}

template <typename F>
double cpu_of(F&& f) {
  const double c0 = thread_cpu_s();
  f();
  return thread_cpu_s() - c0;
}

// CPU time of one reading of both clocks twice (what the loop pays per switch of stream), to say how much of
// the figures is the harness's own clock reading.
double timer_overhead_s() {
  Cost c;
  constexpr int kCalls = 20000;
  const double t0 = thread_cpu_s();
  for (int i = 0; i < kCalls; ++i) timed(c, [] {});
  return (thread_cpu_s() - t0) / kCalls;
}

std::string hhmm(double h) {
  const int minutes = static_cast<int>(std::lround(h * 60.0)) % (24 * 60);
  char buf[8];
  std::snprintf(buf, sizeof buf, "%02d:%02d", minutes / 60, minutes % 60);
  return buf;
}

void print_load(const char* when) {
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3)
    std::printf("load average %s: %.2f %.2f %.2f\n", when, load[0], load[1], load[2]);
}

}  // namespace

int main(int argc, char** argv) {
  SimOptions o;
  double seconds = 10.0;
  std::string time_of_day;
  int breakdown_frames = 25;
  bool digest = false;
  CLI::App app{
      "bench_sim_realtime: the simulator's LiDAR + IMU + thermal streams on one thread vs real time"};
  app.add_option("--seconds", seconds, "Simulated seconds")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--scene", o.world.scene, "overpass, hall, or a scene YAML file")->capture_default_str();
  auto* trajectory =
      app.add_option("--trajectory", o.world.trajectory,
                     "walk, hold, drone, hall-walk or a YAML file (default: walk; hall-walk for "
                     "--scene hall)");
  app.add_option("--time-of-day", time_of_day,
                 "Start at this local time (HH:MM) instead of the trajectory's");
  app.add_option("--thermal-rate-hz", o.thermal_frame_rate_hz, "Thermal frame rate")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 200.0));
  app.add_option("--lidar", o.lidar_model, "LiDAR model")
      ->capture_default_str()
      ->check(CLI::IsMember({"avia", "mid70", "horizon"}));
  app.add_flag("--thermal-edge-integration", o.thermal_edge_integration,
               "Edge pixels integrate their area (thermolio-sim's option of the same name)");
  app.add_option("--breakdown-frames", breakdown_frames, "Frames of the thermal cost breakdown (0: skip)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  app.add_flag("--digest", digest,
               "Print a CRC-32 of every packet and frame made (to compare builds bit for bit; costs time)");
  CLI11_PARSE(app, argc, argv);

  try {
    if (trajectory->count() == 0 && o.world.scene == "hall") o.world.trajectory = "hall-walk";
    if (!time_of_day.empty()) o.world.time_of_day_override_h = parse_time_of_day_h(time_of_day);
    o.lidar_data_type = 2;  // Cartesian, single return: what the daemon's config asks for

    // --- Set-up, as RecordRun.cpp does it (not part of the per-second cost). ---
    const double setup_cpu0 = thread_cpu_s();
    const SimulatedWorld world(o.world, simulated_rig(o));
    SimulatedSensors sensors(world, o);  // what thermolio-sim --live and --record build
    const LivoxSetup& livox = sensors.livox;
    LivoxPacketMaker maker(livox.emulator, sensors.points, sensors.livox_imu());
    ThermalRenderer& thermal = sensors.thermal;
    const ThermalImagerConfig imager = imager_config(o, world.rig().camera.intrinsics);
    const double setup_cpu_s = thread_cpu_s() - setup_cpu0;

    std::printf(
        "bench_sim_realtime: scene %s (%zu surfaces, %zu triangles), trajectory %s, %.1f simulated s from "
        "%s to %s local time\n",
        world.scene().name().c_str(), world.scene().surface_count(), world.scene().triangle_count(),
        world.trajectory_path().c_str(), seconds, hhmm(world.time_of_day_h(0.0)).c_str(),
        hhmm(world.time_of_day_h(seconds)).c_str());
    std::printf(
        "LiDAR %s: %.0f shots/s, %zu shots per data-type-2 packet, IMU %s; thermal %dx%d at %.1f Hz\n",
        std::string(livox.model.name).c_str(), maker.shot_rate_hz(), maker.shots_per_packet(),
        livox.model.has_imu ? "200 Hz" : "none", thermal.width_px(), thermal.height_px(),
        o.thermal_frame_rate_hz);
    std::printf("set-up (scene BVH, temperature field, trajectory, tables): %.2f CPU s, not counted below\n",
                setup_cpu_s);
    print_load("before");
    const double overhead_s = timer_overhead_s();

    // --- The simulated seconds, in time order as the record mode runs them. ---
    const double frame_period_s = 1.0 / o.thermal_frame_rate_hz;
    std::vector<std::uint16_t> pixels(std::size_t(thermal.width_px()) * thermal.height_px());
    Cost lidar_cost, imu_cost, thermal_cost;
    util::Crc32 lidar_crc, imu_crc, thermal_crc;
    std::uint64_t packet = 0, imu_index = 0, frame = 0, bytes_made = 0, pixel_sum = 0;
    const double run_cpu0 = thread_cpu_s(), run_wall0 = wall_s();
    // The clocks are read when the stream changes, not around every item: CLOCK_THREAD_CPUTIME_ID is a system
    // call (a few us here), which would be a tenth of a LiDAR packet's cost. Runs of LiDAR packets between
    // two IMU packets are ~12 long.
    Cost* running = nullptr;
    double run_c0 = 0, run_w0 = 0;
    const auto switch_to = [&](Cost* next) {
      if (next == running) return;
      const double c = thread_cpu_s(), w = wall_s();
      if (running) {
        running->cpu_s += c - run_c0;
        running->wall_s += w - run_w0;
      }
      running = next;
      run_c0 = c;
      run_w0 = w;
    };
    while (true) {
      const double t_lidar = maker.packet_first_shot_time_s(packet);
      const double t_imu = livox.model.has_imu ? maker.imu_time_s(imu_index) : INFINITY;
      const double t_frame = double(frame) * frame_period_s;
      const double t = std::min({t_lidar, t_imu, t_frame});
      if (t >= seconds) break;
      if (t == t_lidar) {
        switch_to(&lidar_cost);
        const livox::Bytes bytes = maker.point_packet(packet, 0);
        bytes_made += bytes.size();
        if (digest) lidar_crc.update(bytes);
        ++lidar_cost.count;
        ++packet;
      } else if (t == t_imu) {
        switch_to(&imu_cost);
        const livox::Bytes bytes = maker.imu_packet(imu_index, 0);
        bytes_made += bytes.size();
        if (digest) imu_crc.update(bytes);
        ++imu_cost.count;
        ++imu_index;
      } else {
        switch_to(&thermal_cost);
        thermal.render(t, pixels);
        pixel_sum += pixels[pixels.size() / 2];
        if (digest)
          thermal_crc.update(std::span<const std::uint8_t>(
              reinterpret_cast<const std::uint8_t*>(pixels.data()), pixels.size() * sizeof(std::uint16_t)));
        ++thermal_cost.count;
        ++frame;
      }
    }
    switch_to(nullptr);
    const std::uint64_t switches =
        imu_cost.count * 2 + thermal_cost.count * 2;  // about: each interrupts a run
    const double run_cpu_s = thread_cpu_s() - run_cpu0, run_wall_s = wall_s() - run_wall0;
    print_load("after");

    std::printf(
        "\none thread, per simulated second (CPU = CLOCK_THREAD_CPUTIME_ID; wall is printed for reference "
        "only: the machine is shared and loaded, so the headroom is from CPU time)\n");
    std::printf("  %-34s %8s %14s %14s %16s %10s\n", "stream", "count", "CPU s / sim s", "wall s / sim s",
                "CPU per item", "headroom");
    const auto row = [&](const char* name, const Cost& c, const char* unit) {
      const double per_item = c.count ? c.cpu_s / double(c.count) : 0.0;
      const double scale = std::string(unit) == "us" ? 1e6 : 1e3;
      char item[32];
      std::snprintf(item, sizeof item, "%.1f %s", per_item * scale, unit);
      std::printf("  %-34s %8llu %14.4f %14.4f %16s %9.1fx\n", name, static_cast<unsigned long long>(c.count),
                  c.cpu_s / seconds, c.wall_s / seconds, item, c.cpu_s > 0 ? seconds / c.cpu_s : INFINITY);
    };
    row("LiDAR point packets (type 2)", lidar_cost, "us");
    row("IMU packets", imu_cost, "us");
    row("thermal frames (render)", thermal_cost, "ms");
    const double total_cpu_s = lidar_cost.cpu_s + imu_cost.cpu_s + thermal_cost.cpu_s;
    const double total_wall_s = lidar_cost.wall_s + imu_cost.wall_s + thermal_cost.wall_s;
    std::printf("  %-34s %8llu %14.4f %14.4f %16s %9.2fx\n", "total",
                static_cast<unsigned long long>(packet + imu_index + frame), total_cpu_s / seconds,
                total_wall_s / seconds, "", seconds / total_cpu_s);
    std::printf(
        "  whole loop incl. the harness: %.4f CPU s / sim s (%.4f wall); the clocks cost %.2f us a reading "
        "pair, ~%.4f CPU s / sim s of the figures above\n",
        run_cpu_s / seconds, run_wall_s / seconds, overhead_s * 1e6, overhead_s * double(switches) / seconds);
    std::printf(
        "\nHEADROOM (one core, CPU time): %.2fx real time -> %s the issue's target of >= 2x "
        "(wall clock on this loaded machine: %.2fx)\n",
        seconds / total_cpu_s, seconds / total_cpu_s >= 2.0 ? "meets" : "MISSES", seconds / total_wall_s);
    std::printf("thermal frames per CPU second: %.1f (at %.0f Hz the camera alone uses %.0f %% of a core)\n",
                double(frame) / thermal_cost.cpu_s, o.thermal_frame_rate_hz,
                100.0 * thermal_cost.cpu_s / seconds);
    std::printf("(checksums so nothing is optimised away: %llu bytes, %llu)\n",
                static_cast<unsigned long long>(bytes_made), static_cast<unsigned long long>(pixel_sum));
    if (digest)
      std::printf("DIGEST (CRC-32 of everything made, in order): LiDAR %08x, IMU %08x, thermal %08x\n",
                  lidar_crc.value(), imu_crc.value(), thermal_crc.value());

    // --- Where a thermal frame's time goes: a replica of ThermalRenderer::render from the public APIs. ---
    if (breakdown_frames > 0) {
      const int n = std::min<int>(breakdown_frames, std::max<int>(1, int(frame)));
      SimulatedSensors fresh(world, o);  // a renderer at the start of its noise stream, a LiDAR source
      ThermalRenderer& reference = fresh.thermal;
      ThermalImager replica_imager(imager);
      const PixelRays rays(camera::PinholeCamera(world.rig().camera.intrinsics));
      const TemperatureFieldConfig no_shadow_config{false, TemperatureFieldConfig{}.shadow_ray_offset_m};
      const TemperatureField no_shadows(world.scene(), world.caster(), no_shadow_config);
      const std::size_t np = rays.rays().size();
      std::vector<Eigen::Vector3f> dirs(np);
      std::vector<RayHit> hits(np);
      std::vector<SurfaceSample> samples(np), samples_no_shadow(np);
      std::vector<SceneSample> scene(np);
      MirrorScratch mirror_scratch;
      EdgeSupersamplerConfig edge_config;
      edge_config.enabled = o.thermal_edge_integration;
      EdgeSupersampler edges(rays, replica_imager.truth_model().table(), edge_config);
      std::vector<std::uint16_t> ref_pixels(np), rep_pixels(np);
      double c_dirs = 0, c_cast = 0, c_temp = 0, c_temp_noshadow = 0, c_assemble = 0, c_edges = 0, c_imager = 0,
             c_ref = 0;
      std::size_t hit_count = 0, lit_count = 0, mirror_count = 0, edge_count = 0;
      bool identical = true, tiled_identical = true;
      const radiometry::BandRadianceTable& table = replica_imager.truth_model().table();
      FastGaussian gauss(12345);
      double c_lookups = 0, c_noise = 0, c_tiled = 0, sink = 0;
      std::size_t second_lookups = 0, repeats = 0;
      constexpr std::size_t kTile = 2048;
      std::vector<Eigen::Vector3f> tile_dirs(kTile);
      std::vector<RayHit> tile_hits(kTile);
      std::vector<SurfaceSample> samples_tiled(np);
      const float max_distance_m = 1000.0f;  // ThermalRenderer's
      // Frame -1 is a warm-up (first touch of every buffer, page faults): frame 0 rendered once more by both
      // renderer and replica (so their noise streams stay in step), then the sums start from zero.
      for (int k = -1; k < n; ++k) {
        if (k == 0) {
          c_dirs = c_cast = c_temp = c_temp_noshadow = c_assemble = c_edges = c_imager = c_ref = 0;
          c_lookups = c_noise = c_tiled = 0;
          hit_count = lit_count = mirror_count = edge_count = second_lookups = repeats = 0;
        }
        const double t = double(std::max(k, 0)) * frame_period_s;
        c_ref += cpu_of([&] { reference.render(t, ref_pixels); });
        // The pose, then the pixel rays rotated to world as they are cast (one pass, as the renderer does).
        c_dirs += cpu_of([&] {
          const Eigen::Isometry3d pose = world.T_world_cam(t);
          sink += pose.translation().x();
        });
        const Eigen::Vector3f origin = world.T_world_cam(t).translation().cast<float>();
        const Eigen::Matrix3f R_cam = world.T_world_cam(t).rotation().cast<float>();
        c_cast +=
            cpu_of([&] { world.caster().intersect(origin, R_cam, rays.rays(), dirs, hits, max_distance_m); });
        const double tod = world.time_of_day_h(t);
        TemperatureField::Snapshot now = world.field().at(tod);
        c_temp += cpu_of([&] {
          now = world.field().at(tod);
          now.sample(hits, samples);
        });
        c_temp_noshadow += cpu_of([&] { no_shadows.at(tod).sample(hits, samples_no_shadow); });
        std::size_t mirrors_now = 0;
        c_assemble += cpu_of([&] {
          mirrors_now = assemble_scene_samples(world.caster(), now, dirs, hits, samples, max_distance_m, scene,
                                               mirror_scratch);
        });
        c_edges += cpu_of([&] {
          const Eigen::Matrix3f R = world.T_world_cam(t).rotation().cast<float>();
          edge_count += edges.apply(world.caster(), now, R, origin, hits, max_distance_m, scene);
        });
        c_imager += cpu_of([&] { replica_imager.render(scene, t, rep_pixels); });
        identical = identical && ref_pixels == rep_pixels;

        // The imager's parts, from its public pieces: the L(T) look-ups it makes (object, and reflected where
        // eps < 1) and the noise draws with their sigma; and how often a pixel repeats the previous pixel's
        // temperatures (sky, uniform surfaces), i.e. what the imager's last-value reuse skips.
        c_lookups += cpu_of([&] {
          double sum = 0;
          for (std::size_t i = 0; i < np; ++i) {
            const SceneSample& sc = scene[i];
            double l = table.radiance_w_m2_sr(sc.object_temperature_c);
            if (sc.emissivity != 1.0)
              l = sc.emissivity * l +
                  (1.0 - sc.emissivity) * table.radiance_w_m2_sr(sc.reflected_temperature_c);
            sum += l;
          }
          sink += sum;
        });
        c_noise += cpu_of([&] {
          double sum = 0;
          const double l = table.radiance_w_m2_sr(20.0);
          for (std::size_t i = 0; i < np; ++i)
            sum += replica_imager.noise_sigma_dn(l + 1e-9 * double(i)) * gauss.next();
          sink += sum;
        });
        for (std::size_t i = 0; i < np; ++i) {
          if (scene[i].emissivity != 1.0) ++second_lookups;
          if (i > 0 && scene[i].object_temperature_c == scene[i - 1].object_temperature_c &&
              scene[i].reflected_temperature_c == scene[i - 1].reflected_temperature_c &&
              scene[i].emissivity == scene[i - 1].emissivity)
            ++repeats;
        }

        // The geometry stages in tiles (rotate, cast, sample, all in cache), the same public calls as above.
        c_tiled += cpu_of([&] {
          const Eigen::Isometry3d pose = world.T_world_cam(t);
          const Eigen::Matrix3f R = pose.rotation().cast<float>();
          const TemperatureField::Snapshot tile_now = world.field().at(tod);
          for (std::size_t begin = 0; begin < np; begin += kTile) {
            const std::size_t m = std::min(kTile, np - begin);
            for (std::size_t i = 0; i < m; ++i) tile_dirs[i] = R * rays.rays()[begin + i];
            const std::span<RayHit> th(tile_hits.data(), m);
            world.caster().intersect(origin, std::span<const Eigen::Vector3f>(tile_dirs.data(), m), th,
                                     max_distance_m);
            tile_now.sample(th, std::span<SurfaceSample>(samples_tiled.data() + begin, m));
          }
        });
        for (std::size_t i = 0; i < np; ++i)
          tiled_identical = tiled_identical && samples_tiled[i].temperature_c == samples[i].temperature_c;
        for (std::size_t i = 0; i < np; ++i) {
          hit_count += hits[i].hit();
          lit_count += samples[i].sun_fraction > 0;
        }
        mirror_count += mirrors_now;
      }
      const double parts = c_dirs + c_cast + c_temp + c_assemble + c_edges + c_imager;
      const double to_ms = 1e3 / n;
      std::printf(
          "\nthermal frame breakdown, first %d frames (%s..%s local), CPU ms per frame; the replica's frames "
          "are "
          "%s ThermalRenderer's:\n",
          n, hhmm(world.time_of_day_h(0)).c_str(),
          hhmm(world.time_of_day_h((n - 1) * frame_period_s)).c_str(),
          identical ? "bit for bit identical to"
                    : "NOT identical to (the breakdown is of different work than)");
      const auto part = [&](const char* name, double c) {
        std::printf("  %-58s %8.2f ms %6.1f %%\n", name, c * to_ms, 100.0 * c / parts);
      };
      part("camera pose at the frame's time", c_dirs);
      part("pixel rays to world + primary cast (one pass, 16-ray packets)", c_cast);
      part("temperatures: field snapshot + sample (incl. sun-shadow rays)", c_temp);
      part("mirror rays + SceneSample assembly", c_assemble);
      part("edge pixels: 4 sub-pixel rays each (EdgeSupersampler)", c_edges);
      part("imager: Planck look-ups, noise, DN (ThermalImager::render)", c_imager);
      std::printf("  %-58s %8.2f ms (ThermalRenderer::render on the same frames: %.2f ms)\n", "sum",
                  parts * to_ms, c_ref * to_ms);
      std::printf(
          "  temperatures without the shadow rays would cost %.2f ms (shadow rays: %.2f ms); %.1f %% of "
          "pixels "
          "hit, %.1f %% sunlit, %.0f mirror rays per frame\n",
          c_temp_noshadow * to_ms, (c_temp - c_temp_noshadow) * to_ms,
          100.0 * double(hit_count) / double(np * n), 100.0 * double(lit_count) / double(np * n),
          double(mirror_count) / n);
      std::printf("  %.0f edge pixels per frame integrated over their area (%.2f %% of the image)\n",
                  double(edge_count) / n, 100.0 * double(edge_count) / double(np * n));

      std::printf(
          "  imager's parts, measured outside it: L(T) for every pixel without reuse %.2f ms (%.1f %% of\n"
          "  pixels need the second, reflected one), noise sigma + draw %.2f ms; %.1f %% of pixels repeat "
          "the\n"
          "  previous pixel's sample (what ThermalImager's last-value reuse of L(T) and sigma skips)\n",
          c_lookups * to_ms, 100.0 * double(second_lookups) / double(np * n), c_noise * to_ms,
          100.0 * double(repeats) / double(np * n));
      std::printf(
          "  geometry in tiles of %zu pixels (rotate + cast + temperatures, in cache): %.2f ms against %.2f "
          "ms "
          "for whole-frame passes (temperatures %s)%s\n",
          kTile, c_tiled * to_ms, (c_dirs + c_cast + c_temp) * to_ms,
          tiled_identical ? "identical" : "DIFFER", sink == 0.123 ? " " : "");

      // LiDAR: the source's fill (pose interpolation, ray cast, range noise) vs the whole packet.
      SceneLidarSource& fill_only = fresh.points;
      const std::uint64_t packets = std::min<std::uint64_t>(
          packet, std::uint64_t(std::llround(maker.shot_rate_hz() / double(maker.shots_per_packet()))));
      std::vector<EmulatedReturn> returns(maker.shots_per_packet() * maker.returns_per_shot());
      const double c_fill = cpu_of([&] {
        for (std::uint64_t p = 0; p < packets; ++p)
          fill_only.fill(p * maker.shots_per_packet(), maker.returns_per_shot(), returns);
      });
      const double per_packet_us = lidar_cost.count ? 1e6 * lidar_cost.cpu_s / double(lidar_cost.count) : 0.0;
      std::printf(
          "LiDAR packet: SceneLidarSource::fill %.1f us of the %.1f us a packet costs in the run above (the "
          "rest "
          "is packing and the packet maker)\n",
          packets ? 1e6 * c_fill / double(packets) : 0.0, per_packet_us);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sim_realtime: %s\n", e.what());
    return 1;
  }
  return 0;
}
