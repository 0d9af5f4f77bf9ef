#pragma once
// Everything tunable in thermolio-daemon, with defaults. Every key is declared once, with its field
// (common/config/Key.hpp): the daemon's own settings here, the components' in their Config structs, which
// stand in the tree as groups (sensors.lidar.* are drivers::LivoxDriverConfig's keys, lio.* the LIO
// stage's and lio::LioConfig's, fusion.* fusion::FusionConfig's, preview.* the thermal preview's).
// schema() binds them all; validate() checks what no single key can: the rules across keys and the drivers
// in use. Units are in the key names.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/config/ConfigSchema.hpp"
#include "common/config/TextRules.hpp"
#include "daemon/analysis/AnomalyPublisherConfig.hpp"
#include "daemon/calib/OnlineRefinementStageConfig.hpp"
#include "common/dds/Participant.hpp"
#include "common/fusion/FusionConfig.hpp"
#include "common/lio/LioConfig.hpp"
#include "common/rig/RigCalibration.hpp"
#include "daemon/drivers/camera/AravisCameraConfig.hpp"
#include "daemon/drivers/imu/MavlinkImuConfig.hpp"
#include "daemon/drivers/lidar/LivoxDriverConfig.hpp"
#include "daemon/fusion/FusionStageConfig.hpp"
#include "daemon/fusion/MapTilePublisherConfig.hpp"
#include "daemon/lio/LioPublisherConfig.hpp"
#include "daemon/lio/LioStageConfig.hpp"
#include "daemon/preview/ThermalPreviewPublisherConfig.hpp"

namespace thermolio::daemon {

using config::is_ipv4_address;
using config::is_valid_device_id;
using drivers::is_livox_broadcast_code;

// A file name thermolio's cloud writers take by its extension (.ply, .pcd, .las, .csv), or empty.
bool is_empty_or_cloud_file(const std::string& path);

// sensors.lidar.*: which driver, and the Livox SDK1 driver's own keys beside it.
struct LidarSettings {
  std::string driver =
      config::key(&driver, "driver", "none", {"none", "livox"},
                  "LiDAR driver: livox (Livox SDK1 over UDP: Mid-40, Mid-70, Avia, Horizon) or none");
  drivers::LivoxDriverConfig livox = config::group(&livox, "");
};

// sensors.imu.*: where the rig's IMU comes from, and the MAVLink driver's keys beside it.
struct ImuSettings {
  std::string driver =
      config::key(&driver, "driver", "lidar", {"lidar", "mavlink", "none"},
                  "IMU: lidar (the LiDAR's built-in one: Avia, Horizon), mavlink (a flight controller's over "
                  "MAVLink UDP, an external IMU: rig.yaml's T_imu_lidar says where it sits) or none");
  drivers::MavlinkImuConfig mavlink = config::group(&mavlink, "");
};

// sensors.camera.*: which driver, and the Aravis camera's own keys beside it.
struct CameraSettings {
  std::string driver = config::key(&driver, "driver", "none", {"none", "aravis"},
                                   "Thermal camera driver: aravis (GigE Vision through Aravis 0.8) or none");
  drivers::camera::AravisCameraConfig aravis = config::group(&aravis, "");
};

// lio.*: the LIO stage (daemon/lio/), its publisher, and through the stage the estimator's keys
// (common/lio/LioConfig.hpp).
struct LioSettings {
  bool enabled = config::key(&enabled, "enabled", true,
                             "Run the LiDAR-inertial odometry: publish pose and cloud, keep the trajectory");
  // Keys the file sets override the preset's values.
  std::string preset =
      config::key(&preset, "preset", "auto", {"auto", "mid70", "avia", "horizon"},
                  "LiDAR whose estimator defaults the lio.* estimator keys start from (keys set in the file "
                  "win); auto: the model of the replayed recording, else the rig file's lidar.model");
  // lio.pose_rate_hz, lio.publish_cloud
  LioPublisherConfig publisher = config::group(&publisher, "");
  std::string trajectory_file =
      config::key(&trajectory_file, "trajectory_file", "",
                  "Write the trajectory (TUM: t x y z qx qy qz qw, body = IMU frame, raw-topic stamps) here "
                  "at exit; empty: only on `save` (--trajectory-out)");
  // lio.queue_capacity, lio.stats_file, lio.reset_after_gap_s and the estimator's keys (lio.scan.*,
  // lio.map.*, lio.max_iterations, ...; the defaults shown are those of the preset in force).
  LioStageConfig stage = config::group(&stage, "");
  // Not a key: the model whose defaults the estimator's keys started from.
  std::string defaults_model = "avia";

