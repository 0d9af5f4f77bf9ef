// DaemonConfig: the schema of the daemon's keys against the struct's own defaults, the default YAML that
// --print-default-config writes, device id rules, and the participant configuration derived from it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "daemon/DaemonConfig.hpp"
#include "sim/gige/GigECameraServer.hpp"
#include "sim/livox/LivoxEmulatorConfig.hpp"
#include "tests/unit/support/KeyFieldTables.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::daemon {
namespace {

using config::ConfigError;
using ::testing::HasSubstr;

// A double as YAML text: shortest round-trip digits, kept a float.
std::string yaml_number(double v) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof(buf), v).ptr;
  std::string s(buf, end);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }
std::string list_text(const std::vector<std::string>& items) {
  std::string s = "[";
  for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + quoted(items[i]);
  return s + "]";
}
std::string bool_text(bool b) { return b ? "true" : "false"; }

void add_clock_sync_fields(std::map<std::string, std::string>& m, const std::string& prefix,
                           const timesync::ClockSyncConfig& c) {
  m[prefix + ".clock_sync.window_s"] = yaml_number(c.window_s);
  m[prefix + ".clock_sync.min_samples"] = std::to_string(c.min_samples);
  m[prefix + ".clock_sync.outlier_delay_s"] = yaml_number(c.outlier_delay_s);
  m[prefix + ".clock_sync.max_drift_ppm"] = yaml_number(c.max_drift_ppm);
  m[prefix + ".clock_sync.fixed_offset_s"] = yaml_number(c.fixed_offset_s);
  m[prefix + ".clock_sync.bucket_s"] = yaml_number(c.bucket_s);
  m[prefix + ".clock_sync.jump_threshold_s"] = yaml_number(c.jump_threshold_s);
  m[prefix + ".clock_sync.jump_confirm_samples"] = std::to_string(c.jump_confirm_samples);
  m[prefix + ".clock_sync.reacquire_after_s"] = yaml_number(c.reacquire_after_s);
}

