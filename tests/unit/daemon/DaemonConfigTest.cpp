// DaemonConfig: the schema of the daemon's keys against the struct's own defaults, the default YAML that
// --print-default-config writes, device id rules, and the participant configuration derived from it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <map>
#include <string>
#include <vector>

#include "daemon/DaemonConfig.hpp"
#include "sim/gige/GigECameraServer.hpp"
#include "sim/livox/LivoxEmulatorConfig.hpp"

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
                           const ClockSyncSettings& c) {
  m[prefix + ".clock_sync.window_s"] = yaml_number(c.window_s);
  m[prefix + ".clock_sync.min_samples"] = std::to_string(c.min_samples);
  m[prefix + ".clock_sync.outlier_delay_s"] = yaml_number(c.outlier_delay_s);
  m[prefix + ".clock_sync.max_drift_ppm"] = yaml_number(c.max_drift_ppm);
  m[prefix + ".clock_sync.fixed_offset_s"] = yaml_number(c.fixed_offset_s);
}

// The struct's fields by key, written independently of the schema.
std::map<std::string, std::string> fields_as_text(const DaemonConfig& c) {
  const auto q = quoted;
  std::map<std::string, std::string> m{{"device_id", q(c.device_id)},
          {"site", q(c.site)},
          {"dds.domain_id", std::to_string(c.dds_domain_id)},
          {"dds.profile", q(c.dds_profile)},
          {"health.period_s", yaml_number(c.health_period_s)},
          {"output.directory", q(c.output_directory)},
          {"log.level", q(c.log_level)},
          {"sensors.lidar.driver", q(c.lidar.driver)},
          {"sensors.lidar.broadcast_codes", list_text(c.lidar.broadcast_codes)},
          {"sensors.lidar.device_addresses", list_text(c.lidar.device_addresses)},
          {"sensors.lidar.host_address", q(c.lidar.host_address)},
          {"sensors.lidar.listen_address", q(c.lidar.listen_address)},
          {"sensors.lidar.broadcast_port", std::to_string(c.lidar.broadcast_port)},
          {"sensors.lidar.data_port", std::to_string(c.lidar.data_port)},
          {"sensors.lidar.cmd_port", std::to_string(c.lidar.cmd_port)},
          {"sensors.lidar.imu_port", std::to_string(c.lidar.imu_port)},
          {"sensors.lidar.device_command_port", std::to_string(c.lidar.device_command_port)},
          {"sensors.lidar.heartbeat_period_s", yaml_number(c.lidar.heartbeat_period_s)},
          {"sensors.lidar.ack_timeout_s", yaml_number(c.lidar.ack_timeout_s)},
          {"sensors.lidar.command_retries", std::to_string(c.lidar.command_retries)},
          {"sensors.lidar.reconnect_after_s", yaml_number(c.lidar.reconnect_after_s)},
          {"sensors.lidar.stall_timeout_s", yaml_number(c.lidar.stall_timeout_s)},
          {"sensors.lidar.expected_data_type", std::to_string(c.lidar.expected_data_type)},
          {"sensors.lidar.imu_enabled", bool_text(c.lidar.imu_enabled)},
          {"sensors.lidar.receive_buffer_bytes", std::to_string(c.lidar.receive_buffer_bytes)},
          {"sensors.camera.driver", q(c.camera.driver)},
          {"sensors.camera.serial_number", q(c.camera.serial_number)},
          {"sensors.camera.ip_address", q(c.camera.ip_address)},
          {"sensors.camera.device_id", q(c.camera.device_id)},
          {"sensors.camera.pixel_format", q(c.camera.pixel_format)},
          {"sensors.camera.frame_rate_hz", yaml_number(c.camera.frame_rate_hz)},
          {"sensors.camera.width_px", std::to_string(c.camera.width_px)},
          {"sensors.camera.height_px", std::to_string(c.camera.height_px)},
          {"sensors.camera.buffer_count", std::to_string(c.camera.buffer_count)},
          {"sensors.camera.packet_size_bytes", std::to_string(c.camera.packet_size_bytes)},
          {"sensors.camera.packet_delay_ns", std::to_string(c.camera.packet_delay_ns)},
          {"sensors.camera.stall_timeout_s", yaml_number(c.camera.stall_timeout_s)},
          {"sensors.camera.lost_timeout_s", yaml_number(c.camera.lost_timeout_s)},
          {"sensors.camera.reconnect_period_s", yaml_number(c.camera.reconnect_period_s)},
          {"pipeline.start_on_launch", bool_text(c.start_on_launch)},
          {"raw.publish", bool_text(c.raw_publish)},
          {"replay.file", q(c.replay_file)},
          {"replay.device_id", q(c.replay_device_id)},
          {"replay.rate", yaml_number(c.replay_rate)},
          {"replay.exit_when_done", bool_text(c.replay_exit_when_done)},
          {"rig.file", q(c.rig_file)},
          {"lio.enabled", bool_text(c.lio.enabled)},
          {"lio.preset", q(c.lio.preset)},
          {"lio.pose_rate_hz", yaml_number(c.lio.pose_rate_hz)},
          {"lio.publish_cloud", bool_text(c.lio.publish_cloud)},
          {"lio.queue_capacity", std::to_string(c.lio.queue_capacity)},
          {"lio.reset_after_gap_s", yaml_number(c.lio.reset_after_gap_s)},
          {"lio.trajectory_file", q(c.lio.trajectory_file)},
          {"lio.stats_file", q(c.lio.stats_file)},
          {"fusion.enabled", bool_text(c.fusion.enabled)},
          {"fusion.frame_queue_capacity", std::to_string(c.fusion.frame_queue_capacity)},
          {"fusion.scan_queue_capacity", std::to_string(c.fusion.scan_queue_capacity)},
          {"fusion.camera_timeout_s", yaml_number(c.fusion.camera_timeout_s)},
          {"fusion.map_file", q(c.fusion.map_file)},
          {"map.tile_rate_hz", yaml_number(c.fusion.tile_rate_hz)},
          {"map.tile_budget_kbit_s", yaml_number(c.fusion.tile_budget_kbit_s)},
          {"map.tile_statistics", bool_text(c.fusion.tile_statistics)}};
  add_clock_sync_fields(m, "sensors.lidar", c.lidar.clock_sync);
  add_clock_sync_fields(m, "sensors.camera", c.camera.clock_sync);
  return m;
}

