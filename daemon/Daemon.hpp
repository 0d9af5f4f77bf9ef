#pragma once
// thermolio-daemon's process: owns the DDS participant, the health and command threads, and (in later
// stages) the sensor drivers and the LIO/fusion pipeline. It only wires stages together.
#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "common/config/ConfigSchema.hpp"
#include "common/dds/Participant.hpp"
#include "common/status/HealthSnapshot.hpp"
#include "daemon/DaemonConfig.hpp"
#include "daemon/commands/CommandDispatcher.hpp"
#include "daemon/health/ProcessStats.hpp"

namespace thermolio::daemon {

class HealthPublisher;
class CommandServer;
class RawPublisher;
class SensorHub;
class ReplaySource;
class LioStage;
class LioPublisher;
class FusionStage;
class FusedCloudPublisher;
class AnomalyPublisher;
class MapTilePublisher;
class ThermalPreviewPublisher;
class CalibrationService;
class OnlineRefinementStage;

class Daemon {
 public:
  // `config_source` names where the configuration came from, for logs and `status`.
  Daemon(const DaemonConfig& config, std::string config_source);
  ~Daemon();
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;

  // Runs until request_shutdown() (from a signal or the `shutdown` command); returns the exit code.
  int run();
  // Thread-safe and async-signal-unsafe: call from a normal thread.
  void request_shutdown(const std::string& reason);

  const std::string& device_id() const noexcept { return device_id_; }
  // The session of this run (UTC start time + device id): the map's first session and MapTile.session_id.
  const std::string& session_id() const noexcept { return session_id_; }

 private:
  void register_commands();
  // The calibration store, thermolio/calibration and the calib-* verbs (daemon/calib/), before the stages:
  // they start from the rig in force.
  void build_calibration();
  // What a calibration change does to the running stages (the fusion takes it at once).
  void wire_calibration();
  void build_lio();
  void build_sensors();
  void stop_lio();
  void build_online_calibration(const rig::RigCalibration& rig);
  void build_fusion(const rig::RigCalibration& rig);
  // thermolio/thermal_image, when preview.rate_hz > 0 and a camera runs (or the replay has frames).
  void build_preview();
  void stop_fusion();
  // Writes fusion.map_file (by extension) and MAP.tlmap beside it when set; false when not written (logged).
  bool write_map_file();
  // Writes lio.trajectory_file when set; false when it could not be written (logged).
  bool write_trajectory_file();
  void health_loop();
  void command_loop();
  status::HealthSnapshot snapshot();
  std::string state_name() const;

  CommandResult on_status(const CommandRequest&);
  CommandResult on_start(const CommandRequest&);
  CommandResult on_stop(const CommandRequest&);
  CommandResult on_set_param(const CommandRequest&);
  CommandResult on_save(const CommandRequest&);
  // The session so far into `folder` (created): config.yaml, status.json, rig.yaml, trajectory.tum (or at
  // `trajectory_path`), map.tlmap + map.ply and session.json (common/session). What `save` and
  // session.save_at_exit write.
  CommandResult save_session(const std::filesystem::path& folder, const std::string& trajectory_path);
  bool save_session_at_exit();
  CommandResult on_lio_reset(const CommandRequest&);
  CommandResult on_shutdown(const CommandRequest&);

  enum class State { Idle, Running, Stopping };

  mutable std::mutex mutex_;  // guards config_, schema_, config_hash_, state_
  DaemonConfig config_;
  config::ConfigSchema schema_;  // bound to config_
  std::string config_source_;
  std::string config_hash_;
  std::string device_id_;
  std::string session_id_;
  State state_ = State::Idle;
  int64_t started_mono_ns_;

  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<HealthPublisher> health_;
  CommandDispatcher dispatcher_;
  std::unique_ptr<CommandServer> commands_;
  std::unique_ptr<CalibrationService> calibration_;  // the rig in force; its verbs run on the command thread
  std::unique_ptr<RawPublisher> raw_;      // null unless raw.publish
  std::unique_ptr<LioStage> lio_;          // null unless lio.enabled
  std::unique_ptr<LioPublisher> lio_publisher_;  // with lio_; stopped before it (it reads the stage)
  std::unique_ptr<FusionStage> fusion_;          // null unless fusion.enabled and lio.enabled
  std::unique_ptr<FusedCloudPublisher> fused_cloud_;  // with fusion_: thermolio/cloud
  std::unique_ptr<AnomalyPublisher> anomalies_;  // with fusion_ when anomaly.enabled: thermolio/anomaly
  std::unique_ptr<MapTilePublisher> map_tiles_;  // with fusion_: thermolio/map_tile (reads the stage's map)
  // With fusion_ and a camera when calibration.online.enabled; hands its proposals to calibration_.
  std::unique_ptr<OnlineRefinementStage> online_calibration_;
  std::unique_ptr<ThermalPreviewPublisher> preview_;  // null unless preview.rate_hz > 0 and a camera runs
  std::unique_ptr<SensorHub> sensors_;     // destroyed (drivers stopped) before lio_ and raw_
  ReplaySource* replay_ = nullptr;         // owned by sensors_ when replaying
  ProcessStats process_stats_;  // health thread only
  double cpu_percent_ = 0;       // last measurement, guarded by mutex_

  std::atomic<bool> shutdown_{false};
  bool shutdown_requested_by_command_ = false;  // command thread only
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  std::thread health_thread_;
  std::thread command_thread_;
};

}  // namespace thermolio::daemon