// The struct's fields by key, written independently of the schema.
std::map<std::string, std::string> fields_as_text(const DaemonConfig& c) {
  const auto q = quoted;
  std::map<std::string, std::string> m{
      {"device_id", q(c.device_id)},
      {"site", q(c.site)},
      {"dds.domain_id", std::to_string(c.dds_domain_id)},
      {"dds.profile", q(c.dds_profile)},
      {"health.period_s", yaml_number(c.health_period_s)},
      {"output.directory", q(c.output_directory)},
      {"log.level", q(c.log_level)},
      {"sensors.lidar.driver", q(c.lidar.driver)},
      {"sensors.lidar.broadcast_codes", list_text(c.lidar.livox.broadcast_codes)},
      {"sensors.lidar.device_addresses", list_text(c.lidar.livox.device_addresses)},
      {"sensors.lidar.host_address", q(c.lidar.livox.host_address)},
      {"sensors.lidar.listen_address", q(c.lidar.livox.listen_address)},
      {"sensors.lidar.broadcast_port", std::to_string(c.lidar.livox.broadcast_port)},
      {"sensors.lidar.data_port", std::to_string(c.lidar.livox.data_port)},
      {"sensors.lidar.cmd_port", std::to_string(c.lidar.livox.cmd_port)},
      {"sensors.lidar.separate_imu_port", c.lidar.livox.separate_imu_port ? "true" : "false"},
      {"sensors.lidar.imu_port", std::to_string(c.lidar.livox.imu_port)},
      {"sensors.lidar.device_command_port", std::to_string(c.lidar.livox.device_command_port)},
      {"sensors.lidar.heartbeat_period_s", yaml_number(c.lidar.livox.heartbeat_period_s)},
      {"sensors.lidar.ack_timeout_s", yaml_number(c.lidar.livox.ack_timeout_s)},
      {"sensors.lidar.command_retries", std::to_string(c.lidar.livox.command_retries)},
      {"sensors.lidar.reconnect_after_s", yaml_number(c.lidar.livox.reconnect_after_s)},
      {"sensors.lidar.stall_timeout_s", yaml_number(c.lidar.livox.stall_timeout_s)},
      {"sensors.lidar.expected_data_type", std::to_string(c.lidar.livox.expected_data_type)},
      {"sensors.lidar.imu_enabled", bool_text(c.lidar.livox.enable_imu)},
      {"sensors.lidar.receive_buffer_bytes", std::to_string(c.lidar.livox.receive_buffer_bytes)},
      {"sensors.lidar.point_interval_ns", yaml_number(c.lidar.livox.point_interval_ns)},
      {"sensors.lidar.imu_rate_hz", yaml_number(c.lidar.livox.imu_rate_hz)},
      {"sensors.lidar.max_gap_s", yaml_number(c.lidar.livox.max_gap_s)},
      {"sensors.imu.driver", q(c.imu.driver)},
      {"sensors.imu.listen_address", q(c.imu.mavlink.listen_address)},
      {"sensors.imu.listen_port", std::to_string(c.imu.mavlink.listen_port)},
      {"sensors.imu.system_id", std::to_string(c.imu.mavlink.system_id)},
      {"sensors.imu.imu_message", q(c.imu.mavlink.imu_message)},
      {"sensors.imu.imu_rate_hz", yaml_number(c.imu.mavlink.imu_rate_hz)},
      {"sensors.imu.timesync_period_s", yaml_number(c.imu.mavlink.timesync_period_s)},
      {"sensors.imu.own_system_id", std::to_string(c.imu.mavlink.own_system_id)},
      {"sensors.imu.own_component_id", std::to_string(c.imu.mavlink.own_component_id)},
      {"sensors.imu.stall_timeout_s", yaml_number(c.imu.mavlink.stall_timeout_s)},
      {"sensors.imu.lost_after_s", yaml_number(c.imu.mavlink.lost_after_s)},
      {"sensors.imu.max_gap_s", yaml_number(c.imu.mavlink.max_gap_s)},
      {"sensors.camera.driver", q(c.camera.driver)},
      {"sensors.camera.serial_number", q(c.camera.aravis.selector.serial_number)},
      {"sensors.camera.ip_address", q(c.camera.aravis.selector.ip_address)},
      {"sensors.camera.device_id", q(c.camera.aravis.selector.device_id)},
      {"sensors.camera.pixel_format", q(c.camera.aravis.pixel_format)},
      {"sensors.camera.frame_rate_hz", yaml_number(c.camera.aravis.frame_rate_hz)},
      {"sensors.camera.width_px", std::to_string(c.camera.aravis.width_px)},
      {"sensors.camera.height_px", std::to_string(c.camera.aravis.height_px)},
      {"sensors.camera.buffer_count", std::to_string(c.camera.aravis.buffer_count)},
      {"sensors.camera.packet_size_bytes", std::to_string(c.camera.aravis.packet_size_bytes)},
      {"sensors.camera.packet_delay_ns", std::to_string(c.camera.aravis.packet_delay_ns)},
      {"sensors.camera.stall_timeout_s", yaml_number(c.camera.aravis.stall_timeout_s)},
      {"sensors.camera.lost_timeout_s", yaml_number(c.camera.aravis.lost_timeout_s)},
      {"sensors.camera.reconnect_period_s", yaml_number(c.camera.aravis.reconnect_period_s)},
      {"pipeline.start_on_launch", bool_text(c.start_on_launch)},
      {"raw.publish", bool_text(c.raw_publish)},
      {"replay.file", q(c.replay_file)},
      {"replay.device_id", q(c.replay_device_id)},
      {"replay.rate", yaml_number(c.replay_rate)},
      {"replay.exit_when_done", bool_text(c.replay_exit_when_done)},
      {"session.utc_offset_h", yaml_number(c.session_utc_offset_h)},
      {"session.save_at_exit", q(c.session_save_at_exit)},
      {"rig.file", q(c.rig_file)},
      {"lio.enabled", bool_text(c.lio.enabled)},
      {"lio.preset", q(c.lio.preset)},
      {"lio.pose_rate_hz", yaml_number(c.lio.publisher.pose_rate_hz)},
      {"lio.publish_cloud", bool_text(c.lio.publisher.publish_cloud)},
      {"lio.queue_capacity", std::to_string(c.lio.stage.queue_capacity)},
      {"lio.reset_after_gap_s", yaml_number(c.lio.stage.pipeline.reset_after_gap_s)},
      {"lio.trajectory_file", q(c.lio.trajectory_file)},
      {"lio.stats_file", q(c.lio.stage.stats_file)},
      {"fusion.enabled", bool_text(c.fusion.enabled)},
      {"fusion.frame_queue_capacity", std::to_string(c.fusion.stage.frame_queue_capacity)},
      {"fusion.scan_queue_capacity", std::to_string(c.fusion.stage.scan_queue_capacity)},
      {"fusion.camera_timeout_s", yaml_number(c.fusion.stage.pipeline.camera_timeout_s)},
      {"fusion.map_file", q(c.fusion.map_file)},
      {"map.tile_rate_hz", yaml_number(c.fusion.map.tile_rate_hz)},
      {"map.tile_budget_kbit_s", yaml_number(c.fusion.map.tile_budget_kbit_s)},
      {"map.tile_statistics", bool_text(c.fusion.map.tile_statistics)},
      {"anomaly.enabled", bool_text(c.anomaly.enabled)},
      {"anomaly.interval_s", yaml_number(c.anomaly.interval_s)},
      {"anomaly.thread_nice", std::to_string(c.anomaly.thread_nice)},
      {"anomaly.cell_size_m", yaml_number(c.anomaly.detection.cell_size_m)},
      {"anomaly.plane_tolerance_m", yaml_number(c.anomaly.detection.plane_tolerance_m)},
      {"anomaly.min_plane_voxels", std::to_string(c.anomaly.detection.min_plane_voxels)},
      {"anomaly.edge_margin_m", yaml_number(c.anomaly.detection.edge_margin_m)},
      {"anomaly.background_radius_m", yaml_number(c.anomaly.detection.background_radius_m)},
      {"anomaly.background_window_c", yaml_number(c.anomaly.detection.background_window_c)},
      {"anomaly.same_surface_angle_deg", yaml_number(c.anomaly.detection.same_surface_angle_deg)},
      {"anomaly.same_surface_offset_m", yaml_number(c.anomaly.detection.same_surface_offset_m)},
      {"anomaly.camera_netd_c", yaml_number(c.anomaly.detection.camera_netd_c)},
      {"anomaly.max_defect_delta_c", yaml_number(c.anomaly.detection.max_defect_delta_c)},
      {"anomaly.min_observation_weight", yaml_number(c.anomaly.detection.min_observation_weight)},
      {"anomaly.detection_sigma", yaml_number(c.anomaly.detection.detection_sigma)},
      {"anomaly.min_detection_delta_c", yaml_number(c.anomaly.detection.min_detection_delta_c)},
      {"anomaly.extent_fraction", yaml_number(c.anomaly.detection.extent_fraction)},
      {"anomaly.min_report_delta_c", yaml_number(c.anomaly.detection.min_report_delta_c)},
      {"anomaly.min_report_area_m2", yaml_number(c.anomaly.detection.min_report_area_m2)},
      {"anomaly.crack_max_width_m", yaml_number(c.anomaly.detection.crack_max_width_m)},
      {"anomaly.crack_min_aspect", yaml_number(c.anomaly.detection.crack_min_aspect)},
      {"anomaly.min_crack_length_m", yaml_number(c.anomaly.detection.min_crack_length_m)},
      {"anomaly.bridge_min_aspect", yaml_number(c.anomaly.detection.bridge_min_aspect)},
      {"anomaly.reflection_min_area_m2", yaml_number(c.anomaly.detection.reflection_min_area_m2)},
      {"anomaly.reflection_max_edge_width_m", yaml_number(c.anomaly.detection.reflection_max_edge_width_m)},
      {"anomaly.reflection_margin_m", yaml_number(c.anomaly.detection.reflection_margin_m)},
      {"preview.rate_hz", yaml_number(c.preview.rate_hz)},
      {"preview.encoding", c.preview.image.encoding == preview::PreviewEncoding::kJpeg ? "jpeg" : "png"},
      {"preview.jpeg_quality", std::to_string(c.preview.image.jpeg_quality)},
      {"preview.range", c.preview.image.range == preview::PreviewRange::kFixed ? "fixed" : "auto"},
      {"preview.auto_percentile", yaml_number(c.preview.image.auto_percentile)},
      {"preview.min_span_k", yaml_number(c.preview.image.min_span_k)},
      {"preview.min_temperature_c", yaml_number(c.preview.image.min_temperature_c)},
      {"preview.max_temperature_c", yaml_number(c.preview.image.max_temperature_c)},
      {"preview.downscale", std::to_string(c.preview.image.downscale)}};
  add_clock_sync_fields(m, "sensors.lidar", c.lidar.livox.clock_sync);
  add_clock_sync_fields(m, "sensors.camera", c.camera.aravis.clock_sync);
  add_clock_sync_fields(m, "sensors.imu", c.imu.mavlink.clock_sync);
  return m;
}

