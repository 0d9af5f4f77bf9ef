#include "daemon/Daemon.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/dds/WaitSet.hpp"
#include "common/fusion/ThermalMapFile.hpp"
#include "common/fusion/ThermalVoxelMap.hpp"
#include "common/mapio/CloudWriter.hpp"
#include "common/session/SessionManifest.hpp"
#include "common/util/Logging.hpp"
#include "common/util/Sha256.hpp"
#include "common/util/Time.hpp"
#include "common/util/Version.hpp"
#include "daemon/calib/CalibrationService.hpp"
#include "daemon/calib/OnlineRefinementStage.hpp"
#include "daemon/commands/CommandServer.hpp"
#include "daemon/fusion/FusedCloudPublisher.hpp"
#include "daemon/fusion/FusionStage.hpp"
#include "daemon/analysis/AnomalyPublisher.hpp"
#include "daemon/fusion/MapTilePublisher.hpp"
#include "daemon/health/HealthPublisher.hpp"
#include "daemon/lio/LioMessages.hpp"
#include "daemon/lio/LioPublisher.hpp"
#include "daemon/lio/LioStage.hpp"
#include "daemon/preview/ThermalPreviewPublisher.hpp"
#include "daemon/replay/ReplaySource.hpp"
#include "daemon/sensors/DriverFactory.hpp"
#include "daemon/sensors/RawPublisher.hpp"
#include "daemon/sensors/SensorHub.hpp"
#include "daemon/system/Systemd.hpp"