  lio::LioConfig& estimator() { return stage.pipeline.lio; }
  const lio::LioConfig& estimator() const { return stage.pipeline.lio; }
};

// fusion.*, map.*: the thermal fusion stage (daemon/fusion/), its map tiles, and common/fusion's
// FusionConfig.
struct FusionSettings {
  // On by default: it runs whenever lio.enabled (it needs the poses). Without a camera (none configured, none
  // in the recording, or one that stopped) the scans pass through unpainted, as the LIO publisher would send
  // them, so turning it off is only needed to save the CPU.
  bool enabled =
      config::key(&enabled, "fusion.enabled", true,
                  "Run the thermal fusion (needs lio.enabled): temperatures on thermolio/cloud, the thermal "
                  "voxel map, thermolio/map_tile; without a camera the scans pass through unpainted");
  // fusion.frame_queue_capacity, fusion.scan_queue_capacity, fusion.camera_timeout_s and the fusion's keys
  // (common/fusion/FusionConfig.hpp).
  FusionStageConfig stage = config::group(&stage, "fusion");
  std::string map_file =
      config::key(&map_file, "fusion.map_file", "",
                  {"empty or a file ending in .ply, .pcd, .las or .csv", is_empty_or_cloud_file},
                  "Write the thermal map here at exit (.ply, .pcd, .las or .csv by extension) and the map "
                  "itself as MAP.tlmap beside it; empty: only on `save` (--map-out)");
  MapTilePublisherConfig map = config::group(&map, "map");

  fusion::FusionConfig& config() { return stage.pipeline.fusion; }
  const fusion::FusionConfig& config() const { return stage.pipeline.fusion; }
};

struct DaemonConfig {
  // anomaly.*: live thermal anomalies on the map (daemon/analysis/AnomalyPublisher.hpp).
  AnomalyPublisherConfig anomaly = config::group(&anomaly, "anomaly");
  std::string device_id =
      config::key(&device_id, "device_id", "",
                  {"empty or " + std::string(config::kDeviceIdRule), config::is_empty_or_device_id},
                  "Rig name used as the DDS key of every sample; empty: host name");
  std::string site =
      config::key(&site, "site", "default", {config::kDeviceIdRule, config::is_valid_device_id},
                  "DDS partition of the site this rig works on");
  int64_t dds_domain_id = config::key(&dds_domain_id, "dds.domain_id", -1, {-1, 232},
                                      "DDS domain id; -1: the domain of CYCLONEDDS_URI");
  std::string dds_profile =
      config::key(&dds_profile, "dds.profile", "",
                  "Cyclone DDS XML profile (deploy/cyclonedds/*.xml); empty: CYCLONEDDS_URI");
  double health_period_s = config::key(&health_period_s, "health.period_s", 1.0, {0.1, 60.0},
                                       "Period of the Health topic in seconds", config::runtime);
  std::string output_directory =
      config::key(&output_directory, "output.directory", "out",
                  {"a non-empty path", [](const std::string& v) { return !v.empty(); }},
                  "Folder for saved trajectories, maps and reports");
  std::string log_level =
      config::key(&log_level, "log.level", "info", {"trace", "debug", "info", "warn", "error"}, "Log level",
                  config::runtime);
  LidarSettings lidar = config::group(&lidar, "sensors.lidar");
  CameraSettings camera = config::group(&camera, "sensors.camera");
  ImuSettings imu = config::group(&imu, "sensors.imu");
  bool start_on_launch = config::key(&start_on_launch, "pipeline.start_on_launch", false,
                                     "Start acquisition at launch instead of on `start`");
  bool raw_publish = config::key(&raw_publish, "raw.publish", false,
                                 "Publish the sensor streams on raw/lidar, raw/imu, raw/thermal (lossless)");
  std::string replay_file = config::key(
      &replay_file, "replay.file", "",
      "MCAP recording with raw topics to use as the sensor source instead of the drivers (--replay)");
  std::string replay_device_id =
      config::key(&replay_device_id, "replay.device_id", "",
                  {"empty or " + std::string(config::kDeviceIdRule), config::is_empty_or_device_id},
                  "Replay only this device's streams; empty: all");
  double replay_rate = config::key(&replay_rate, "replay.rate", 1.0, {0.0, 1000.0},
                                   "Replay speed: 1 = as recorded, 0 = as fast as possible");
  bool replay_exit_when_done =
      config::key(&replay_exit_when_done, "replay.exit_when_done", false,
                  "Shut down when the replay has been delivered (batch reprocessing)");
  double session_utc_offset_h =
      config::key(&session_utc_offset_h, "session.utc_offset_h", 0.0, {-14.0, 14.0},
                  "The site's offset from UTC in hours (e.g. 8 for China Standard Time): a saved session's "
                  "session.json gives its local time of day, which the analysis of epochs across the day reads");
  std::string session_save_at_exit =
      config::key(&session_save_at_exit, "session.save_at_exit", "",
                  "Save the session into this folder at exit, as the `save` command does (--save-out); empty: "
                  "not");
  std::string rig_file =
      config::key(&rig_file, "rig.file", "",
                  "Rig calibration file (common/rig/README.md: extrinsics T_imu_lidar, camera, clock "
                  "offsets); needed when a camera runs (the simulator's: deploy/config/sim-rig.yaml); empty with a "
                  "LiDAR alone: the Avia's factory IMU offset");
  LioSettings lio = config::group(&lio, "lio");
  FusionSettings fusion = config::group(&fusion, "");
  // preview.*: thermolio/thermal_image (daemon/preview/), whenever a camera runs.
  ThermalPreviewPublisherConfig preview = config::group(&preview, "preview");
  // calibration.online.*: T_cam_lidar refined from the running data (daemon/calib/OnlineRefinementStage.hpp),
  // with the fusion and a camera.
  OnlineRefinementStageConfig calibration_online = config::group(&calibration_online, "calibration.online");

