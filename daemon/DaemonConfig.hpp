#pragma once
// Everything tunable in thermolio-daemon, with defaults. Loaded from --config YAML through the schema in
// DaemonConfig.cpp; units are in the key names.
//
// The sensor drivers' settings are kept here as the schema's own types (integers, numbers, strings, lists),
// with the drivers' defaults, and turned into the drivers' Config structs by livox_driver_config() and
// aravis_camera_config(). Rules the per-key schema cannot express (list items, keys that depend on each
// other) are checked by validate(), which the daemon runs after loading, like the schema's own checks.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/config/ConfigSchema.hpp"
#include "common/dds/Participant.hpp"
#include "common/lio/LioConfig.hpp"
#include "common/rig/RigCalibration.hpp"
#include "common/timesync/ClockSyncConfig.hpp"
#include "common/fusion/FusionConfig.hpp"
#include "daemon/fusion/FusionConfigKeys.hpp"
#include "daemon/lio/LioConfigKeys.hpp"
#include "daemon/drivers/camera/AravisCameraConfig.hpp"
#include "daemon/drivers/lidar/LivoxDriverConfig.hpp"

namespace thermolio::daemon {

// The ClockSync tunables a user sets (see common/timesync/ClockSyncConfig.hpp); the rest keep their defaults.
struct ClockSyncSettings {
  double window_s = timesync::ClockSyncConfig{}.window_s;
  int64_t min_samples = timesync::ClockSyncConfig{}.min_samples;
  double outlier_delay_s = timesync::ClockSyncConfig{}.outlier_delay_s;
  double max_drift_ppm = timesync::ClockSyncConfig{}.max_drift_ppm;
  double fixed_offset_s = timesync::ClockSyncConfig{}.fixed_offset_s;

  timesync::ClockSyncConfig clock_sync_config() const;
};

// sensors.lidar.*: the Livox SDK1 driver (daemon/drivers/lidar/LivoxDriverConfig.hpp).
struct LidarSettings {
  std::string driver = "none";  // "none" or "livox"
  // Each broadcast code and each address is one selector; the first broadcasting device matching any is
  // taken; both lists empty = the first device found.
  std::vector<std::string> broadcast_codes;
  std::vector<std::string> device_addresses;
  std::string host_address = drivers::LivoxDriverConfig{}.host_address;
  std::string listen_address = drivers::LivoxDriverConfig{}.listen_address;
  int64_t broadcast_port = drivers::LivoxDriverConfig{}.broadcast_port;
  int64_t data_port = drivers::LivoxDriverConfig{}.data_port;
  int64_t cmd_port = drivers::LivoxDriverConfig{}.cmd_port;
  int64_t imu_port = drivers::LivoxDriverConfig{}.imu_port;
  int64_t device_command_port = drivers::LivoxDriverConfig{}.device_command_port;
  double heartbeat_period_s = drivers::LivoxDriverConfig{}.heartbeat_period_s;
  double ack_timeout_s = drivers::LivoxDriverConfig{}.ack_timeout_s;
  int64_t command_retries = drivers::LivoxDriverConfig{}.command_retries;
  double reconnect_after_s = drivers::LivoxDriverConfig{}.reconnect_after_s;
  double stall_timeout_s = drivers::LivoxDriverConfig{}.stall_timeout_s;
  int64_t expected_data_type = -1;  // -1: any of 0..5
  bool imu_enabled = drivers::LivoxDriverConfig{}.enable_imu;
  int64_t receive_buffer_bytes = drivers::LivoxDriverConfig{}.receive_buffer_bytes;
  ClockSyncSettings clock_sync;
};

// sensors.camera.*: the GigE Vision camera through Aravis (daemon/drivers/camera/AravisCameraConfig.hpp).
struct CameraSettings {
  std::string driver = "none";  // "none" or "aravis"
  std::string serial_number;
  std::string ip_address;
  std::string device_id;
  std::string pixel_format = drivers::camera::AravisCameraConfig{}.pixel_format;
  double frame_rate_hz = drivers::camera::AravisCameraConfig{}.frame_rate_hz;
  int64_t width_px = drivers::camera::AravisCameraConfig{}.width_px;
  int64_t height_px = drivers::camera::AravisCameraConfig{}.height_px;
  int64_t buffer_count = drivers::camera::AravisCameraConfig{}.buffer_count;
  int64_t packet_size_bytes = drivers::camera::AravisCameraConfig{}.packet_size_bytes;
  int64_t packet_delay_ns = drivers::camera::AravisCameraConfig{}.packet_delay_ns;
  double stall_timeout_s = drivers::camera::AravisCameraConfig{}.stall_timeout_s;
  double lost_timeout_s = drivers::camera::AravisCameraConfig{}.lost_timeout_s;
  double reconnect_period_s = drivers::camera::AravisCameraConfig{}.reconnect_period_s;
  ClockSyncSettings clock_sync;
};

struct LioStageConfig;      // daemon/lio/LioStage.hpp
struct LioPublisherConfig;  // daemon/lio/LioPublisher.hpp

// lio.*: the LIO stage (daemon/lio/) and the estimator's LioConfig (common/lio/LioConfig.hpp).
struct LioSettings {
  bool enabled = true;
  // Which LiDAR's estimator defaults the lio.* estimator keys start from: mid70, avia, horizon, or auto
  // (the model a replayed recording was made with, else the rig file's lidar.model). Keys the file sets
  // override the preset's values.
  std::string preset = "auto";
  double pose_rate_hz = 50.0;
  bool publish_cloud = true;
  int64_t queue_capacity = 20000;
  double reset_after_gap_s = 0.5;
  std::string trajectory_file;  // write the trajectory (TUM) here at exit; --trajectory-out
  std::string stats_file;       // one CSV line per scan; --lio-stats-out
  std::string defaults_model = "avia";  // not a key: the model whose defaults `estimator` started from
  // The estimator's keys: doubles and booleans in `estimator`, integers in `estimator_ints` (the schema binds
  // int64); estimator_config() is the two together.
  lio::LioConfig estimator = lio::lio_defaults_for("avia");
  LioIntegerKeys estimator_ints = LioIntegerKeys::of(estimator);