// Every key's value as the schema shows it, walked: a key added to any of the structs is compared without
// being listed here.
std::map<std::string, std::string> values_by_key(DaemonConfig c) {
  std::map<std::string, std::string> values;
  for (const auto& k : c.schema().keys()) values[k.key] = k.value;
  return values;
}

// Equal in every key the schema binds (the estimator's and the fusion's too), and in every field this file
// reads apart from the schema.
void expect_equal(const DaemonConfig& a, const DaemonConfig& b) {
  const auto schema_a = values_by_key(a), schema_b = values_by_key(b);
  ASSERT_EQ(schema_a.size(), schema_b.size());
  for (const auto& [key, value] : schema_a) EXPECT_EQ(value, schema_b.at(key)) << key;
  const auto fields_a = fields_as_text(a), fields_b = fields_as_text(b);
  for (const auto& [key, text] : fields_a) EXPECT_EQ(text, fields_b.at(key)) << key;
}

// The keys lio::LioConfig and fusion::FusionConfig declare, as the daemon binds them (lio.*, fusion.*):
// tests/unit/daemon/lio/LioConfigKeysTest.cpp and tests/unit/daemon/fusion/FusionConfigKeysTest.cpp read
// their fields, each against the struct's declarations; fields_as_text() reads all the others.
std::set<std::string> estimator_keys() {
  std::set<std::string> keys = test::declared_keys<lio::LioConfig>("lio");
  keys.merge(test::declared_keys<fusion::FusionConfig>("fusion"));
  // The online refinement's keys are a component's Config as well, checked by its own tests
  // (tests/unit/common/calib/online): here only that the schema binds them.
  keys.merge(test::declared_keys<OnlineRefinementStageConfig>("calibration.online"));
  return keys;
}

timesync::ClockSyncConfig non_default_clock_sync(double scale) {
  timesync::ClockSyncConfig c;
  c.window_s = 12.5 * scale;
  c.min_samples = static_cast<int64_t>(7 * scale);
  c.outlier_delay_s = 0.003 * scale;
  c.max_drift_ppm = 120.0 * scale;
  c.fixed_offset_s = -0.0015 * scale;
  c.bucket_s = 0.2 * scale;
  c.jump_threshold_s = 0.3 * scale;
  c.jump_confirm_samples = static_cast<int64_t>(3 * scale);
  c.reacquire_after_s = 1.5 * scale;
  return c;
}

