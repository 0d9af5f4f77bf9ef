// What ConfigSchema writes: the commented YAML of --print-default-config (which must load back into the
// same configuration), the canonical text that is hashed, and the key table.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "TestSchema.hpp"
#include "common/config/ConfigSchema.hpp"

namespace thermolio::config {
namespace {

using ::testing::HasSubstr;
using testing::WidgetConfig;

using testing::kDefaults;

// A configuration differing from the defaults in every field.
WidgetConfig all_changed() {
  WidgetConfig c;
  c.name = "other";
  c.count = 9;
  c.offset = -4;
  c.gain = 1.5;
  c.enabled = true;
  c.tags = {"one", "two"};
  c.level = "error";
  c.code = "zz";
  c.limits.inner.depth_m = 55;
  c.limits.speed_m_s = 7.25;
  return c;
}

// Writes `source` with to_yaml() and loads it into a second, independent schema whose fields start at
// `start`; returns the loaded configuration.
WidgetConfig round_trip(WidgetConfig source, WidgetConfig start = kDefaults) {
  const std::string yaml = source.schema().to_yaml();
  WidgetConfig loaded = start;
  ConfigSchema schema = loaded.schema();
  schema.load_yaml(yaml, "to_yaml output");
  return loaded;
}

TEST(ConfigOutput, ToYamlOfDefaultsLoadsBackIntoDefaults) {
  // Start from a configuration that differs everywhere, so every key must be present in the text.
  EXPECT_EQ(round_trip(kDefaults, all_changed()), kDefaults);
}

TEST(ConfigOutput, ToYamlOfChangedValuesLoadsBackIntoAnEqualConfig) {
  const WidgetConfig changed = all_changed();
  const WidgetConfig loaded = round_trip(changed);
  EXPECT_EQ(loaded, changed);
  WidgetConfig a = changed, b = loaded;
  EXPECT_EQ(a.schema().canonical(), b.schema().canonical());
}

TEST(ConfigOutput, ToYamlRoundTripsAwkwardStrings) {
  WidgetConfig c;
  c.name = "say \"hi\" \\ then: # not a comment, [brackets] {braces} 'single' & * ! % @ `";
  c.tags = {"", " padded ", "comma, inside", "-", "null", "true", "123", "tab\there", "ünïcödé"};
  EXPECT_EQ(round_trip(c), c);
}

TEST(ConfigOutput, ToYamlRoundTripsStringsWithLineBreaks) {
  // set() and the file both accept strings with line breaks; the text written must keep them.
  WidgetConfig c;
  c.name = "first line\nsecond line";
  c.tags = {"a\nb", "trailing\n"};
  EXPECT_EQ(round_trip(c), c);
}

TEST(ConfigOutput, ToYamlRoundTripsNumbersExactly) {
  // Whatever value a number key holds, the text written must read back as that very double: the saved
  // configuration and its hash are supposed to identify what ran.
  WidgetConfig c;
  c.gain = 1.0 / 3.0;
  c.limits.speed_m_s = 0.1 + 0.2;  // 0.30000000000000004
  const WidgetConfig loaded = round_trip(c);
  EXPECT_EQ(loaded.gain, c.gain) << "gain written as: " << c.schema().to_yaml();
  EXPECT_EQ(loaded.limits.speed_m_s, c.limits.speed_m_s);
}

TEST(ConfigOutput, ToYamlRoundTripsRangeBoundsAndIntegers) {
  WidgetConfig c;
  c.gain = 0.05;
  c.limits.speed_m_s = 10.0;
  c.offset = -5;
  c.count = 0;
  EXPECT_EQ(round_trip(c, all_changed()), c);
}

TEST(ConfigOutput, ToYamlContainsHelpRangesAndRuntimeMarks) {
  WidgetConfig c;
  const std::string yaml = c.schema().to_yaml();
  EXPECT_THAT(yaml, HasSubstr("# Number of widgets [0 .. 10]\ncount: 3\n"));
  EXPECT_THAT(yaml, HasSubstr("# Amplifier gain [0.05 .. 2.5] (settable at run time)\ngain: 0.5\n"));
  EXPECT_THAT(yaml, HasSubstr("# Verbosity [one of: trace, info, error] (settable at run time)\n"));
  EXPECT_THAT(yaml, HasSubstr("# Short code [1..4 lower-case letters]\n"));
  EXPECT_THAT(yaml, HasSubstr("# Whether the widget runs [true or false]\n"));
  // Nested keys are written as nested mappings, with the help indented alongside.
  EXPECT_THAT(yaml, HasSubstr("limits:\n  inner:\n    # Depth limit in metres [1 .. 100]\n    depth_m: 2\n"));
  EXPECT_THAT(yaml, HasSubstr("  # Speed limit in metres per second [0.0 .. 10.0]\n  speed_m_s: 1.25\n"));
  // Every help text appears.
  for (const auto& key : c.schema().keys()) EXPECT_THAT(yaml, HasSubstr("# " + key.help)) << key.key;
}

TEST(ConfigOutput, ToYamlRoundTripsWhenAGroupsKeysAreNotAdjacent) {
  // Nothing in the API asks for a group's keys to be declared together.
  struct Split {
    int64_t a_x = 1, b_y = 2, a_z = 3;
    ConfigSchema schema() {
      ConfigSchema s;
      s.add<int64_t>("a.x", &a_x, {0, 100}, "first of group a");
      s.add<int64_t>("b.y", &b_y, {0, 100}, "only one of group b");
      s.add<int64_t>("a.z", &a_z, {0, 100}, "second of group a");
      return s;
    }
  };
  Split source{10, 20, 30};
  const std::string yaml = source.schema().to_yaml();
  Split loaded;
  ConfigSchema schema = loaded.schema();
  ASSERT_NO_THROW(schema.load_yaml(yaml, "to_yaml output")) << yaml;
  EXPECT_EQ(loaded.a_x, 10) << yaml;
  EXPECT_EQ(loaded.b_y, 20) << yaml;
  EXPECT_EQ(loaded.a_z, 30) << yaml;
}

TEST(ConfigOutput, CanonicalIsOneKeyValueLinePerKeyInSchemaOrder) {
  WidgetConfig c;
  EXPECT_EQ(c.schema().canonical(),
            "name: \"rig\"\n"
            "count: 3\n"
            "offset: 0\n"
            "gain: 0.5\n"
            "enabled: false\n"
            "tags: [\"alpha\"]\n"
            "level: \"info\"\n"
            "code: \"ab\"\n"
            "limits.inner.depth_m: 2\n"
            "limits.speed_m_s: 1.25\n");
}

TEST(ConfigOutput, CanonicalChangesWhenAnyValueChanges) {
  WidgetConfig base;
  const std::string reference = base.schema().canonical();
  const WidgetConfig changed = all_changed();
  // One field at a time.
  const auto differs = [&](auto mutate) {
    WidgetConfig c;
    mutate(c);
    return c.schema().canonical() != reference;
  };
  EXPECT_TRUE(differs([&](WidgetConfig& c) { c.name = changed.name; }));
  EXPECT_TRUE(differs([&](WidgetConfig& c) { c.count = changed.count; }));
  EXPECT_TRUE(differs([&](WidgetConfig& c) { c.offset = changed.offset; }));
  EXPECT_TRUE(differs([&](WidgetConfig& c) { c.gain = changed.gain; }));
  EXPECT_TRUE(differs([&](WidgetConfig& c) { c.enabled = changed.enabled; }));
  EXPECT_TRUE(differs([&](WidgetConfig& c) { c.tags = changed.tags; }));
  EXPECT_TRUE(differs([&](WidgetConfig& c) { c.tags = {}; }));
  EXPECT_TRUE(differs([&](WidgetConfig& c) { c.level = changed.level; }));
  EXPECT_TRUE(differs([&](WidgetConfig& c) { c.code = changed.code; }));
  EXPECT_TRUE(differs([&](WidgetConfig& c) { c.limits.inner.depth_m = changed.limits.inner.depth_m; }));
  EXPECT_TRUE(differs([&](WidgetConfig& c) { c.limits.speed_m_s = changed.limits.speed_m_s; }));
  // Changed through set() on a live schema, as `set-param` does.
  WidgetConfig live;
  ConfigSchema schema = live.schema();
  schema.set("gain", "0.75");
  EXPECT_NE(schema.canonical(), reference);
  schema.set("gain", "0.5");
  EXPECT_EQ(schema.canonical(), reference);
}

TEST(ConfigOutput, CanonicalDistinguishesNumbersThatDifferInTheLastDigit) {
  WidgetConfig a, b;
  a.gain = 1.0;
  b.gain = std::nextafter(1.0, 2.0);
  ASSERT_NE(a.gain, b.gain);
  EXPECT_NE(a.schema().canonical(), b.schema().canonical());
}

TEST(ConfigOutput, KeysDescribeTypeRangeAndCurrentValue) {
  WidgetConfig c;
  c.count = 6;
  const auto keys = c.schema().keys();
  ASSERT_EQ(keys.size(), 10u);
  EXPECT_EQ(keys[0].key, "name");
  EXPECT_EQ(keys[0].type, "string");
  EXPECT_EQ(keys[0].allowed, "");
  EXPECT_EQ(keys[1].key, "count");
  EXPECT_EQ(keys[1].type, "integer");
  EXPECT_EQ(keys[1].allowed, "0 .. 10");
  EXPECT_EQ(keys[1].value, "6");
  EXPECT_FALSE(keys[1].runtime);
  EXPECT_EQ(keys[3].key, "gain");
  EXPECT_EQ(keys[3].type, "number");
  EXPECT_TRUE(keys[3].runtime);
  EXPECT_EQ(keys[4].type, "boolean");
  EXPECT_EQ(keys[5].type, "list of strings");
  EXPECT_EQ(keys[6].allowed, "one of: trace, info, error");
  EXPECT_EQ(keys[7].allowed, "1..4 lower-case letters");
  EXPECT_EQ(keys[8].key, "limits.inner.depth_m");
}

TEST(ConfigOutput, ReferenceTableHasAHeaderAndOneRowPerKey) {
  WidgetConfig c;
  const ConfigSchema schema = c.schema();
  const std::string table = schema.reference_table();
  EXPECT_EQ(table.rfind("| key | type | allowed | default | run time | meaning |\n|---|", 0), 0u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(table.begin(), table.end(), '\n')), schema.keys().size() + 2);
  EXPECT_THAT(table, HasSubstr("| `gain` | number | 0.05 .. 2.5 | `0.5` | yes | Amplifier gain |\n"));
  EXPECT_THAT(table, HasSubstr("| `count` | integer | 0 .. 10 | `3` |  | Number of widgets |\n"));
}

TEST(ConfigOutput, SchemaCanBeMovedAndStillBindsTheFields) {
  WidgetConfig c;
  ConfigSchema moved = c.schema();
  ConfigSchema other;
  other = std::move(moved);
  other.set("gain", "2.0");
  EXPECT_EQ(c.gain, 2.0);
}

}  // namespace
}  // namespace thermolio::config