void expect_equal(const ClockSyncSettings& a, const ClockSyncSettings& b) {
  EXPECT_EQ(a.window_s, b.window_s);
  EXPECT_EQ(a.min_samples, b.min_samples);
  EXPECT_EQ(a.outlier_delay_s, b.outlier_delay_s);
  EXPECT_EQ(a.max_drift_ppm, b.max_drift_ppm);
  EXPECT_EQ(a.fixed_offset_s, b.fixed_offset_s);
}

void expect_equal(const DaemonConfig& a, const DaemonConfig& b) {
  EXPECT_EQ(a.device_id, b.device_id);
  EXPECT_EQ(a.site, b.site);
  EXPECT_EQ(a.dds_domain_id, b.dds_domain_id);
  EXPECT_EQ(a.dds_profile, b.dds_profile);
  EXPECT_EQ(a.health_period_s, b.health_period_s);
  EXPECT_EQ(a.output_directory, b.output_directory);
  EXPECT_EQ(a.log_level, b.log_level);
  EXPECT_EQ(a.lidar.driver, b.lidar.driver);
  EXPECT_EQ(a.lidar.broadcast_codes, b.lidar.broadcast_codes);
  EXPECT_EQ(a.lidar.device_addresses, b.lidar.device_addresses);
  EXPECT_EQ(a.lidar.host_address, b.lidar.host_address);
  EXPECT_EQ(a.lidar.listen_address, b.lidar.listen_address);
  EXPECT_EQ(a.lidar.broadcast_port, b.lidar.broadcast_port);
  EXPECT_EQ(a.lidar.data_port, b.lidar.data_port);
  EXPECT_EQ(a.lidar.cmd_port, b.lidar.cmd_port);
  EXPECT_EQ(a.lidar.imu_port, b.lidar.imu_port);
  EXPECT_EQ(a.lidar.device_command_port, b.lidar.device_command_port);
  EXPECT_EQ(a.lidar.heartbeat_period_s, b.lidar.heartbeat_period_s);
  EXPECT_EQ(a.lidar.ack_timeout_s, b.lidar.ack_timeout_s);
  EXPECT_EQ(a.lidar.command_retries, b.lidar.command_retries);
  EXPECT_EQ(a.lidar.reconnect_after_s, b.lidar.reconnect_after_s);
  EXPECT_EQ(a.lidar.stall_timeout_s, b.lidar.stall_timeout_s);
  EXPECT_EQ(a.lidar.expected_data_type, b.lidar.expected_data_type);
  EXPECT_EQ(a.lidar.imu_enabled, b.lidar.imu_enabled);
  EXPECT_EQ(a.lidar.receive_buffer_bytes, b.lidar.receive_buffer_bytes);
  expect_equal(a.lidar.clock_sync, b.lidar.clock_sync);
  EXPECT_EQ(a.camera.driver, b.camera.driver);
  EXPECT_EQ(a.camera.serial_number, b.camera.serial_number);
  EXPECT_EQ(a.camera.ip_address, b.camera.ip_address);
  EXPECT_EQ(a.camera.device_id, b.camera.device_id);
  EXPECT_EQ(a.camera.pixel_format, b.camera.pixel_format);
  EXPECT_EQ(a.camera.frame_rate_hz, b.camera.frame_rate_hz);
  EXPECT_EQ(a.camera.width_px, b.camera.width_px);
  EXPECT_EQ(a.camera.height_px, b.camera.height_px);
  EXPECT_EQ(a.camera.buffer_count, b.camera.buffer_count);
  EXPECT_EQ(a.camera.packet_size_bytes, b.camera.packet_size_bytes);
  EXPECT_EQ(a.camera.packet_delay_ns, b.camera.packet_delay_ns);
  EXPECT_EQ(a.camera.stall_timeout_s, b.camera.stall_timeout_s);
  EXPECT_EQ(a.camera.lost_timeout_s, b.camera.lost_timeout_s);
  EXPECT_EQ(a.camera.reconnect_period_s, b.camera.reconnect_period_s);
  expect_equal(a.camera.clock_sync, b.camera.clock_sync);
  EXPECT_EQ(a.start_on_launch, b.start_on_launch);
  EXPECT_EQ(a.raw_publish, b.raw_publish);
  EXPECT_EQ(a.replay_file, b.replay_file);
  EXPECT_EQ(a.replay_device_id, b.replay_device_id);
  EXPECT_EQ(a.replay_rate, b.replay_rate);
  EXPECT_EQ(a.replay_exit_when_done, b.replay_exit_when_done);
  EXPECT_EQ(a.rig_file, b.rig_file);
  EXPECT_EQ(a.lio.enabled, b.lio.enabled);
  EXPECT_EQ(a.lio.preset, b.lio.preset);
  EXPECT_EQ(a.lio.pose_rate_hz, b.lio.pose_rate_hz);
  EXPECT_EQ(a.lio.publish_cloud, b.lio.publish_cloud);
  EXPECT_EQ(a.lio.queue_capacity, b.lio.queue_capacity);
  EXPECT_EQ(a.lio.reset_after_gap_s, b.lio.reset_after_gap_s);
  EXPECT_EQ(a.lio.trajectory_file, b.lio.trajectory_file);
  EXPECT_EQ(a.lio.stats_file, b.lio.stats_file);
}