// Every field different from its default, and valid.
DaemonConfig non_default() {
  DaemonConfig c;
  c.device_id = "rig-42";
  c.site = "bridge_7";
  c.dds_domain_id = 12;
  c.dds_profile = "/etc/thermolio/wifi.xml";
  c.health_period_s = 2.5;
  c.output_directory = "/var/lib/thermolio";
  c.log_level = "debug";
  c.lidar.driver = "livox";
  c.lidar.livox.broadcast_codes = {"3GGDJ6K00100101", "1PQDH7600100321"};
  c.lidar.livox.device_addresses = {"192.168.1.105"};
  c.lidar.livox.host_address = "192.168.1.20";
  c.lidar.livox.listen_address = "192.168.1.20";
  c.lidar.livox.broadcast_port = 55001;
  c.lidar.livox.data_port = 56001;
  c.lidar.livox.cmd_port = 56002;
  c.lidar.livox.separate_imu_port = true;
  c.lidar.livox.imu_port = 56003;
  c.lidar.livox.device_command_port = 65001;
  c.lidar.livox.heartbeat_period_s = 0.75;
  c.lidar.livox.ack_timeout_s = 0.25;
  c.lidar.livox.command_retries = 5;
  c.lidar.livox.reconnect_after_s = 4.5;
  c.lidar.livox.stall_timeout_s = 0.8;
  c.lidar.livox.expected_data_type = 2;
  c.lidar.livox.enable_imu = false;
  c.lidar.livox.receive_buffer_bytes = 8 << 20;
  c.lidar.livox.point_interval_ns = 5000.0;
  c.lidar.livox.imu_rate_hz = 100.0;
  c.lidar.livox.max_gap_s = 30.0;
  c.lidar.livox.clock_sync = non_default_clock_sync(1.0);
  c.camera.driver = "aravis";
  c.camera.aravis.selector.serial_number = "MV0012345";
  c.camera.aravis.selector.ip_address = "192.168.1.64";
  c.camera.aravis.selector.device_id = "Hikrobot-MV-CI003-GL-N6-MV0012345";
  c.camera.aravis.pixel_format = "Mono14";
  c.camera.aravis.frame_rate_hz = 25.0;
  c.camera.aravis.width_px = 320;
  c.camera.aravis.height_px = 256;
  c.camera.aravis.buffer_count = 32;
  c.camera.aravis.packet_size_bytes = 8000;
  c.camera.aravis.packet_delay_ns = 2500;
  c.camera.aravis.stall_timeout_s = 0.75;
  c.camera.aravis.lost_timeout_s = 5.0;
  c.camera.aravis.reconnect_period_s = 2.0;
  c.imu.driver = "mavlink";
  c.imu.mavlink.listen_address = "192.168.1.20";
  c.imu.mavlink.listen_port = 14550;
  c.imu.mavlink.system_id = 2;
  c.imu.mavlink.imu_message = "scaled_imu";
  c.imu.mavlink.imu_rate_hz = 250.0;
  c.imu.mavlink.timesync_period_s = 0.5;
  c.imu.mavlink.own_system_id = 2;
  c.imu.mavlink.own_component_id = 190;
  c.imu.mavlink.stall_timeout_s = 0.25;
  c.imu.mavlink.lost_after_s = 2.5;
  c.imu.mavlink.max_gap_s = 30.0;
  c.camera.aravis.clock_sync = non_default_clock_sync(2.0);
  c.imu.mavlink.clock_sync = non_default_clock_sync(3.0);
  c.start_on_launch = true;
  c.raw_publish = true;
  c.replay_file = "/data/inspection.mcap";
  c.replay_device_id = "rig-7";
  c.replay_rate = 0.5;
  c.replay_exit_when_done = true;
  c.session_utc_offset_h = -5.5;
  c.session_save_at_exit = "/data/sessions/evening";
  c.rig_file = "/etc/thermolio/rig.yaml";
  c.lio.enabled = false;
  c.lio.preset = "mid70";
  c.lio.publisher.pose_rate_hz = 100.0;
  c.lio.publisher.publish_cloud = false;
  c.lio.stage.queue_capacity = 5000;
  c.lio.stage.pipeline.reset_after_gap_s = 2.0;
  c.lio.trajectory_file = "/tmp/est.tum";
  c.lio.stage.stats_file = "/tmp/stats.csv";
  c.fusion.enabled = false;
  c.fusion.stage.frame_queue_capacity = 60;
  c.fusion.stage.scan_queue_capacity = 12;
  c.fusion.stage.pipeline.camera_timeout_s = 1.5;
  c.fusion.map_file = "/tmp/map.las";
  c.fusion.map.tile_rate_hz = 0.5;
  c.fusion.map.tile_budget_kbit_s = 800.0;
  c.fusion.map.tile_statistics = true;
  c.anomaly.enabled = false;
  c.anomaly.interval_s = 7.5;
  c.anomaly.thread_nice = 15;
  c.anomaly.detection.cell_size_m *= 1.5;
  c.anomaly.detection.plane_tolerance_m *= 1.5;
  c.anomaly.detection.min_plane_voxels += 3;
  c.anomaly.detection.edge_margin_m *= 1.5;
  c.anomaly.detection.background_radius_m *= 1.5;
  c.anomaly.detection.background_window_c *= 1.5;
  c.anomaly.detection.same_surface_angle_deg *= 1.5;
  c.anomaly.detection.same_surface_offset_m *= 1.5;
  c.anomaly.detection.camera_netd_c *= 1.5;
  c.anomaly.detection.max_defect_delta_c *= 1.5;
  c.anomaly.detection.min_observation_weight *= 1.5;
  c.anomaly.detection.detection_sigma *= 1.5;
  c.anomaly.detection.min_detection_delta_c *= 1.5;
  c.anomaly.detection.extent_fraction *= 1.5;
  c.anomaly.detection.min_report_delta_c *= 1.5;
  c.anomaly.detection.min_report_area_m2 *= 1.5;
  c.anomaly.detection.crack_max_width_m *= 1.5;
  c.anomaly.detection.crack_min_aspect *= 1.5;
  c.anomaly.detection.min_crack_length_m *= 1.5;
  c.anomaly.detection.bridge_min_aspect *= 1.5;
  c.anomaly.detection.reflection_min_area_m2 *= 1.5;
  c.anomaly.detection.reflection_max_edge_width_m *= 1.5;
  c.anomaly.detection.reflection_margin_m *= 1.5;
  c.preview.rate_hz = 2.0;
  c.preview.image.encoding = preview::PreviewEncoding::kJpeg;
  c.preview.image.jpeg_quality = 70;
  c.preview.image.range = preview::PreviewRange::kFixed;
  c.preview.image.auto_percentile = 2.0;
  c.preview.image.min_span_k = 2.0;
  c.preview.image.min_temperature_c = -10.0;
  c.preview.image.max_temperature_c = 80.0;
  c.preview.image.downscale = 2;
  return c;
}