namespace thermolio::daemon {

Daemon::Daemon(const DaemonConfig& config, std::string config_source)
    : config_(config),
      schema_(config_.schema()),
      config_source_(std::move(config_source)),
      config_hash_(util::sha256_hex(schema_.canonical())),
      device_id_(config_.resolved_device_id()),
      session_id_(util::format_utc_compact(util::now_ns()) + "-" + device_id_),
      started_mono_ns_(util::monotonic_ns()) {
  participant_ = std::make_unique<dds::Participant>(config_.participant_config());
  health_ = std::make_unique<HealthPublisher>(*participant_);
  build_calibration();
  register_commands();
  commands_ = std::make_unique<CommandServer>(*participant_, device_id_, dispatcher_);
  build_lio();
  build_preview();
  build_sensors();
  wire_calibration();
  if (config_.start_on_launch) {
    sensors_->start();
    state_ = State::Running;
  }
  spdlog::info("device '{}' in domain {} partition '{}', config {} ({}), version {}", device_id_,
               participant_->domain_id(), config_.site, config_source_, config_hash_.substr(0, 12),
               util::software_version());
}

Daemon::~Daemon() {
  request_shutdown("destroyed");
  if (health_thread_.joinable()) health_thread_.join();
  if (command_thread_.joinable()) command_thread_.join();
  if (sensors_) sensors_->stop();
  if (preview_) preview_->stop();
  // Each stage's thread hands its results to the next: upstream stops first.
  if (lio_) lio_->stop();
  if (lio_publisher_) lio_publisher_->stop();
  if (fusion_) fusion_->stop();
  if (fused_cloud_) fused_cloud_->stop();
  if (anomalies_) anomalies_->stop();
  if (map_tiles_) map_tiles_->stop();
}

void Daemon::build_calibration() {
  CalibrationServiceConfig cc;
  cc.rig_file_configured = !config_.rig_file.empty();
  // Without rig.file (a LiDAR alone) the daemon starts from the LiDAR-only rig; a change still needs a file to
  // be written to.
  const std::filesystem::path rig_path =
      cc.rig_file_configured ? std::filesystem::path(config_.rig_file)
                             : std::filesystem::path(config_.output_directory) / "calibration" / "rig.yaml";
  std::error_code ec;
  cc.store.rig_path = std::filesystem::absolute(rig_path, ec);  // replies and logs name it wherever read
  if (ec) cc.store.rig_path = rig_path;
  cc.running.image_width_px = config_.camera.aravis.width_px;
  cc.running.image_height_px = config_.camera.aravis.height_px;
  cc.capture_directory = std::filesystem::path(config_.output_directory) / "calibration-captures";
  cc.raw_published = config_.raw_publish;
  std::optional<rig::RigCalibration> previous;
  if (cc.rig_file_configured) {
    std::string problem;
    previous = CalibrationStore::load_previous(cc.store, &problem);
    if (!problem.empty()) spdlog::warn("calibration: the kept previous rig is ignored: {}", problem);
  }
  calibration_ = std::make_unique<CalibrationService>(
      *participant_, device_id_, std::move(cc), config_.load_rig(), std::move(previous), capture_solvers());
}

void Daemon::wire_calibration() {
  CalibrationHooks hooks;
  // The LIO keeps the T_imu_lidar it started with, so its body frame stays that one: the fusion pairs every
  // new T_cam_lidar with it (T_cam_body = T_cam_lidar * T_imu_lidar^-1, as
  // DaemonConfig::fusion_stage_config).
  const rig::RigCalibration started = calibration_->in_force();
  const Eigen::Isometry3d lio_T_lidar_imu = started.T_imu_lidar.inverse();
  hooks.on_change = [this, lio_T_lidar_imu](const rig::RigCalibration& rig) {
    if (preview_) preview_->set_radiometry(rig.camera.radiometry);
    if (online_calibration_) online_calibration_->set_in_force(rig);
    if (!fusion_) return;
    fusion_->set_calibration({rig.camera.intrinsics, rig.camera.radiometry, rig.T_cam_lidar * lio_T_lidar_imu,
                              rig.calibration.revision});
  };
  hooks.consumers = [this, started_revision = started.calibration.revision] {
    nlohmann::json j;
    j["fusion_revision"] =
        fusion_ ? nlohmann::json(fusion_->calibration_revision()) : nlohmann::json(nullptr);
    j["lio_T_imu_lidar_revision"] = lio_ ? nlohmann::json(started_revision) : nlohmann::json(nullptr);
    j["online"] = online_calibration_ ? online_calibration_->status_json() : nlohmann::json(nullptr);
    return j;
  };
  hooks.sensors_running = [this] { return sensors_->running(); };
  calibration_->set_hooks(std::move(hooks));
}

void Daemon::build_lio() {
  if (!config_.lio.enabled) return;
  const rig::RigCalibration rig = calibration_->in_force();
  LioStageConfig sc = config_.lio_stage_config(rig);
  spdlog::info("lio: {} defaults (lio.preset {}), rig {}, T_imu_lidar translation [{:.3f} {:.3f} {:.3f}] m",
               config_.lio.defaults_model, config_.lio.preset,
               config_.rig_file.empty() ? "LiDAR-only (no rig.file)" : config_.rig_file, sc.pipeline.T_imu_lidar.translation().x(),
               sc.pipeline.T_imu_lidar.translation().y(), sc.pipeline.T_imu_lidar.translation().z());
  if (config_.fusion_active()) build_fusion(rig);
  lio_ = std::make_unique<LioStage>(std::move(sc), [this](lio::ScanResult&& r) {
    if (online_calibration_) online_calibration_->push_scan(r);  // copies a tracked scan
    // With the fusion on, it publishes the cloud (with temperatures); the LIO publisher keeps the pose.
    if (fusion_) {
      fusion_->push_scan(std::move(r));
    } else if (lio_publisher_) {
      lio_publisher_->push_scan(std::move(r));
    }
  });
  lio_publisher_ =
      std::make_unique<LioPublisher>(*participant_, device_id_, *lio_, config_.lio_publisher_config());
}

void Daemon::build_fusion(const rig::RigCalibration& rig) {
  FusionStageConfig fc = config_.fusion_stage_config(rig, session_id_);
  // A replay's output depends on the data only, not on how fast this machine processes it.
  fc.pipeline.wall_clock_timeouts = config_.replay_file.empty();
  const fusion::FusionPipelineConfig& fp = fc.pipeline;
  const Eigen::Vector3d t = fp.T_cam_body.translation();
  spdlog::info(
      "fusion: camera {} x {} px, T_cam_body translation [{:.3f} {:.3f} {:.3f}] m, window {} s, voxel {} m "
      "({} m stationary), session {}",
      fp.intrinsics.width_px, fp.intrinsics.height_px, t.x(), t.y(), t.z(), fp.fusion.window_s,
      fp.fusion.voxel_size_m, fp.fusion.stationary_voxel_size_m, session_id_);
  if (config_.lio.publisher.publish_cloud)
    fused_cloud_ = std::make_unique<FusedCloudPublisher>(*participant_, device_id_);
  fusion_ = std::make_unique<FusionStage>(std::move(fc), [this](FusedScan&& s) {
    if (fused_cloud_) fused_cloud_->push(std::move(s));
  });
  MapTilePublisherConfig mc = config_.fusion.map;
  mc.session_id = session_id_;
  mc.tile_size_m = config_.fusion.config().tile_size_m;
  map_tiles_ = std::make_unique<MapTilePublisher>(*participant_, device_id_, *fusion_, mc);
  if (config_.calibration_online.enabled) build_online_calibration(rig);
  if (config_.anomaly.enabled) {
    anomalies_ = std::make_unique<AnomalyPublisher>(*participant_, device_id_, session_id_, *fusion_, config_.anomaly);
    spdlog::info("anomaly: examining the changed map tiles every {} s onto thermolio/anomaly", config_.anomaly.interval_s);
  }
}

void Daemon::build_online_calibration(const rig::RigCalibration& rig) {
  if (!config_.camera_in_use()) {
    spdlog::warn("calibration.online: no camera runs, nothing to refine");
    return;
  }
  const bool apply = config_.calibration_online.mode == OnlineRefinementMode::kApply;
  online_calibration_ = std::make_unique<OnlineRefinementStage>(
      config_.calibration_online, rig, rig.T_imu_lidar.inverse(),
      [this, apply](const calib::RefinementProposal& p, int64_t based_on_revision) {
        const calib::CorrectionTest& c = p.correction;
        nlohmann::json details{{"rotation_deg", c.correction.rotation_deg},
                               {"translation_m", c.correction.translation_m},
                               {"max_sigmas", c.max_sigmas},
                               {"views", p.views},
                               {"first_view_stamp_ns", p.first_view_ns},
                               {"last_view_stamp_ns", p.last_view_ns},
                               {"matches", p.solution.matches},
                               {"rms_residual_px", p.solution.rms_residual_px}};
        calibration_->offer_online({p.T_cam_lidar, p.summary, std::move(details), based_on_revision}, apply);
      });
  const calib::OnlineRefinementConfig& oc = config_.calibration_online.refinement;
  spdlog::info("calibration.online: a view every {} s of {} s of the LIO's cloud, solves over {} views, mode {}",
               oc.keyframe_interval_s, oc.cloud_window_s, oc.window_views, apply ? "apply" : "propose");
}

void Daemon::build_preview() {
  if (config_.preview.rate_hz <= 0.0 || !config_.camera_in_use()) return;
  const ThermalPreviewPublisherConfig pc = config_.preview_config();
  preview_ = std::make_unique<ThermalPreviewPublisher>(*participant_, device_id_, pc,
                                                       calibration_->in_force().camera.radiometry);
  spdlog::info("preview: thermolio/thermal_image at {} Hz, {} ({} range), emissivity {}, reflected {} degC",
               pc.rate_hz, pc.image.encoding == preview::PreviewEncoding::kJpeg ? "jpeg" : "png",
               pc.image.range == preview::PreviewRange::kFixed ? "fixed" : "automatic",
               pc.correction.emissivity, pc.correction.reflected_temperature_c);
}

void Daemon::stop_fusion() {
  if (!fusion_) return;
  // Whatever was queued is fused, and the scans still waiting for frames go out as they are.
  if (!fusion_->drain(replay_ && replay_->finished() ? 60.0 : 5.0, true)) {
    spdlog::warn("fusion: queued frames and scans not all processed at shutdown");
  }
  fusion_->stop();
  if (fused_cloud_ && !fused_cloud_->drain(10.0))
    spdlog::warn("fusion: queued clouds not all written at shutdown");
  if (fused_cloud_) fused_cloud_->stop();
  if (anomalies_) anomalies_->finish();
  map_tiles_->finish(5.0);
  const FusionStageCounters c = fusion_->counters();
  std::size_t voxels = 0, tiles = 0, bytes = 0;
  uint64_t refused = 0;
  fusion_->read_map([&](const fusion::ThermalVoxelMap& m) {
    voxels = m.voxel_count();
    tiles = m.tile_count();
    bytes = m.memory_bytes();
    refused = m.refused();
  });
  spdlog::info(
      "fusion: {} frames fused of {} ({} unmatched, {} of a wrong size, {} dropped), {} scans ({} painted, "
      "{} points), {} observations; map {} voxels in {} tiles ({:.1f} MB), {} refused (fusion.max_voxels), "
      "{} sessions; {} map tiles published",
      c.frames_fused, c.frames_received, c.frames_unmatched, c.frames_bad_size, c.frames_dropped,
      c.scans_completed, c.scans_painted, c.points_painted, c.observations, voxels, tiles,
      double(bytes) / 1e6, refused, c.sessions, map_tiles_->tiles_written());
}

bool Daemon::write_map_file() {
  const std::string& path = config_.fusion.map_file;
  if (path.empty()) return true;
  if (!fusion_) {
    spdlog::error("fusion.map_file {}: not written, the fusion is off (fusion.enabled and lio.enabled)",
                  path);
    return false;
  }
  try {
    const std::filesystem::path tlmap = std::filesystem::path(path).replace_extension(".tlmap");
    std::vector<fusion::VoxelRecord> voxels;
    fusion_->read_map([&](const fusion::ThermalVoxelMap& m) {
      fusion::save_map(m, tlmap.string());
      voxels = m.all_voxels();
    });
    mapio::write_cloud(path, voxels);
    spdlog::info("map: {} voxels written to {} and {}", voxels.size(), path, tlmap.string());
    return true;
  } catch (const std::exception& e) {
    spdlog::error("map: {}", e.what());
    return false;
  }
}

void Daemon::build_sensors() {
  if (config_.raw_publish) raw_ = std::make_unique<RawPublisher>(*participant_, device_id_);
  sensors_ =
      std::make_unique<SensorHub>(raw_.get(), lio_.get(), fusion_.get(), preview_.get(), online_calibration_.get());
  replay_ = add_sensor_drivers(config_, *sensors_);
  if (replay_ && (raw_ || lio_)) {
    // The replay waits for every consumer that must not lose samples.
    replay_->set_backpressure([raw = raw_.get(), lio = lio_.get(), pub = lio_publisher_.get(),
                               fusion = fusion_.get(), cloud = fused_cloud_.get(), online = online_calibration_.get()] {
      return (raw && raw->backlogged()) || (lio && lio->backlogged()) || (pub && pub->backlogged()) ||
             (fusion && fusion->backlogged()) || (cloud && cloud->backlogged()) ||
             (online && online->backlogged());
    });
  }
}

void Daemon::stop_lio() {
  if (!lio_) return;
  // At the end of a replay the last partial scan is processed too; on a signal only what was queued.
  const bool end_of_stream = replay_ && replay_->finished();
  if (!lio_->drain(end_of_stream ? 60.0 : 5.0, end_of_stream))
    spdlog::warn("lio: queued samples not all processed at shutdown");
  lio_->stop();
  if (lio_publisher_ && !lio_publisher_->drain(10.0))
    spdlog::warn("lio: queued clouds not all written at shutdown");
  if (lio_publisher_) lio_publisher_->stop();
  const LioStageCounters c = lio_->counters();
  spdlog::info("lio: {} scans processed, {} re-initialisations, {} trajectory poses; queue dropped {}",
               c.scans_processed, c.resets, lio_->trajectory().size(), lio_->queue_health().dropped);
}

bool Daemon::write_trajectory_file() {
  if (config_.lio.trajectory_file.empty()) return true;
  if (!lio_) {
    spdlog::error("lio.trajectory_file {}: not written, lio.enabled is false", config_.lio.trajectory_file);
    return false;
  }
  try {
    const std::size_t n = lio_->trajectory().write_tum(config_.lio.trajectory_file);
    spdlog::info("trajectory: {} poses written to {}", n, config_.lio.trajectory_file);
    return true;
  } catch (const std::exception& e) {
    spdlog::error("trajectory: {}", e.what());
    return false;
  }
}

int Daemon::run() {
  health_thread_ = std::thread([this] { health_loop(); });
  command_thread_ = std::thread([this] { command_loop(); });
  notify_ready("device " + device_id_ + " " + state_name());
  {
    std::unique_lock lock(wake_mutex_);
    wake_.wait(lock, [this] { return shutdown_.load(); });
  }
  notify_stopping();
  {
    std::lock_guard lock(mutex_);
    state_ = State::Stopping;
  }
  command_thread_.join();
  health_thread_.join();
  sensors_->stop();
  if (preview_) {
    if (!preview_->drain(5.0)) spdlog::warn("preview: queued frames not all published at shutdown");
    preview_->stop();
    spdlog::info("preview: {} thermal images published", preview_->images_written());
  }
  stop_lio();
  if (online_calibration_) {
    // A replay's last views are solved (and a proposal put in force) before the session is saved.
    if (!online_calibration_->drain(replay_ && replay_->finished() ? 60.0 : 5.0))
      spdlog::warn("calibration.online: queued scans not all processed at shutdown");
    online_calibration_->stop();
    const nlohmann::json o = online_calibration_->status_json();
    spdlog::info("calibration.online: {} frames taken ({} uncovered, {} while still, {} while degenerate), {} views "
                 "({} without edges: {}; {} evicted), {} solves ({} converged: {}), {} proposals; last decision: {}",
                 o.value("frames_taken", 0), o.value("frames_uncovered", 0), o.value("frames_still", 0),
                 o.value("frames_degenerate", 0), o.value("views_built", 0), o.value("views_without_edges", 0),
                 o.value("last_view_verdict", ""), o.value("views_evicted", 0), o.value("solves", 0),
                 o.value("solves_converged", 0), o.value("last_solve_verdict", ""), o.value("proposals", 0),
                 o.value("last_decision", ""));
  }
  stop_fusion();
  const bool trajectory_ok = write_trajectory_file();
  const bool map_ok = write_map_file();
  const bool session_ok = save_session_at_exit();
  if (raw_ && !raw_->drain(5.0)) spdlog::warn("raw topics: queued samples not all written at shutdown");
  // One last health sample says "stopping" so a viewer can tell a clean exit from a crash.
  try {
    health_->publish(snapshot());
  } catch (const std::exception& e) {
    spdlog::warn("final health sample not published: {}", e.what());
  }
  spdlog::info("stopped");
  return trajectory_ok && map_ok && session_ok ? 0 : 1;
}

void Daemon::request_shutdown(const std::string& reason) {
  if (shutdown_.exchange(true)) return;
  spdlog::info("shutting down: {}", reason);
  std::lock_guard lock(wake_mutex_);
  wake_.notify_all();
}

std::string Daemon::state_name() const {
  switch (state_) {
    case State::Idle:
      return "idle";
    case State::Running:
      return "running";
    case State::Stopping:
      return "stopping";
  }
  return "invalid";
}

status::HealthSnapshot Daemon::snapshot() {
  status::HealthSnapshot h;
  {
    std::lock_guard lock(mutex_);
    h.device_id = device_id_;
    h.site = config_.site;
    h.config_hash = config_hash_;
    h.state = state_name();
    h.sensors = sensors_->status();
    if (raw_) h.queues = raw_->queue_health();
    if (lio_) h.queues.push_back(lio_->queue_health());
    if (lio_publisher_ && config_.lio_publisher_config().publish_cloud)
      h.queues.push_back(lio_publisher_->queue_health());
    if (fusion_) {
      for (const auto& q : fusion_->queue_health()) h.queues.push_back(q);
    }
    if (fused_cloud_) h.queues.push_back(fused_cloud_->queue_health());
    if (online_calibration_) h.queues.push_back(online_calibration_->queue_health());
    if (preview_) h.queues.push_back(preview_->queue_health());
    h.disk_free_bytes = ProcessStats::disk_free_bytes(config_.output_directory);
  }
  h.stamp_ns = util::now_ns();
  h.software_version = std::string(util::software_version());
  h.uptime_s = double(util::monotonic_ns() - started_mono_ns_) * 1e-9;
  {
    std::lock_guard lock(mutex_);
    h.cpu_percent = cpu_percent_;
  }
  h.rss_bytes = ProcessStats::rss_bytes();
  h.lio_status = lio_ ? to_message(lio_->status()) : thermolio_msg_LIO_NOT_STARTED;
  return h;
}

void Daemon::health_loop() {
  const auto watchdog = watchdog_interval();
  while (!shutdown_) {
    try {
      {
        // Measured here only, once per period: a `status` in between must not shorten the window.
        const double cpu = process_stats_.cpu_percent();
        std::lock_guard lock(mutex_);
        cpu_percent_ = cpu;
      }
      sensors_->update_rates(util::monotonic_ns());
      health_->publish(snapshot());
      if (watchdog) notify_watchdog();
      // Done when the replay was delivered and every consumer took all of it: the LIO stage processed its
      // last scan (end of stream), the clouds and the raw samples were written.
      if (replay_ && config_.replay_exit_when_done && replay_->finished() &&
          (!lio_ || lio_->drain(10.0, true)) && (!lio_publisher_ || lio_publisher_->drain(10.0)) &&
          (!fusion_ || fusion_->drain(10.0, true)) && (!fused_cloud_ || fused_cloud_->drain(10.0)) &&
          (!online_calibration_ || online_calibration_->drain(60.0)) && (!raw_ || raw_->drain(10.0))) {
        if (raw_) raw_->wait_for_acks(5.0);
        request_shutdown("replay finished");
      }
    } catch (const std::exception& e) {
      spdlog::error("health: {}", e.what());
    }
    double period_s;
    {
      std::lock_guard lock(mutex_);
      period_s = config_.health_period_s;
    }
    // The watchdog must be fed at least twice per interval, whatever the health period.
    auto wait = std::chrono::duration<double>(period_s);
    if (watchdog) wait = std::min<std::chrono::duration<double>>(wait, *watchdog / 2);
    std::unique_lock lock(wake_mutex_);
    wake_.wait_for(lock, wait, [this] { return shutdown_.load(); });
  }
}

void Daemon::command_loop() {
  dds::WaitSet waitset(*participant_);
  waitset.attach(commands_->read_condition(), 1);
  while (!shutdown_) {
    try {
      // A short timeout bounds the shutdown latency without needing a wake-up from another thread.
      waitset.wait(std::chrono::milliseconds(100));
      commands_->poll();
      if (shutdown_requested_by_command_) {
        commands_->wait_for_replies_acknowledged(1.0);
        request_shutdown("shutdown command");
      }
    } catch (const std::exception& e) {
      spdlog::error("commands: {}", e.what());
    }
  }
}

void Daemon::register_commands() {
  dispatcher_.add("status", {}, "status", [this](const CommandRequest& r) { return on_status(r); });
  dispatcher_.add("start", {}, "start", [this](const CommandRequest& r) { return on_start(r); });
  dispatcher_.add("stop", {}, "stop", [this](const CommandRequest& r) { return on_stop(r); });
  dispatcher_.add("set-param", {"*"}, "set-param KEY=VALUE [KEY=VALUE ...]",
                  [this](const CommandRequest& r) { return on_set_param(r); });
  dispatcher_.add("save", {"name", "trajectory"}, "save [name=FOLDER_NAME] [trajectory=PATH.tum]",
                  [this](const CommandRequest& r) { return on_save(r); });
  dispatcher_.add("lio-reset", {"why"}, "lio-reset [why=TEXT]",
                  [this](const CommandRequest& r) { return on_lio_reset(r); });
  dispatcher_.add("shutdown", {}, "shutdown", [this](const CommandRequest& r) { return on_shutdown(r); });
  calibration_->register_commands(dispatcher_);
}

CommandResult Daemon::on_status(const CommandRequest&) {
  nlohmann::json payload = status::to_json(snapshot());
  {
    std::lock_guard lock(mutex_);
    payload["config_source"] = config_source_;
  }
  if (lio_) {
    // Health carries the LIO's status only; the command says which motion model runs and why it waits.
    const LioSnapshot lio = lio_->latest();
    payload["lio"] = {{"status", lio::to_string(lio_->status())},
                      {"mode", lio::to_string(lio.state.mode)},
                      {"detail", lio.valid ? lio.state.detail : std::string("not started")}};
  }
  return CommandResult::success(device_id_ + " " + payload["state"].get<std::string>(), payload.dump());
}

CommandResult Daemon::on_start(const CommandRequest&) {
  std::lock_guard lock(mutex_);
  if (state_ == State::Running) return CommandResult::success("already running");
  try {
    sensors_->start();
  } catch (const std::exception& e) {
    return CommandResult::failure(std::string("sensors did not start: ") + e.what());
  }
  state_ = State::Running;
  return CommandResult::success(replay_ ? "running (replay of " + config_.replay_file + ")" : "running");
}

CommandResult Daemon::on_stop(const CommandRequest&) {
  std::lock_guard lock(mutex_);
  if (state_ == State::Idle) return CommandResult::success("already idle");
  sensors_->stop();
  state_ = State::Idle;
  return CommandResult::success("idle");
}

CommandResult Daemon::on_set_param(const CommandRequest& request) {
  if (request.arguments.empty()) return CommandResult::failure("set-param needs KEY=VALUE");
  std::lock_guard lock(mutex_);
  // Validate every pair on a copy first, so a bad pair changes nothing.
  DaemonConfig candidate = config_;
  config::ConfigSchema candidate_schema = candidate.schema();
  for (const auto& [key, value] : request.arguments) candidate_schema.set(key, value);
  for (const auto& [key, value] : request.arguments) schema_.set(key, value);
  util::set_log_level(config_.log_level);
  config_hash_ = util::sha256_hex(schema_.canonical());
  std::string changed;
  for (const auto& [key, value] : request.arguments)
    changed += (changed.empty() ? "" : ", ") + key + "=" + value;
  spdlog::info("set {}", changed);
  return CommandResult::success("set " + changed, nlohmann::json{{"config_hash", config_hash_}}.dump());
}

CommandResult Daemon::on_save(const CommandRequest& request) {
  std::string name = "save-" + util::format_utc_compact(util::now_ns());
  std::string trajectory_path;
  for (const auto& [key, value] : request.arguments) {
    if (key == "name") name = value;
    if (key == "trajectory") trajectory_path = value;
  }
  // The name becomes one folder under output.directory: no separators, no "..", nothing hidden.
  if (!is_valid_device_id(name) || name.front() == '.') {
    return CommandResult::failure("save: name '" + name +
                                  "' must be 1..64 of A-Z a-z 0-9 _ . - and not start with '.'");
  }
  std::string output;
  {
    std::lock_guard lock(mutex_);
    output = config_.output_directory;
  }
  return save_session(std::filesystem::path(output) / name, trajectory_path);
}

CommandResult Daemon::save_session(const std::filesystem::path& folder, const std::string& trajectory_path) {
  std::string yaml;
  session::SessionManifest manifest;
  {
    std::lock_guard lock(mutex_);
    yaml = schema_.to_yaml();
    manifest.site = config_.site;
    manifest.utc_offset_h = config_.session_utc_offset_h;
  }
  manifest.device_id = device_id_;
  manifest.session_id = session_id_;
  manifest.software_version = std::string(util::software_version());
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return CommandResult::failure("save: cannot create " + folder.string() + ": " + ec.message());
  const nlohmann::json health = status::to_json(snapshot());
  for (const auto& [file, text] : {std::pair{std::string("config.yaml"), yaml},
                                   std::pair{std::string("status.json"), health.dump(2) + "\n"}}) {
    std::ofstream out(folder / file);
    out << text;
    out.flush();
    if (!out) return CommandResult::failure("save: cannot write " + (folder / file).string());
  }
  manifest.files["config"] = "config.yaml";
  manifest.files["status"] = "status.json";
  try {
    // The rig in force now (a calibration applied during the session included): what the map was painted with.
    calibration_->in_force().save_file((folder / "rig.yaml").string());
    manifest.files["rig"] = "rig.yaml";
  } catch (const std::exception& e) {
    return CommandResult::failure(std::string("save: rig: ") + e.what());
  }
  nlohmann::json payload{{"folder", std::filesystem::absolute(folder).string()}};
  if (lio_) {
    // The trajectory so far (TUM, body frame, raw-topic stamps) into the folder, or where `trajectory=` says.
    const std::filesystem::path tum =
        trajectory_path.empty() ? folder / "trajectory.tum" : std::filesystem::path(trajectory_path);
    try {
      const std::vector<TrajectoryPose> poses = lio_->trajectory().poses();
      payload["trajectory_poses"] = lio_->trajectory().write_tum(tum);
      manifest.poses = poses.size();
      if (!poses.empty()) {
        manifest.start_ns = poses.front().stamp_ns;
        manifest.end_ns = poses.back().stamp_ns;
        manifest.trajectory_segments = poses.back().segment - poses.front().segment + 1;
      }
    } catch (const std::exception& e) {
      return CommandResult::failure(std::string("save: ") + e.what());
    }
    payload["trajectory"] = std::filesystem::absolute(tum).string();
    if (trajectory_path.empty()) manifest.files["trajectory"] = "trajectory.tum";
  } else if (!trajectory_path.empty()) {
    return CommandResult::failure("save: no trajectory to write, lio.enabled is false");
  }
  if (fusion_) {
    // The thermal map so far: the map itself (fusion::save_map, reloadable) and a PLY of its voxels.
    try {
      std::vector<fusion::VoxelRecord> voxels;
      fusion_->read_map([&](const fusion::ThermalVoxelMap& m) {
        fusion::save_map(m, (folder / "map.tlmap").string());
        voxels = m.all_voxels();
      });
      mapio::write_cloud((folder / "map.ply").string(), voxels);
      payload["map_voxels"] = voxels.size();
      manifest.map_voxels = voxels.size();
    } catch (const std::exception& e) {
      return CommandResult::failure(std::string("save: map: ") + e.what());
    }
    manifest.files["map"] = "map.tlmap";
    manifest.files["cloud"] = "map.ply";
  }
  // The manifest last: a folder with a session.json is a whole session.
  manifest.saved_ns = util::now_ns();
  {
    const std::filesystem::path path = folder / session::kManifestFile;
    std::ofstream out(path);
    out << session::to_json(manifest).dump(2) << "\n";
    out.flush();
    if (!out) return CommandResult::failure("save: cannot write " + path.string());
  }
  nlohmann::json files = nlohmann::json::array();
  for (const auto& [role, file] : manifest.files) files.push_back(file);
  files.push_back(session::kManifestFile);
  payload["files"] = files;
  return CommandResult::success("saved to " + folder.string(), payload.dump());
}

bool Daemon::save_session_at_exit() {
  const std::string& folder = config_.session_save_at_exit;
  if (folder.empty()) return true;
  const CommandResult r = save_session(folder, "");
  if (!r.ok) {
    spdlog::error("session.save_at_exit: {}", r.message);
    return false;
  }
  spdlog::info("session: {}", r.message);
  return true;
}

CommandResult Daemon::on_lio_reset(const CommandRequest& request) {
  if (!lio_) return CommandResult::failure("lio-reset: lio.enabled is false");
  std::string why = "lio-reset command";
  for (const auto& [key, value] : request.arguments) {
    if (key == "why") why += ": " + value;
  }
  lio_->request_reset(why);
  return CommandResult::success("LIO re-initialising");
}

CommandResult Daemon::on_shutdown(const CommandRequest&) {
  // The command loop shuts down once the reply is written and acknowledged.
  shutdown_requested_by_command_ = true;
  return CommandResult::success("shutting down");
}

}  // namespace thermolio::daemon