// The estimator's own keys (every LioConfig field, tests/unit/lio_stage/LioConfigKeysTest.cpp covers them).
// The estimator's lio.* keys and the FusionConfig fusion.* keys: tests/unit/lio_stage/LioConfigKeysTest.cpp and
// tests/unit/daemon_fusion/FusionConfigKeysTest.cpp check them field by field.
bool is_estimator_key(const std::string& key) {
  return (key.rfind("lio.", 0) == 0 || key.rfind("fusion.", 0) == 0) && fields_as_text(DaemonConfig{}).count(key) == 0;
}

ClockSyncSettings non_default_clock_sync(double scale) {
  ClockSyncSettings c;
  c.window_s = 12.5 * scale;
  c.min_samples = static_cast<int64_t>(7 * scale);
  c.outlier_delay_s = 0.003 * scale;
  c.max_drift_ppm = 120.0 * scale;
  c.fixed_offset_s = -0.0015 * scale;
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
  c.lidar.broadcast_codes = {"3GGDJ6K00100101", "1PQDH7600100321"};
  c.lidar.device_addresses = {"192.168.1.105"};
  c.lidar.host_address = "192.168.1.20";
  c.lidar.listen_address = "192.168.1.20";
  c.lidar.broadcast_port = 55001;
  c.lidar.data_port = 56001;
  c.lidar.cmd_port = 56002;
  c.lidar.imu_port = 56003;
  c.lidar.device_command_port = 65001;
  c.lidar.heartbeat_period_s = 0.75;
  c.lidar.ack_timeout_s = 0.25;
  c.lidar.command_retries = 5;
  c.lidar.reconnect_after_s = 4.5;
  c.lidar.stall_timeout_s = 0.8;
  c.lidar.expected_data_type = 2;
  c.lidar.imu_enabled = false;
  c.lidar.receive_buffer_bytes = 8 << 20;
  c.lidar.clock_sync = non_default_clock_sync(1.0);
  c.camera.driver = "aravis";
  c.camera.serial_number = "MV0012345";
  c.camera.ip_address = "192.168.1.64";
  c.camera.device_id = "Hikrobot-MV-CI003-GL-N6-MV0012345";
  c.camera.pixel_format = "Mono14";
  c.camera.frame_rate_hz = 25.0;
  c.camera.width_px = 320;
  c.camera.height_px = 256;
  c.camera.buffer_count = 32;
  c.camera.packet_size_bytes = 8000;
  c.camera.packet_delay_ns = 2500;
  c.camera.stall_timeout_s = 0.75;
  c.camera.lost_timeout_s = 5.0;
  c.camera.reconnect_period_s = 2.0;
  c.camera.clock_sync = non_default_clock_sync(2.0);
  c.start_on_launch = true;
  c.raw_publish = true;
  c.replay_file = "/data/inspection.mcap";
  c.replay_device_id = "rig-7";
  c.replay_rate = 0.5;
  c.replay_exit_when_done = true;
  c.rig_file = "/etc/thermolio/rig.yaml";
  c.lio.enabled = false;
  c.lio.preset = "mid70";
  c.lio.pose_rate_hz = 100.0;
  c.lio.publish_cloud = false;
  c.lio.queue_capacity = 5000;
  c.lio.reset_after_gap_s = 2.0;
  c.lio.trajectory_file = "/tmp/est.tum";
  c.lio.stats_file = "/tmp/stats.csv";
  c.fusion.enabled = false;
  c.fusion.frame_queue_capacity = 60;
  c.fusion.scan_queue_capacity = 12;
  c.fusion.camera_timeout_s = 1.5;
  c.fusion.map_file = "/tmp/map.las";
  c.fusion.tile_rate_hz = 0.5;
  c.fusion.tile_budget_kbit_s = 800.0;
  c.fusion.tile_statistics = true;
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
  DaemonConfig c;
  std::vector<config::ConfigSchema::KeyInfo> keys;
  for (const auto& k : c.schema().keys()) {
    if (!is_estimator_key(k.key)) keys.push_back(k);
  }
  const auto expected = fields_as_text(DaemonConfig{});
  ASSERT_EQ(keys.size(), expected.size());
  for (const auto& k : keys) {
    ASSERT_TRUE(expected.count(k.key)) << "schema key without a field: " << k.key;
    EXPECT_EQ(k.value, expected.at(k.key)) << k.key;
    EXPECT_FALSE(k.help.empty()) << k.key;
  }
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

TEST(DaemonConfig, BadLidarPortsAreRefusedNamingTheKey) {
  std::string message;
  EXPECT_EQ(refused_key("sensors: {lidar: {broadcast_port: 65536}}", &message), "sensors.lidar.broadcast_port");
  EXPECT_THAT(message, HasSubstr("allowed 0 .. 65535"));
  EXPECT_EQ(refused_key("sensors: {lidar: {data_port: -1}}"), "sensors.lidar.data_port");
  EXPECT_EQ(refused_key("sensors: {lidar: {cmd_port: http}}"), "sensors.lidar.cmd_port");
  EXPECT_EQ(refused_key("sensors: {lidar: {device_command_port: 1e9}}"), "sensors.lidar.device_command_port");
  // Two of the host's sockets on one port cannot both be bound.
  EXPECT_EQ(refused_key("sensors: {lidar: {data_port: 56000, imu_port: 56000}}", &message), "sensors.lidar.imu_port");
  EXPECT_THAT(message, HasSubstr("sensors.lidar.data_port"));
  EXPECT_EQ(refused_key("sensors: {lidar: {data_port: 55000}}"), "sensors.lidar.data_port");  // broadcast's
  EXPECT_EQ(refused_key("sensors: {lidar: {data_port: 0, cmd_port: 0, imu_port: 0}}"), "");  // ephemeral
}

TEST(DaemonConfig, BadAddressesAreRefusedNamingTheKey) {
  std::string message;
  EXPECT_EQ(refused_key("sensors: {lidar: {host_address: 192.168.1}}", &message), "sensors.lidar.host_address");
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
  EXPECT_EQ(refused_key("sensors: {lidar: {broadcast_codes: [1PQDH76001003210]}}"), "sensors.lidar.broadcast_codes");
  EXPECT_EQ(refused_key("sensors: {lidar: {broadcast_codes: [\"\"]}}"), "sensors.lidar.broadcast_codes");
  EXPECT_EQ(refused_key("sensors: {lidar: {broadcast_codes: [\"1PQ DH\"]}}"), "sensors.lidar.broadcast_codes");
  EXPECT_EQ(refused_key("sensors: {lidar: {broadcast_codes: 1PQDH7600100321}}"), "sensors.lidar.broadcast_codes");
}

TEST(DaemonConfig, BadCameraSettingsAreRefusedNamingTheKey) {
  std::string message;
  EXPECT_EQ(refused_key("sensors: {camera: {pixel_format: RGB8}}", &message), "sensors.camera.pixel_format");
  EXPECT_THAT(message, HasSubstr("one of: Mono16, Mono14"));
  EXPECT_EQ(refused_key("sensors: {camera: {pixel_format: mono16}}"), "sensors.camera.pixel_format");
  EXPECT_EQ(refused_key("sensors: {camera: {frame_rate_hz: 0}}"), "sensors.camera.frame_rate_hz");
  EXPECT_EQ(refused_key("sensors: {camera: {buffer_count: 1}}"), "sensors.camera.buffer_count");
  EXPECT_EQ(refused_key("sensors: {camera: {packet_size_bytes: 100}}", &message), "sensors.camera.packet_size_bytes");
  EXPECT_THAT(message, HasSubstr("576"));
  EXPECT_EQ(refused_key("sensors: {camera: {packet_size_bytes: 576}}"), "");
  EXPECT_EQ(refused_key("sensors: {camera: {packet_delay_ns: -5}}"), "sensors.camera.packet_delay_ns");
  EXPECT_EQ(refused_key("sensors: {camera: {serial_number: \"TL SIM\"}}"), "sensors.camera.serial_number");
  EXPECT_EQ(refused_key("sensors: {camera: {serial_number: ABCDEFGHIJKLMNOP}}"), "sensors.camera.serial_number");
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
  EXPECT_EQ(refused_key("sensors: {camera: {driver: aravis, device_id: Thermo-LIO-SimLWIR-640-TLSIM0001}}"), "");
}

TEST(DaemonConfig, LidarTimingRulesAndClockSyncRanges) {
  EXPECT_EQ(refused_key("sensors: {lidar: {heartbeat_period_s: 2.0, reconnect_after_s: 2.0}}"),
            "sensors.lidar.reconnect_after_s");
  EXPECT_EQ(refused_key("sensors: {lidar: {stall_timeout_s: 5.0}}"), "sensors.lidar.stall_timeout_s");
  EXPECT_EQ(refused_key("sensors: {lidar: {heartbeat_period_s: 0}}"), "sensors.lidar.heartbeat_period_s");
  EXPECT_EQ(refused_key("sensors: {lidar: {expected_data_type: 6}}"), "sensors.lidar.expected_data_type");
  EXPECT_EQ(refused_key("sensors: {lidar: {clock_sync: {window_s: 0.1}}}"), "sensors.lidar.clock_sync.window_s");
  EXPECT_EQ(refused_key("sensors: {lidar: {clock_sync: {outlier_delay_s: 0.5}}}"),
            "sensors.lidar.clock_sync.outlier_delay_s");
  EXPECT_EQ(refused_key("sensors: {camera: {clock_sync: {fixed_offset_s: 2}}}"),
            "sensors.camera.clock_sync.fixed_offset_s");
  EXPECT_EQ(refused_key("sensors: {camera: {clock_sync: {min_samples: 0}}}"), "sensors.camera.clock_sync.min_samples");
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
      const auto dots = k.allowed.find(" .. ");
      if ((k.type != "integer" && k.type != "number") || dots == std::string::npos) continue;
      // Ports at the extremes would collide with each other; the rules between keys are tested above.
      if (k.key.find("_port") != std::string::npos || k.key.find("timeout") != std::string::npos ||
          k.key.find("reconnect") != std::string::npos || k.key.find("heartbeat") != std::string::npos ||
          k.key.find("_px") != std::string::npos || k.key.find("frame_rate") != std::string::npos ||
          k.key.find("packet_size") != std::string::npos || k.key.rfind("lio.", 0) == 0) {
        continue;  // (the estimator's rules across keys: tests/unit/lio_stage/LioConfigKeysTest.cpp)
      }
      schema.set(k.key, low ? k.allowed.substr(0, dots) : k.allowed.substr(dots + 4), true);
    }
    EXPECT_NO_THROW(c.validate("extremes")) << (low ? "low" : "high");
    EXPECT_NO_THROW(drivers::validate(c.livox_driver_config()));
    EXPECT_NO_THROW(drivers::camera::validate(c.aravis_camera_config()));
  }
}