TEST(DaemonConfig, NonDefaultDiffersInEveryKeyAndIsValid) {
  // Guards the round-trip tests below: a field left at its default there would prove nothing.
  const auto defaults = fields_as_text(DaemonConfig{});
  const auto changed = fields_as_text(non_default());
  ASSERT_EQ(defaults.size(), changed.size());
  for (const auto& [key, text] : defaults) EXPECT_NE(changed.at(key), text) << key;
  EXPECT_NO_THROW(non_default().validate("non_default"));
}

TEST(DaemonConfig, SchemaCoversEveryFieldAndShowsTheStructDefaults) {
  // Walks the schema: a key added anywhere (the daemon's own, a driver's, anomaly.*, preview.*, ...) fails
  // here until a table written apart from the schema reads its field.
  DaemonConfig c;
  const auto expected = fields_as_text(DaemonConfig{});
  const auto estimator = estimator_keys();
  std::set<std::string> bound;
  for (const auto& k : c.schema().keys()) {
    bound.insert(k.key);
    if (estimator.count(k.key)) {
      EXPECT_FALSE(expected.count(k.key)) << "an estimator key read here too: " << k.key;
      continue;
    }
    if (!expected.count(k.key)) {
      ADD_FAILURE() << "schema key without a field in fields_as_text(): " << k.key;
      continue;
    }
    EXPECT_EQ(k.value, expected.at(k.key)) << k.key;
    EXPECT_FALSE(k.help.empty()) << k.key;
  }
  for (const auto& [key, text] : expected) EXPECT_TRUE(bound.count(key)) << "no schema key: " << key;
  for (const auto& key : estimator) EXPECT_TRUE(bound.count(key)) << "an estimator key not bound: " << key;
}

TEST(DaemonConfig, EveryDefaultIsValidUnderItsOwnSchema) {
  // Set each key to its default value as text: the defaults must pass the schema's checks.
  DaemonConfig c;
  config::ConfigSchema schema = c.schema();
  for (const auto& k : schema.keys()) {
    std::string text = k.value;
    if (k.type == "string" && text.size() >= 2) text = text.substr(1, text.size() - 2);
    EXPECT_NO_THROW(schema.set(k.key, text, true)) << k.key << " = " << text;
  }
  expect_equal(c, DaemonConfig{});
}

TEST(DaemonConfig, LoadingNothingKeepsTheDefaults) {
  DaemonConfig c = non_default();
  DaemonConfig reference = non_default();
  c.schema().load_yaml("", "empty");
  expect_equal(c, reference);
}

TEST(DaemonConfig, PrintedDefaultConfigLoadsBackIntoTheDefaults) {
  // What --print-default-config writes: a comment line, then the schema's YAML of a default config.
  DaemonConfig defaults;
  const std::string printed =
      "# thermolio-daemon 0.1.0 default configuration\n" + defaults.schema().to_yaml();
  DaemonConfig loaded = non_default();
  ASSERT_NO_THROW(loaded.schema().load_yaml(printed, "printed")) << printed;
  expect_equal(loaded, DaemonConfig{});
  EXPECT_THAT(printed, HasSubstr("dds:\n"));
  EXPECT_THAT(printed, HasSubstr("  domain_id: -1\n"));
  EXPECT_THAT(printed, HasSubstr("sensors:\n  lidar:\n"));
}

TEST(DaemonConfig, ChangedConfigRoundTripsThroughToYaml) {
  DaemonConfig source = non_default();
  const std::string yaml = source.schema().to_yaml();
  DaemonConfig loaded;
  loaded.schema().load_yaml(yaml, "saved");
  expect_equal(loaded, non_default());
}

TEST(DaemonConfig, RuntimeKeysAreHealthPeriodAndLogLevel) {
  DaemonConfig c;
  std::vector<std::string> runtime;
  for (const auto& k : c.schema().keys()) {
    if (k.runtime) runtime.push_back(k.key);
  }
  EXPECT_EQ(runtime, (std::vector<std::string>{"health.period_s", "log.level"}));
}

TEST(DeviceId, ValidIds) {
  for (const std::string& id :
       std::vector<std::string>{"a", "rig-01", "Rig_02.site", "0", std::string(64, 'x'), "a.b-c_D9"}) {
    EXPECT_TRUE(is_valid_device_id(id)) << id;
  }
}

TEST(DeviceId, InvalidIds) {
  for (const std::string& id :
       std::vector<std::string>{"", std::string(65, 'x'), "rig 1", "rig/1", "*", "rig*", "rig\n", "ümlaut",
                                "a:b", std::string("nul\0x", 5), "tab\tid", "comma,id"}) {
    EXPECT_FALSE(is_valid_device_id(id)) << "'" << id << "'";
  }
}

TEST(DeviceId, SchemaRefusesInvalidDeviceIdsAndSites) {
  DaemonConfig c;
  config::ConfigSchema schema = c.schema();
  try {
    schema.load_yaml("device_id: rig 1\n", "rig.yaml");
    FAIL() << "accepted a device id with a space";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "device_id");
    EXPECT_THAT(e.what(), HasSubstr("'rig 1'"));
  }
  EXPECT_THROW(schema.set("device_id", "*", true), ConfigError);
  EXPECT_THROW(schema.set("device_id", std::string(65, 'r'), true), ConfigError);
  // An empty device id means "the host name"; an empty site is not a partition.
  EXPECT_NO_THROW(schema.set("device_id", "", true));
  EXPECT_THROW(schema.set("site", "", true), ConfigError);
  EXPECT_THROW(schema.set("site", "site A", true), ConfigError);
  EXPECT_EQ(c.site, "default");
}

