#include "daemon/DaemonConfig.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "common/mapio/CloudWriter.hpp"
#include "common/util/Logging.hpp"
#include "daemon/calib/RecordedCamera.hpp"
#include "daemon/fusion/FusionStage.hpp"
#include "daemon/lio/LioPublisher.hpp"
#include "daemon/lio/LioStage.hpp"
#include "daemon/lio/RecordedLidarModel.hpp"

namespace thermolio::daemon {

bool is_empty_or_cloud_file(const std::string& path) {
  return path.empty() || mapio::is_cloud_extension_supported(path);
}

config::ConfigSchema DaemonConfig::schema() {
  config::ConfigSchema s;
  s.add_group("", this);
  return s;
}

void DaemonConfig::validate(const std::string& source) const {
  try {
    config::validate_keys(*this, "");
    using config::refuse;
    const drivers::LivoxDriverConfig& livox = lidar.livox;
    if (livox.reconnect_after_s <= livox.heartbeat_period_s) {
      refuse("sensors.lidar", "reconnect_after_s", livox.reconnect_after_s,
             "must be longer than sensors.lidar.heartbeat_period_s (" +
                 config::format_plain(livox.heartbeat_period_s) + ")");
    }
    if (livox.stall_timeout_s > livox.reconnect_after_s) {
      refuse("sensors.lidar", "stall_timeout_s", livox.stall_timeout_s,
             "must not exceed sensors.lidar.reconnect_after_s (" +
                 config::format_plain(livox.reconnect_after_s) + ")");
    }
    lio.estimator().validate("lio");
    fusion.config().validate("fusion");
    preview.validate("preview");
    calibration_online.validate("calibration.online");
    // The drivers' own rules hold for the settings in the file whichever driver is chosen (switching one on
    // later must not reveal an error); only the camera to open is needed just when the aravis driver runs.
    drivers::validate(livox, "sensors.lidar");
    if (camera.driver == "aravis") {
      drivers::camera::validate(camera.aravis, "sensors.camera");
    } else {
      drivers::camera::validate_settings(camera.aravis, "sensors.camera");
    }
  } catch (const config::KeyRefused& e) {
    throw config::ConfigError(source, e.key(), e.reason());
  }
}

dds::ParticipantConfig DaemonConfig::participant_config() const {
  dds::ParticipantConfig pc;
  if (dds_domain_id >= 0) pc.domain_id = static_cast<uint32_t>(dds_domain_id);
  pc.profile_path = dds_profile;
  pc.partitions = {site};
  return pc;
}

std::string DaemonConfig::resolved_device_id() const {
  if (!device_id.empty()) return device_id;
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) return "thermolio";
  std::string id(host);
  std::replace_if(
      id.begin(), id.end(), [](unsigned char c) { return !(std::isalnum(c) || c == '-' || c == '_'); }, '-');
  return is_valid_device_id(id) ? id : "thermolio";
}

bool DaemonConfig::camera_in_use() const {
  return replay_file.empty() ? camera.driver != "none" : recording_has_thermal(replay_file, replay_device_id);
}

rig::RigCalibration DaemonConfig::load_rig() const {
  if (rig_file.empty()) {
    // No built-in rig: a camera's intrinsics, radiometry and T_cam_lidar are the rig's own, from its file. A
    // LiDAR alone runs on the Avia's factory IMU offset (rig::lidar_only_rig).
    const bool replaying = !replay_file.empty();
    if (camera_in_use()) {
      throw config::ConfigError(
          "daemon config", "rig.file",
          std::string(replaying ? "the replayed recording " + replay_file + " has thermal frames"
                                : "the camera is on (sensors.camera.driver " + camera.driver + ")") +
              " but no rig file is set: the camera's intrinsics, radiometry and T_cam_lidar come from it. "
              "Set rig.file "
              "or give --rig RIG.yaml: the rig's calibration (thermolio-calib writes one), for the simulator "
              "deploy/config/sim-rig.yaml or the rig.yaml of its truth folder");
    }
    return rig::lidar_only_rig();
  }
  try {
    return rig::RigCalibration::load_file(rig_file);
  } catch (const config::ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw config::ConfigError(rig_file, "rig.file", e.what());
  }
}

std::string DaemonConfig::lio_preset_model() const {
  if (lio.preset != "auto") return lio.preset;
  if (!replay_file.empty()) {
    if (auto model = recorded_lidar_model(replay_file, replay_device_id)) return *model;
  }
  return load_rig().lidar.model;
}

void DaemonConfig::apply_lio_preset(const std::string& model) {
  lio.estimator() = lio::lio_defaults_for(model);
  lio.defaults_model = model;
}

void load_with_lio_preset(DaemonConfig& config, const std::function<void()>& load,
                          const std::string& source) {
  load();
  const std::string model = config.lio_preset_model();
  if (model == config.lio.defaults_model) return;
  try {
    config.apply_lio_preset(model);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(source, "lio.preset",
                              "no LIO defaults for LiDAR model '" + model + "' (" + e.what() +
                                  "); set lio.preset to mid70, avia or horizon");
  }
  load();
}

LioStageConfig DaemonConfig::lio_stage_config(const rig::RigCalibration& rig) const {
  LioStageConfig c = lio.stage;
  c.pipeline.T_imu_lidar = rig.T_imu_lidar;
  return c;
}

LioPublisherConfig DaemonConfig::lio_publisher_config() const {
  LioPublisherConfig c = lio.publisher;
  c.publish_cloud = c.publish_cloud && !fusion_active();  // the fusion publishes the cloud instead
  return c;
}

FusionStageConfig DaemonConfig::fusion_stage_config(const rig::RigCalibration& rig,
                                                    const std::string& session_id) const {
  FusionStageConfig c = fusion.stage;
  fusion::FusionPipelineConfig& p = c.pipeline;
  p.intrinsics = rig.camera.intrinsics;
  p.radiometry = rig.camera.radiometry;
  // Body = IMU: p_cam = T_cam_lidar * p_lidar = T_cam_lidar * T_imu_lidar^-1 * p_body.
  p.T_cam_body = rig.T_cam_lidar * rig.T_imu_lidar.inverse();
  // fusion.frame_queue_capacity bounds both the queue and the frames held for their scans (its help says so).
  p.max_held_frames = c.frame_queue_capacity;
  p.session_id = session_id;
  p.calibration_revision = rig.calibration.revision;
  return c;
}

ThermalPreviewPublisherConfig DaemonConfig::preview_config() const {
  ThermalPreviewPublisherConfig c = preview;
  c.correction.emissivity = fusion.config().emissivity;
  c.correction.reflected_temperature_c = fusion.config().reflected_temperature_c;
  return c;
}

}  // namespace thermolio::daemon