  // The schema binds the keys to the fields of *this: keep the config at a fixed address while it lives.
  config::ConfigSchema schema();
  // What no single key checks: the rules across keys of the daemon, the estimator and the fusion, and the
  // drivers in use (a camera selector when the driver is aravis, width and height together, ...); and the
  // keys themselves again, for fields code changed after loading. Throws config::ConfigError(source, key,
  // why).
  void validate(const std::string& source) const;

  dds::ParticipantConfig participant_config() const;
  // Whether thermal frames will come: from the replayed recording (replay.file has raw/thermal of
  // replay.device_id), else from a camera driver (sensors.camera.driver not none).
  bool camera_in_use() const;
  // The effective device id (device_id, or the host name when empty).
  std::string resolved_device_id() const;

  // The rig file (rig.file); when empty, the LiDAR-only rig (rig::lidar_only_rig), or a ConfigError naming
  // rig.file when a camera runs (the driver, or thermal frames in the replayed recording). Throws
  // config::ConfigError naming the file and the key.
  rig::RigCalibration load_rig() const;
  // The LiDAR model lio.preset stands for: the preset itself, or for auto the model of the replayed
  // recording's raw/lidar samples, else the rig's lidar.model.
  std::string lio_preset_model() const;
  // Resets the estimator keys to lio_defaults_for(model) (the caller loads the file again on top, so that the
  // keys it sets win). The fields keep their addresses: a schema bound to *this stays valid.
  void apply_lio_preset(const std::string& model);
  // The LIO stage's and publisher's settings (after validate()).
  LioStageConfig lio_stage_config(const rig::RigCalibration& rig) const;
  // The LIO publisher's cloud is off when the fusion stage publishes thermolio/cloud instead.
  LioPublisherConfig lio_publisher_config() const;
  // Whether the fusion stage runs: fusion.enabled and lio.enabled.
  bool fusion_active() const { return fusion.enabled && lio.enabled; }
  // The fusion stage's settings from the keys and the rig (camera, radiometry, T_cam_body =
  // T_cam_lidar * T_imu_lidar^-1), after validate().
  FusionStageConfig fusion_stage_config(const rig::RigCalibration& rig, const std::string& session_id) const;
  // The preview publisher's settings: the preview.* keys and the fusion's surface correction.
  ThermalPreviewPublisherConfig preview_config() const;
};

// Loads a configuration with lio.preset honoured: `load` (the file, then the command line, into a schema
// bound to `config`) runs once; when the preset stands for another LiDAR than the estimator keys' defaults,
// they are reset to that LiDAR's (apply_lio_preset) and `load` runs again, so whatever the file and command
// line set still wins. Throws config::ConfigError (source, "lio.preset") for a model without LIO defaults.
void load_with_lio_preset(DaemonConfig& config, const std::function<void()>& load, const std::string& source);

}  // namespace thermolio::daemon