TEST(DeviceId, ResolvedDeviceIdIsTheConfiguredOneOrAValidHostName) {
  DaemonConfig c;
  c.device_id = "rig-9";
  EXPECT_EQ(c.resolved_device_id(), "rig-9");
  c.device_id.clear();
  EXPECT_TRUE(is_valid_device_id(c.resolved_device_id())) << c.resolved_device_id();
}

TEST(DaemonConfig, ParticipantConfigFollowsTheDdsKeys) {
  DaemonConfig c;
  dds::ParticipantConfig pc = c.participant_config();
  EXPECT_FALSE(pc.domain_id.has_value());  // -1: the domain of CYCLONEDDS_URI
  EXPECT_TRUE(pc.profile_path.empty());
  EXPECT_EQ(pc.partitions, std::vector<std::string>{"default"});

  c.dds_domain_id = 0;
  c.dds_profile = "deploy/cyclonedds/loopback.xml";
  c.site = "siteA";
  pc = c.participant_config();
  ASSERT_TRUE(pc.domain_id.has_value());
  EXPECT_EQ(*pc.domain_id, 0u);
  EXPECT_EQ(pc.profile_path, "deploy/cyclonedds/loopback.xml");
  EXPECT_EQ(pc.partitions, std::vector<std::string>{"siteA"});
}

TEST(DaemonConfig, DomainIdRangeIsEnforced) {
  DaemonConfig c;
  config::ConfigSchema schema = c.schema();
  EXPECT_THROW(schema.set("dds.domain_id", "-2", true), ConfigError);
  EXPECT_THROW(schema.set("dds.domain_id", "233", true), ConfigError);
  schema.set("dds.domain_id", "232", true);
  EXPECT_EQ(c.dds_domain_id, 232);
}

// The key a YAML text is refused for, by the schema or by validate() (as thermolio-daemon applies both);
// "" when accepted.
std::string refused_key(const std::string& yaml, std::string* message = nullptr) {
  DaemonConfig c;
  try {
    c.schema().load_yaml(yaml, "test.yaml");
    c.validate("test.yaml");
  } catch (const ConfigError& e) {
    if (message) *message = e.what();
    return e.key();
  }
  return "";
}

TEST(DaemonConfig, DriversAreNoneLivoxAndAravis) {
  EXPECT_EQ(refused_key("sensors: {lidar: {driver: livox}}"), "");
  EXPECT_EQ(refused_key("sensors: {camera: {driver: aravis, serial_number: GV01}}"), "");
  EXPECT_EQ(refused_key("sensors: {lidar: {driver: velodyne}}"), "sensors.lidar.driver");
  EXPECT_EQ(refused_key("sensors: {camera: {driver: v4l2}}"), "sensors.camera.driver");
}

TEST(DaemonConfig, PreviewKeysAreCheckedAloneAndTogether) {
  std::string message;
  EXPECT_EQ(refused_key("preview: {rate_hz: 0, encoding: jpeg, jpeg_quality: 60, range: fixed}"), "");
  EXPECT_EQ(refused_key("preview: {rate_hz: 0.05}", &message), "preview.rate_hz");
  EXPECT_THAT(message, HasSubstr("0.1 .. 60"));
  EXPECT_EQ(refused_key("preview: {encoding: webp}"), "preview.encoding");
  EXPECT_EQ(refused_key("preview: {jpeg_quality: 0}"), "preview.jpeg_quality");
  EXPECT_EQ(refused_key("preview: {range: minmax}"), "preview.range");
  EXPECT_EQ(refused_key("preview: {auto_percentile: 50}"), "preview.auto_percentile");
  EXPECT_EQ(refused_key("preview: {downscale: 9}"), "preview.downscale");
  EXPECT_EQ(refused_key("preview: {min_temperature_c: 40, max_temperature_c: 40}", &message),
            "preview.max_temperature_c");
  EXPECT_THAT(message, HasSubstr("preview.min_temperature_c"));
}

TEST(DaemonConfig, BadLidarPortsAreRefusedNamingTheKey) {
  std::string message;
  EXPECT_EQ(refused_key("sensors: {lidar: {broadcast_port: 65536}}", &message),
            "sensors.lidar.broadcast_port");
  EXPECT_THAT(message, HasSubstr("allowed 0 .. 65535"));
  EXPECT_EQ(refused_key("sensors: {lidar: {data_port: -1}}"), "sensors.lidar.data_port");
  EXPECT_EQ(refused_key("sensors: {lidar: {cmd_port: http}}"), "sensors.lidar.cmd_port");
  EXPECT_EQ(refused_key("sensors: {lidar: {device_command_port: 1e9}}"), "sensors.lidar.device_command_port");
  // Two of the host's sockets on one port cannot both be bound.
  EXPECT_EQ(refused_key("sensors: {lidar: {separate_imu_port: true, data_port: 56000, imu_port: 56000}}", &message),
            "sensors.lidar.imu_port");
  EXPECT_THAT(message, HasSubstr("sensors.lidar.data_port"));
  EXPECT_EQ(refused_key("sensors: {lidar: {data_port: 55000}}"), "sensors.lidar.data_port");  // broadcast's
  EXPECT_EQ(refused_key("sensors: {lidar: {data_port: 0, cmd_port: 0, imu_port: 0}}"), "");   // ephemeral
}

