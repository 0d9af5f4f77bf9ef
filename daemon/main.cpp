// thermolio-daemon: the headless process on the rig's computer. Acquires the sensors, runs LIO and the
// thermal fusion, and publishes pose, clouds, map tiles and health over Cyclone DDS.
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <functional>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "common/config/ConfigSchema.hpp"
#include "common/util/Logging.hpp"
#include "common/util/Version.hpp"
#include "daemon/Daemon.hpp"
#include "daemon/DaemonConfig.hpp"
#include "daemon/calib/ProcedureSolvers.hpp"

namespace {

constexpr int kExitConfigError = 2;

// Whether the YAML file sets the dotted key (e.g. "replay.rate"), whatever its value.
bool file_sets_key(const std::string& path, const std::string& dotted) {
  if (path.empty()) return false;
  try {
    YAML::Node node = YAML::LoadFile(path);
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = dotted.find('.', start);
      const std::string part =
          dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (!node.IsMap() || !node[part]) return false;
      node = node[part];
      if (dot == std::string::npos) return true;
      start = dot + 1;
    }
  } catch (const std::exception&) {
    return false;  // the schema's own load reports a bad file
  }
}

// SIGINT/SIGTERM are blocked in every thread and taken synchronously here, so shutdown runs as ordinary
// code rather than inside a signal handler.
class SignalWatcher {
 public:
  SignalWatcher() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set_, nullptr);
  }
  void watch(thermolio::daemon::Daemon& daemon) {
    thread_ = std::thread([this, &daemon] {
      const timespec tick{0, 100'000'000};
      while (!done_) {
        const int sig = sigtimedwait(&set_, nullptr, &tick);
        if (sig > 0) daemon.request_shutdown(sig == SIGINT ? "SIGINT" : "SIGTERM");
      }
    });
  }
  ~SignalWatcher() {
    done_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  sigset_t set_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace

int main(int argc, char** argv) {
  using thermolio::config::ConfigError;
  thermolio::daemon::DaemonConfig config;
  std::string config_path;
  bool print_default = false, check_only = false;
  std::optional<std::string> device_id, site, profile, log_level, replay;
  std::optional<double> replay_rate;
  bool exit_when_done = false, raw = false, start = false;
  std::optional<int64_t> domain;

  CLI::App app{
      "thermolio-daemon: acquires the LiDAR, IMU and thermal camera, runs LiDAR-inertial odometry and "
      "thermal fusion, and publishes over Cyclone DDS.\nThe DDS domain and profile come from "
      "CYCLONEDDS_URI unless --domain / --dds-profile (or the dds.* config keys) say otherwise."};
  app.set_version_flag("--version", std::string(thermolio::util::software_version()));
  app.add_option("-c,--config", config_path, "YAML configuration file (see --print-default-config)")
      ->check(CLI::ExistingFile);
  app.add_flag("--print-default-config", print_default,
               "Print the default configuration with every key and exit");
  bool print_reference = false;
  app.add_flag("--print-config-reference", print_reference,
               "Print the configuration keys as a Markdown table and exit");
  app.add_flag("--check-config", check_only, "Validate the configuration and exit (0 valid, 2 invalid)");
  app.add_option("--device-id", device_id, "Override device_id");
  app.add_option("--site", site, "Override site (the DDS partition)");
  app.add_option("--domain", domain, "Override dds.domain_id");
  app.add_option("--dds-profile", profile, "Override dds.profile (a Cyclone DDS XML file)");
  app.add_option("--log-level", log_level, "Override log.level (trace, debug, info, warn, error)");
  app.add_option("--replay", replay, "Use this MCAP recording's raw topics as the sensors (sets replay.file)")
      ->check(CLI::ExistingFile);
  app.add_option("--replay-rate", replay_rate,
                 "Override replay.rate (1 = as recorded, 0 = as fast as possible)");
  app.add_flag("--exit-when-done", exit_when_done,
               "Set replay.exit_when_done: exit once the replay is delivered");
  app.add_flag("--raw", raw, "Set raw.publish: publish the raw sensor topics");
  app.add_flag("--start", start, "Set pipeline.start_on_launch: start acquisition at once");
  std::optional<std::string> rig_file, trajectory_out, lio_stats_out;
  app.add_option("--rig", rig_file,
                 "Override rig.file (the rig calibration: extrinsics, camera, clock offsets)")
      ->check(CLI::ExistingFile);
  app.add_option(
      "--trajectory-out", trajectory_out,
      "Set lio.trajectory_file: write the LIO trajectory (TUM, body frame) there at exit. With --replay it "
      "also implies replay.rate 0 and replay.exit_when_done unless those are set");
  app.add_option("--lio-stats-out", lio_stats_out,
                 "Set lio.stats_file: one CSV line of LIO statistics per scan");
  std::vector<std::string> overrides;
  app.add_option(
      "--set", overrides,
      "KEY=VALUE: set any configuration key (see --print-config-reference) after the file; repeatable; "
      "the options above are shorthands for their keys");
  std::optional<std::string> map_out;
  app.add_option(
      "--map-out", map_out,
      "Set fusion.map_file: write the thermal map there at exit (.ply, .pcd, .las or .csv) and MAP.tlmap "
      "beside it. With --replay it also implies replay.rate 0 and replay.exit_when_done unless those are "
      "set");
  std::optional<std::string> save_out;
  app.add_option(
      "--save-out", save_out,
      "Set session.save_at_exit: save the session (map, trajectory, rig, config, session.json) into this folder "
      "at exit, as `save` does. With --replay it also implies replay.rate 0 and replay.exit_when_done unless "
      "those are set");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitConfigError;
  }

  auto schema = config.schema();
  if (print_reference) {
    std::cout << schema.reference_table();
    return 0;
  }
  if (print_default) {
    std::cout << "# thermolio-daemon " << thermolio::util::software_version() << " default configuration\n"
              << schema.to_yaml();
    return 0;
  }
  // The file, then the command line on top. Run twice when lio.preset selects other estimator defaults: the
  // second pass starts from the preset's values, so what the file and the command line set still wins.
  const auto load = [&] {
    if (!config_path.empty()) schema.load_file(config_path);
    if (device_id) schema.set("device_id", *device_id, true);
    if (site) schema.set("site", *site, true);
    if (domain) schema.set("dds.domain_id", std::to_string(*domain), true);
    if (profile) schema.set("dds.profile", *profile, true);
    if (log_level) schema.set("log.level", *log_level, true);
    if (replay) schema.set("replay.file", *replay, true);
    if (replay_rate) schema.set("replay.rate", std::to_string(*replay_rate), true);
    if (exit_when_done) schema.set("replay.exit_when_done", "true", true);
    if (raw) schema.set("raw.publish", "true", true);
    if (start) schema.set("pipeline.start_on_launch", "true", true);
    if (rig_file) schema.set("rig.file", *rig_file, true);
    if (trajectory_out) schema.set("lio.trajectory_file", *trajectory_out, true);
    if (lio_stats_out) schema.set("lio.stats_file", *lio_stats_out, true);
    if (map_out) schema.set("fusion.map_file", *map_out, true);
    if (save_out) schema.set("session.save_at_exit", *save_out, true);
    for (const std::string& pair : overrides) schema.set_assignment(pair);
    if ((trajectory_out || map_out || save_out) && replay) {
      // Batch reprocessing: as fast as possible, and exit once the trajectory (and the map) is complete.
      if (!replay_rate && !file_sets_key(config_path, "replay.rate")) schema.set("replay.rate", "0", true);
      if (!file_sets_key(config_path, "replay.exit_when_done"))
        schema.set("replay.exit_when_done", "true", true);
    }
  };
  try {
    thermolio::daemon::load_with_lio_preset(config, load, config_path.empty() ? "command line" : config_path);
    config.validate(config_path.empty() ? "command line" : config_path);  // rules across keys, list items
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "thermolio-daemon: invalid configuration: %s\n", e.what());
    return kExitConfigError;
  }
  if (check_only) {
    std::printf("%s: valid\n", config_path.empty() ? "default configuration" : config_path.c_str());
    return 0;
  }

  thermolio::util::setup_logging("thermolio-daemon", config.log_level);
  SignalWatcher signals;  // before any thread exists, so every thread inherits the blocked mask
  try {
    thermolio::daemon::register_procedure_solvers(thermolio::daemon::capture_solvers());
    thermolio::daemon::Daemon daemon(config, config_path.empty() ? "defaults" : config_path);
    signals.watch(daemon);
    return daemon.run();
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 1;
  }
}
