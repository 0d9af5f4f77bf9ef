// DaemonConfig: the schema of the daemon's keys against the struct's own defaults, the default YAML that
// --print-default-config writes, device id rules, and the participant configuration derived from it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <map>
#include <string>

#include "daemon/DaemonConfig.hpp"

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

// The struct's fields by key, written independently of the schema.
std::map<std::string, std::string> fields_as_text(const DaemonConfig& c) {
  const auto q = [](const std::string& s) { return "\"" + s + "\""; };
  return {{"device_id", q(c.device_id)},
          {"site", q(c.site)},
          {"dds.domain_id", std::to_string(c.dds_domain_id)},
          {"dds.profile", q(c.dds_profile)},
          {"health.period_s", yaml_number(c.health_period_s)},
          {"output.directory", q(c.output_directory)},
          {"log.level", q(c.log_level)},
          {"sensors.lidar.driver", q(c.lidar_driver)},
          {"sensors.camera.driver", q(c.camera_driver)},
          {"pipeline.start_on_launch", c.start_on_launch ? "true" : "false"},
          {"raw.publish", c.raw_publish ? "true" : "false"},
          {"replay.file", q(c.replay_file)},
          {"replay.device_id", q(c.replay_device_id)},
          {"replay.rate", yaml_number(c.replay_rate)},
          {"replay.exit_when_done", c.replay_exit_when_done ? "true" : "false"}};
}

void expect_equal(const DaemonConfig& a, const DaemonConfig& b) {
  EXPECT_EQ(a.device_id, b.device_id);
  EXPECT_EQ(a.site, b.site);
  EXPECT_EQ(a.dds_domain_id, b.dds_domain_id);
  EXPECT_EQ(a.dds_profile, b.dds_profile);
  EXPECT_EQ(a.health_period_s, b.health_period_s);
  EXPECT_EQ(a.output_directory, b.output_directory);
  EXPECT_EQ(a.log_level, b.log_level);
  EXPECT_EQ(a.lidar_driver, b.lidar_driver);
  EXPECT_EQ(a.camera_driver, b.camera_driver);
  EXPECT_EQ(a.start_on_launch, b.start_on_launch);
  EXPECT_EQ(a.raw_publish, b.raw_publish);
  EXPECT_EQ(a.replay_file, b.replay_file);
  EXPECT_EQ(a.replay_device_id, b.replay_device_id);
  EXPECT_EQ(a.replay_rate, b.replay_rate);
  EXPECT_EQ(a.replay_exit_when_done, b.replay_exit_when_done);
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
  c.start_on_launch = true;
  c.raw_publish = true;
  c.replay_file = "/data/inspection.mcap";
  c.replay_device_id = "rig-7";
  c.replay_rate = 0.5;
  c.replay_exit_when_done = true;
  return c;  // the drivers allow only "none" so far
}

TEST(DaemonConfig, SchemaCoversEveryFieldAndShowsTheStructDefaults) {
  DaemonConfig c;
  const auto keys = c.schema().keys();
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

}  // namespace
}  // namespace thermolio::daemon