TEST(DaemonConfig, BadAddressesAreRefusedNamingTheKey) {
  std::string message;
  EXPECT_EQ(refused_key("sensors: {lidar: {host_address: 192.168.1}}", &message),
            "sensors.lidar.host_address");
  EXPECT_THAT(message, HasSubstr("'192.168.1'"));
  EXPECT_EQ(refused_key("sensors: {lidar: {listen_address: \"\"}}"), "sensors.lidar.listen_address");
  EXPECT_EQ(refused_key("sensors: {lidar: {host_address: localhost}}"), "sensors.lidar.host_address");
  EXPECT_EQ(refused_key("sensors: {lidar: {device_addresses: [192.168.1.105, 10.0.0.256]}}", &message),
            "sensors.lidar.device_addresses");
  EXPECT_THAT(message, HasSubstr("'10.0.0.256'"));
  EXPECT_EQ(refused_key("sensors: {camera: {ip_address: 192.168.1.64.1}}"), "sensors.camera.ip_address");
  EXPECT_EQ(refused_key("sensors: {camera: {ip_address: \" 192.168.1.64\"}}"), "sensors.camera.ip_address");
  EXPECT_EQ(refused_key("sensors: {camera: {ip_address: \"\"}}"), "");  // empty: not a selector
}

TEST(DaemonConfig, BadBroadcastCodesAreRefused) {
  EXPECT_EQ(refused_key("sensors: {lidar: {broadcast_codes: [1PQDH7600100321]}}"), "");
  EXPECT_EQ(refused_key("sensors: {lidar: {broadcast_codes: [1PQDH76001003210]}}"),
            "sensors.lidar.broadcast_codes");
  EXPECT_EQ(refused_key("sensors: {lidar: {broadcast_codes: [\"\"]}}"), "sensors.lidar.broadcast_codes");
  EXPECT_EQ(refused_key("sensors: {lidar: {broadcast_codes: [\"1PQ DH\"]}}"),
            "sensors.lidar.broadcast_codes");
  EXPECT_EQ(refused_key("sensors: {lidar: {broadcast_codes: 1PQDH7600100321}}"),
            "sensors.lidar.broadcast_codes");
}

TEST(DaemonConfig, BadCameraSettingsAreRefusedNamingTheKey) {
  std::string message;
  EXPECT_EQ(refused_key("sensors: {camera: {pixel_format: RGB8}}", &message), "sensors.camera.pixel_format");
  EXPECT_THAT(message, HasSubstr("one of: Mono16, Mono14"));
  EXPECT_EQ(refused_key("sensors: {camera: {pixel_format: mono16}}"), "sensors.camera.pixel_format");
  EXPECT_EQ(refused_key("sensors: {camera: {frame_rate_hz: 0}}"), "sensors.camera.frame_rate_hz");
  EXPECT_EQ(refused_key("sensors: {camera: {buffer_count: 1}}"), "sensors.camera.buffer_count");
  EXPECT_EQ(refused_key("sensors: {camera: {packet_size_bytes: 100}}", &message),
            "sensors.camera.packet_size_bytes");
  EXPECT_THAT(message, HasSubstr("576"));
  EXPECT_EQ(refused_key("sensors: {camera: {packet_size_bytes: 576}}"), "");
  EXPECT_EQ(refused_key("sensors: {camera: {packet_delay_ns: -5}}"), "sensors.camera.packet_delay_ns");
  EXPECT_EQ(refused_key("sensors: {camera: {serial_number: \"TL SIM\"}}"), "sensors.camera.serial_number");
  EXPECT_EQ(refused_key("sensors: {camera: {serial_number: ABCDEFGHIJKLMNOP}}"),
            "sensors.camera.serial_number");
  // Keys that depend on each other.
  EXPECT_EQ(refused_key("sensors: {camera: {width_px: 640}}"), "sensors.camera.height_px");
  EXPECT_EQ(refused_key("sensors: {camera: {height_px: 512}}"), "sensors.camera.width_px");
  EXPECT_EQ(refused_key("sensors: {camera: {width_px: 640, height_px: 512}}"), "");
  EXPECT_EQ(refused_key("sensors: {camera: {stall_timeout_s: 2.0, lost_timeout_s: 1.0}}"),
            "sensors.camera.lost_timeout_s");
  EXPECT_EQ(refused_key("sensors: {camera: {frame_rate_hz: 1.0, stall_timeout_s: 0.5}}"),
            "sensors.camera.stall_timeout_s");
  // The aravis driver needs to be told which camera; "none" does not.
  EXPECT_EQ(refused_key("sensors: {camera: {driver: aravis}}", &message), "sensors.camera.serial_number");
  EXPECT_THAT(message, HasSubstr("ip_address"));
  EXPECT_EQ(refused_key("sensors: {camera: {driver: aravis, ip_address: 10.1.2.3}}"), "");
  EXPECT_EQ(refused_key("sensors: {camera: {driver: aravis, device_id: Thermo-LIO-SimLWIR-640-TLSIM0001}}"),
            "");
}