TEST(DaemonConfig, DefaultsAreTheDriversDefaults) {
  // Independent truth: the drivers' own Config structs.
  const DaemonConfig c;
  const drivers::LivoxDriverConfig livox = c.livox_driver_config();
  const drivers::LivoxDriverConfig livox_default;
  EXPECT_TRUE(livox.devices.empty());
  EXPECT_EQ(livox.host_address, livox_default.host_address);
  EXPECT_EQ(livox.listen_address, livox_default.listen_address);
  EXPECT_EQ(livox.broadcast_port, livox_default.broadcast_port);
  EXPECT_EQ(livox.data_port, livox_default.data_port);
  EXPECT_EQ(livox.cmd_port, livox_default.cmd_port);
  EXPECT_EQ(livox.imu_port, livox_default.imu_port);
  EXPECT_EQ(livox.device_command_port, livox_default.device_command_port);
  EXPECT_EQ(livox.heartbeat_period_s, livox_default.heartbeat_period_s);
  EXPECT_EQ(livox.ack_timeout_s, livox_default.ack_timeout_s);
  EXPECT_EQ(livox.command_retries, livox_default.command_retries);
  EXPECT_EQ(livox.reconnect_after_s, livox_default.reconnect_after_s);
  EXPECT_EQ(livox.stall_timeout_s, livox_default.stall_timeout_s);
  EXPECT_EQ(livox.expected_data_type, livox_default.expected_data_type);
  EXPECT_EQ(livox.enable_imu, livox_default.enable_imu);
  EXPECT_EQ(livox.receive_buffer_bytes, livox_default.receive_buffer_bytes);
  const timesync::ClockSyncConfig sync_default;
  for (const timesync::ClockSyncConfig& sync : {livox.clock_sync, c.aravis_camera_config().clock_sync}) {
    EXPECT_EQ(sync.window_s, sync_default.window_s);
    EXPECT_EQ(sync.bucket_s, sync_default.bucket_s);
    EXPECT_EQ(sync.min_samples, sync_default.min_samples);
    EXPECT_EQ(sync.outlier_delay_s, sync_default.outlier_delay_s);
    EXPECT_EQ(sync.max_drift_ppm, sync_default.max_drift_ppm);
    EXPECT_EQ(sync.jump_threshold_s, sync_default.jump_threshold_s);
    EXPECT_EQ(sync.fixed_offset_s, sync_default.fixed_offset_s);
  }
  const drivers::camera::AravisCameraConfig camera = c.aravis_camera_config();
  const drivers::camera::AravisCameraConfig camera_default;
  EXPECT_EQ(camera.name, camera_default.name);
  EXPECT_EQ(camera.pixel_format, camera_default.pixel_format);
  EXPECT_EQ(camera.frame_rate_hz, camera_default.frame_rate_hz);
  EXPECT_EQ(camera.width_px, camera_default.width_px);
  EXPECT_EQ(camera.height_px, camera_default.height_px);
  EXPECT_EQ(camera.buffer_count, camera_default.buffer_count);
  EXPECT_EQ(camera.packet_size_bytes, camera_default.packet_size_bytes);
  EXPECT_EQ(camera.packet_delay_ns, camera_default.packet_delay_ns);
  EXPECT_EQ(camera.stall_timeout_s, camera_default.stall_timeout_s);
  EXPECT_EQ(camera.lost_timeout_s, camera_default.lost_timeout_s);
  EXPECT_EQ(camera.reconnect_period_s, camera_default.reconnect_period_s);
}

