#include "clients/analyze/FoxgloveCommand.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "clients/analyze/foxglove/BadInput.hpp"
#include "clients/analyze/foxglove/FoxgloveRecording.hpp"

namespace thermolio::analyze {

namespace {

struct FoxgloveOptions {
  std::string input_path, output_path;
  std::string clouds = "thermal";
  std::string map = "growing";
  bool no_images = false;
  bool quiet = false;
  foxglove::FoxgloveConfig config;
};

// "thermal", "lidar", "thermal,lidar", "none" -> the two switches.
void apply_clouds(const std::string& list, foxglove::FoxgloveConfig& config) {
  config.thermal_clouds = list.find("thermal") != std::string::npos;
  config.lidar_clouds = list.find("lidar") != std::string::npos;
}

foxglove::MapMode map_mode(const std::string& name) {
  if (name == "growing") return foxglove::MapMode::Growing;
  if (name == "final") return foxglove::MapMode::Final;
  return foxglove::MapMode::Off;
}

void print_summary(const FoxgloveOptions& o, const foxglove::RecordingConversion& r, double seconds) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(o.output_path, ec);
  std::printf("wrote %s (%.1f MB) in %.1f s: %llu messages copied, %llu Foxglove messages added\n",
              o.output_path.c_str(), ec ? 0.0 : double(bytes) / 1e6, seconds,
              static_cast<unsigned long long>(r.input_messages),
              static_cast<unsigned long long>(r.foxglove_messages));
  std::string devices;
  for (const auto& d : r.devices) devices += (devices.empty() ? "" : ", ") + d;
  std::printf("  rigs: %s%s\n", devices.empty() ? "none named in the channels" : devices.c_str(),
              r.device_prefix ? " (frames and topics prefixed with the device id)" : "");
  for (const auto& [topic, count] : r.counts.written) {
    std::printf("  %-32s %llu\n", topic.c_str(), static_cast<unsigned long long>(count));
  }
  if (r.foxglove_messages == 0) {
    std::printf(
        "  nothing to convert: no thermolio/pose, calibration, cloud, map_tile or thermal_image messages\n");
  }
  const auto& c = r.counts;
  if (c.clouds_not_selected) {
    std::printf("  %llu clouds of a kind not asked for (--clouds %s)\n",
                static_cast<unsigned long long>(c.clouds_not_selected), o.clouds.c_str());
  }
  if (c.clouds_over_rate) {
    std::printf("  %llu clouds left out by --max-cloud-rate-hz %g\n",
                static_cast<unsigned long long>(c.clouds_over_rate), o.config.max_cloud_rate_hz);
  }
  if (c.stale_tiles) {
    std::printf("  %llu map tiles not newer than one already seen\n",
                static_cast<unsigned long long>(c.stale_tiles));
  }
  if (c.map_sessions_dropped) {
    std::printf("  a rig started a new map %llu times: the map shows the newest session only\n",
                static_cast<unsigned long long>(c.map_sessions_dropped));
  }
  for (const auto& [encoding, count] : c.images_skipped) {
    std::printf("  %llu thermal images of encoding '%s' not converted (only png and jpeg previews are)\n",
                static_cast<unsigned long long>(count), encoding.c_str());
  }
  for (const auto& note : r.notes) std::printf("  note: %s\n", note.c_str());
}

int run_foxglove(FoxgloveOptions o) {
  const auto t0 = std::chrono::steady_clock::now();
  apply_clouds(o.clouds, o.config);
  o.config.map = map_mode(o.map);
  o.config.images = !o.no_images;
  foxglove::RecordingConversion result;
  try {
    const auto progress = [&o](const std::string& line) {
      if (!o.quiet) std::fprintf(stderr, "%s\n", line.c_str());
    };
    result = foxglove::convert_recording(o.input_path, o.output_path, o.config, progress);
  } catch (const foxglove::BadInput& e) {
    std::fprintf(stderr, "thermolio-analyze foxglove: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-analyze foxglove: %s: %s\n", o.output_path.c_str(), e.what());
    return kExitOutputError;
  }
  print_summary(o, result, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return kExitOk;
}

}  // namespace

Subcommand add_foxglove_command(CLI::App& parent) {
  auto o = std::make_shared<FoxgloveOptions>();
  CLI::App* app = parent.add_subcommand(
      "foxglove",
      "Copy a recording and add channels of Foxglove's own message types, which its 3D and Image panels "
      "draw\n"
      "(it recognises messages by schema name only, so ours alone draw nothing). Every channel and message "
      "of\n"
      "IN is copied unchanged; the added messages have the log times of those they come from:\n"
      "  foxglove/tf              FrameTransforms: world -> body (pose), body -> lidar, camera "
      "(calibration)\n"
      "  foxglove/pose            PoseInFrame of the body in the world frame\n"
      "  foxglove/trajectory      PosesInFrame: the path so far\n"
      "  foxglove/thermal_cloud   PointCloud of the painted scans: x y z temperature_c intensity\n"
      "  foxglove/lidar_cloud     PointCloud of the unpainted scans (--clouds lidar)\n"
      "  foxglove/map             PointCloud of the whole thermal map so far (from thermolio/map_tile)\n"
      "  foxglove/thermal_image   CompressedImage (png, jpeg) in frame camera\n"
      "With several rigs, frames become DEVICE/body, ... and topics foxglove/DEVICE/pose, ...\n"
      "Examples:\n"
      "  thermolio-analyze foxglove run.mcap run-foxglove.mcap\n"
      "  thermolio-analyze foxglove run.mcap view.mcap --clouds thermal,lidar --max-cloud-rate-hz 2 --map "
      "final");
  app->add_option("input", o->input_path, "The recording (MCAP from thermolio-record or thermolio-sim)")
      ->required();
  app->add_option("output", o->output_path, "The copy with the Foxglove channels (replaced if it exists)")
      ->required();
  app->add_option("--clouds", o->clouds,
                  "Which thermolio/cloud scans become point clouds: thermal (with temperatures), lidar "
                  "(without), thermal,lidar, or none")
      ->check(CLI::IsMember({"thermal", "lidar", "thermal,lidar", "lidar,thermal", "none"}))
      ->capture_default_str();
  app->add_option("--max-cloud-rate-hz", o->config.max_cloud_rate_hz,
                  "At most this many clouds per second per cloud topic (0: every scan)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  app->add_option(
         "--map", o->map,
         "Map tiles: growing (the whole map every --map-interval-s as it grew), final (the final map "
         "once, shown from the start), off")
      ->check(CLI::IsMember({"growing", "final", "off"}))
      ->capture_default_str();
  app->add_option("--map-interval-s", o->config.map_interval_s,
                  "growing: log time between two whole-map messages (each holds the whole map)")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  app->add_option("--trajectory-interval-s", o->config.trajectory_interval_s,
                  "Log time between two foxglove/trajectory messages")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  app->add_option("--trajectory-step-m", o->config.trajectory_step_m,
                  "The path keeps a pose once the body moved this far")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  app->add_flag(
      "--all-attributes", o->config.all_attributes,
      "Clouds and map also carry every other attribute (time_s, temperature_std_c, observations, ...)");
  app->add_flag("--no-images", o->no_images, "Leave thermolio/thermal_image out");
  app->add_flag("-q,--quiet", o->quiet, "No progress lines on stderr");
  return {app, [o] { return run_foxglove(*o); }};
}

}  // namespace thermolio::analyze