TEST(DaemonConfig, LidarTimingRulesAndClockSyncRanges) {
  EXPECT_EQ(refused_key("sensors: {lidar: {heartbeat_period_s: 2.0, reconnect_after_s: 2.0}}"),
            "sensors.lidar.reconnect_after_s");
  EXPECT_EQ(refused_key("sensors: {lidar: {stall_timeout_s: 5.0}}"), "sensors.lidar.stall_timeout_s");
  EXPECT_EQ(refused_key("sensors: {lidar: {heartbeat_period_s: 0.05}}"), "sensors.lidar.heartbeat_period_s");
  EXPECT_EQ(refused_key("sensors: {lidar: {heartbeat_period_s: 0}}"),
            "");  // never: the driver's tests of a timeout
  EXPECT_EQ(refused_key("sensors: {lidar: {expected_data_type: 6}}"), "sensors.lidar.expected_data_type");
  EXPECT_EQ(refused_key("sensors: {lidar: {clock_sync: {window_s: 0.1}}}"),
            "sensors.lidar.clock_sync.window_s");
  EXPECT_EQ(refused_key("sensors: {lidar: {clock_sync: {outlier_delay_s: 0.5}}}"),
            "sensors.lidar.clock_sync.outlier_delay_s");
  EXPECT_EQ(refused_key("sensors: {camera: {clock_sync: {fixed_offset_s: 2}}}"),
            "sensors.camera.clock_sync.fixed_offset_s");
  EXPECT_EQ(refused_key("sensors: {camera: {clock_sync: {min_samples: 0}}}"),
            "sensors.camera.clock_sync.min_samples");
  EXPECT_EQ(refused_key("sensors: {camera: {clock_sync: {fixed_offset_s: -0.25, window_s: 600}}}"), "");
}

TEST(DaemonConfig, EveryValueInItsRangeGivesDriverConfigsTheDriversAccept) {
  // The schema's bounds and validate() must be at least as strict as the drivers' own checks: the
  // extremes of every range, with the drivers in use, pass the drivers' validate().
  for (bool low : {true, false}) {
    DaemonConfig c;
    config::ConfigSchema schema = c.schema();
    schema.set("sensors.lidar.driver", "livox", true);
    schema.set("sensors.camera.driver", "aravis", true);
    schema.set("sensors.camera.serial_number", "X", true);
    for (const auto& k : schema.keys()) {
      // "A .. B", "V or A .. B" (one value besides the range: its ends are the extremes), or "> A and <= B"
      // (A itself excluded: only B is an extreme to set).
      const auto besides = k.allowed.find(" or ");
      const std::string allowed = besides == std::string::npos ? k.allowed : k.allowed.substr(besides + 4);
      const auto dots = allowed.find(" .. ");
      const auto upto = allowed.find(" and <= ");
      if ((k.type != "integer" && k.type != "number") ||
          (dots == std::string::npos && upto == std::string::npos)) {
        continue;
      }
      // Ports at the extremes would collide with each other, as would the preview's fixed range; the rules
      // between keys are tested above.
      if (k.key.find("_port") != std::string::npos || k.key.find("timeout") != std::string::npos ||
          k.key.find("reconnect") != std::string::npos || k.key.find("heartbeat") != std::string::npos ||
          k.key.find("_px") != std::string::npos || k.key.find("frame_rate") != std::string::npos ||
          k.key.find("packet_size") != std::string::npos || k.key.rfind("lio.", 0) == 0 ||
          k.key == "preview.min_temperature_c" || k.key == "preview.max_temperature_c") {
        continue;  // (the estimator's rules across keys: tests/unit/daemon/lio/LioConfigKeysTest.cpp)
      }
      if (dots != std::string::npos) {
        schema.set(k.key, low ? allowed.substr(0, dots) : allowed.substr(dots + 4), true);
      } else if (!low) {
        schema.set(k.key, allowed.substr(upto + 8), true);
      }
    }
    EXPECT_NO_THROW(c.validate("extremes")) << (low ? "low" : "high");
    EXPECT_NO_THROW(drivers::validate(c.lidar.livox));
    EXPECT_NO_THROW(drivers::camera::validate(c.camera.aravis));
  }
}

TEST(DaemonConfig, SimConfigIsValidAndMatchesTheSimulatorDefaults) {
  DaemonConfig c;
  const std::string path = thermolio::test::source_path("deploy/config/sim.yaml");
  ASSERT_NO_THROW(c.schema().load_file(path));
  ASSERT_NO_THROW(c.validate(path));
  EXPECT_EQ(c.device_id, "sim-rig");
  EXPECT_TRUE(c.raw_publish);
  EXPECT_TRUE(c.start_on_launch);
  EXPECT_EQ(c.lidar.driver, "livox");
  EXPECT_EQ(c.camera.driver, "aravis");
  // What thermolio-sim --live serves on loopback, by the simulator's own defaults: the Livox emulator's
  // broadcasts to port 55000 and command socket at 127.0.0.1:65000, the GigE camera's serial and interface.
  const sim::LivoxEmulatorConfig emulator;
  EXPECT_EQ(c.lidar.livox.broadcast_port, emulator.broadcast_port);
  EXPECT_EQ(c.lidar.livox.device_command_port, emulator.command_port);
  EXPECT_EQ(c.lidar.livox.device_addresses, std::vector<std::string>{emulator.bind_address});
  EXPECT_EQ(c.lidar.livox.host_address, emulator.bind_address);
  EXPECT_EQ(c.lidar.livox.listen_address, emulator.bind_address);
  const sim::gige::GigECameraServerConfig camera;
  EXPECT_EQ(c.camera.aravis.selector.ip_address, camera.interface);
  EXPECT_EQ(c.camera.aravis.selector.serial_number, camera.serial_number);
  EXPECT_EQ(c.camera.aravis.pixel_format, camera.pixel_format);
  EXPECT_EQ(c.camera.aravis.frame_rate_hz, camera.frame_rate_hz);
  EXPECT_EQ(c.camera.aravis.packet_size_bytes, 8000);
}

}  // namespace
}  // namespace thermolio::daemon