TEST(DaemonConfig, DriverConfigsCarryEverySetting) {
  const DaemonConfig c = non_default();
  const drivers::LivoxDriverConfig livox = c.livox_driver_config();
  ASSERT_EQ(livox.devices.size(), 3u);  // each code and each address is a selector of its own
  EXPECT_EQ(livox.devices[0].broadcast_code, "3GGDJ6K00100101");
  EXPECT_EQ(livox.devices[0].ip, "");
  EXPECT_EQ(livox.devices[1].broadcast_code, "1PQDH7600100321");
  EXPECT_EQ(livox.devices[2].broadcast_code, "");
  EXPECT_EQ(livox.devices[2].ip, "192.168.1.105");
  EXPECT_EQ(livox.host_address, "192.168.1.20");
  EXPECT_EQ(livox.listen_address, "192.168.1.20");
  EXPECT_EQ(livox.broadcast_port, 55001);
  EXPECT_EQ(livox.data_port, 56001);
  EXPECT_EQ(livox.cmd_port, 56002);
  EXPECT_EQ(livox.imu_port, 56003);
  EXPECT_EQ(livox.device_command_port, 65001);
  EXPECT_EQ(livox.heartbeat_period_s, 0.75);
  EXPECT_EQ(livox.ack_timeout_s, 0.25);
  EXPECT_EQ(livox.command_retries, 5);
  EXPECT_EQ(livox.reconnect_after_s, 4.5);
  EXPECT_EQ(livox.stall_timeout_s, 0.8);
  ASSERT_TRUE(livox.expected_data_type.has_value());
  EXPECT_EQ(*livox.expected_data_type, 2);
  EXPECT_FALSE(livox.enable_imu);
  EXPECT_EQ(livox.receive_buffer_bytes, 8 << 20);
  EXPECT_EQ(livox.clock_sync.window_s, 12.5);
  EXPECT_EQ(livox.clock_sync.min_samples, 7);
  EXPECT_EQ(livox.clock_sync.outlier_delay_s, 0.003);
  EXPECT_EQ(livox.clock_sync.max_drift_ppm, 120.0);
  EXPECT_EQ(livox.clock_sync.fixed_offset_s, -0.0015);
  EXPECT_NO_THROW(drivers::validate(livox));

  const drivers::camera::AravisCameraConfig camera = c.aravis_camera_config();
  EXPECT_EQ(camera.selector.serial_number, "MV0012345");
  EXPECT_EQ(camera.selector.ip_address, "192.168.1.64");
  EXPECT_EQ(camera.selector.device_id, "Hikrobot-MV-CI003-GL-N6-MV0012345");
  EXPECT_EQ(camera.pixel_format, "Mono14");
  EXPECT_EQ(camera.frame_rate_hz, 25.0);
  EXPECT_EQ(camera.width_px, 320u);
  EXPECT_EQ(camera.height_px, 256u);
  EXPECT_EQ(camera.buffer_count, 32);
  EXPECT_EQ(camera.packet_size_bytes, 8000u);
  EXPECT_EQ(camera.packet_delay_ns, 2500);
  EXPECT_EQ(camera.stall_timeout_s, 0.75);
  EXPECT_EQ(camera.lost_timeout_s, 5.0);
  EXPECT_EQ(camera.reconnect_period_s, 2.0);
  EXPECT_EQ(camera.clock_sync.window_s, 25.0);
  EXPECT_EQ(camera.clock_sync.min_samples, 14);
  EXPECT_EQ(camera.clock_sync.fixed_offset_s, -0.003);
  EXPECT_NO_THROW(drivers::camera::validate(camera));

  // The expected data type's "any" is the driver's nullopt.
  DaemonConfig any;
  EXPECT_FALSE(any.livox_driver_config().expected_data_type.has_value());
}

TEST(DaemonConfig, SimConfigIsValidAndMatchesTheSimulatorDefaults) {
  DaemonConfig c;
  const std::string path = THERMOLIO_SOURCE_DIR "/deploy/config/sim.yaml";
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
  EXPECT_EQ(c.lidar.broadcast_port, emulator.broadcast_port);
  EXPECT_EQ(c.lidar.device_command_port, emulator.command_port);
  EXPECT_EQ(c.lidar.device_addresses, std::vector<std::string>{emulator.bind_address});
  EXPECT_EQ(c.lidar.host_address, emulator.bind_address);
  EXPECT_EQ(c.lidar.listen_address, emulator.bind_address);
  const sim::gige::GigECameraServerConfig camera;
  EXPECT_EQ(c.camera.ip_address, camera.interface);
  EXPECT_EQ(c.camera.serial_number, camera.serial_number);
  EXPECT_EQ(c.camera.pixel_format, camera.pixel_format);
  EXPECT_EQ(c.camera.frame_rate_hz, camera.frame_rate_hz);
  EXPECT_EQ(c.camera.packet_size_bytes, 8000);
}

}  // namespace
}  // namespace thermolio::daemon