  lio::LioConfig estimator_config() const {
    lio::LioConfig c = estimator;
    estimator_ints.write(c);
    return c;
  }
};

struct FusionStageConfig;       // daemon/fusion/FusionStage.hpp

// fusion.*, map.*: the thermal fusion stage (daemon/fusion/) and common/fusion's FusionConfig.
struct FusionSettings {
  // On by default: it runs whenever lio.enabled (it needs the poses). Without a camera (none configured, none
  // in the recording, or one that stopped) the scans pass through unpainted, as the LIO publisher would send
  // them, so turning it off is only needed to save the CPU.
  bool enabled = true;
  int64_t frame_queue_capacity = 100;  // thermal frames (2 s at 50 Hz) between the camera and the fusion
  int64_t scan_queue_capacity = 20;    // scans (2 s at 10 Hz) between the LIO and the fusion
  // A scan waits at most this long (wall time) for the frames around it; and when no frame arrived for this
  // long the camera counts as absent and scans are not held back at all.
  double camera_timeout_s = 0.5;
  std::string map_file;       // write the map here at exit (by extension) and MAP.tlmap beside it; --map-out
  double tile_rate_hz = 1.0;  // map.tile_rate_hz: changed tiles are republished at most this often
  // map.tile_budget_kbit_s: encoded map tiles per second on thermolio/map_tile (with the cloud's ~1.2 Mbit/s,
  // under the 4 Mbit/s a tablet on Wi-Fi keeps up with); tiles over it wait, longest-waiting first.
  double tile_budget_kbit_s = 2500.0;
  bool tile_statistics = false;  // map.tile_statistics: live tiles with every statistic (false: position + temperature)
  // Every FusionConfig field as a key: doubles in `config`, integers in `ints`; fusion_config() joins them.
  fusion::FusionConfig config;
  FusionIntegerKeys ints = FusionIntegerKeys::of(config);

  fusion::FusionConfig fusion_config() const {
    fusion::FusionConfig c = config;
    ints.write(c);
    return c;
  }
};

struct DaemonConfig {
  std::string device_id;             // empty: the host name
  std::string site = "default";      // DDS partition this rig publishes in
  int64_t dds_domain_id = -1;        // -1: the domain of CYCLONEDDS_URI
  std::string dds_profile;           // empty: CYCLONEDDS_URI
  double health_period_s = 1.0;
  std::string output_directory = "out";
  std::string log_level = "info";
  LidarSettings lidar;
  CameraSettings camera;
  bool start_on_launch = false;      // start acquisition right away instead of waiting for `start`
  bool raw_publish = false;          // publish thermolio/raw/{lidar,imu,thermal}
  std::string replay_file;           // non-empty: replay this recording instead of the live sensors
  std::string replay_device_id;      // replay only this device's streams; empty: all
  double replay_rate = 1.0;          // 1: recorded speed; 0: as fast as possible
  bool replay_exit_when_done = false;  // shut down once the replay is delivered (batch reprocessing)
  std::string rig_file;              // rig calibration (common/rig); empty: the built-in default rig
  LioSettings lio;
  FusionSettings fusion;

  // The schema binds the keys to the fields of *this: keep the config at a fixed address while it lives.
  config::ConfigSchema schema();
  // What the per-key schema cannot check: the items of the lists, and keys that depend on each other (a
  // camera selector when the driver is aravis, width and height together, ...), then the drivers' own
  // validation of the settings of the drivers in use. Throws config::ConfigError(source, key, why).
  void validate(const std::string& source) const;

  dds::ParticipantConfig participant_config() const;
  // The effective device id (device_id, or the host name when empty).
  std::string resolved_device_id() const;
  // The drivers' configurations (call validate() first: the conversions assume valid values).
  drivers::LivoxDriverConfig livox_driver_config() const;
  drivers::camera::AravisCameraConfig aravis_camera_config() const;

  // The rig file (rig.file), or the built-in default rig (the paper's, which the simulator uses) when empty.
  // Throws config::ConfigError naming the file and the key.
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
};

// Loads a configuration with lio.preset honoured: `load` (the file, then the command line, into a schema bound
// to `config`) runs once; when the preset stands for another LiDAR than the estimator keys' defaults, they are
// reset to that LiDAR's (apply_lio_preset) and `load` runs again, so whatever the file and command line set
// still wins. Throws config::ConfigError (source, "lio.preset") for a model without LIO defaults.
void load_with_lio_preset(DaemonConfig& config, const std::function<void()>& load, const std::string& source);

// A device id is what other programs type after --device: 1..64 of [A-Za-z0-9_.-].
bool is_valid_device_id(const std::string& id);
// Dotted-quad IPv4 text ("192.168.1.50"), as inet_pton accepts it.
bool is_ipv4_address(const std::string& text);
// A Livox broadcast code: the serial on the device's label, 1..15 of [A-Za-z0-9].
bool is_livox_broadcast_code(const std::string& text);

}  // namespace thermolio::daemon
