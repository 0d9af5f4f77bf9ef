// ConfigSchema::set: `set KEY=VALUE` at run time (and command-line overrides with allow_non_runtime).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "TestSchema.hpp"
#include "common/config/ConfigSchema.hpp"

namespace thermolio::config {
namespace {

using ::testing::HasSubstr;
using testing::WidgetConfig;

using testing::kDefaults;

// The ConfigError of a set() that must fail.
ConfigError refused_set(ConfigSchema& schema, std::string_view key, std::string_view value,
                        bool allow_non_runtime = false) {
  try {
    schema.set(key, value, allow_non_runtime);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "set " << key << "=" << value << " was accepted";
  return ConfigError("", "", "");
}

TEST(ConfigSet, RuntimeKeysAreSet) {
  WidgetConfig config;
  ConfigSchema schema = config.schema();
  schema.set("gain", "1.75");
  schema.set("level", "trace");
  WidgetConfig expected = kDefaults;
  expected.gain = 1.75;
  expected.level = "trace";
  EXPECT_EQ(config, expected);
}

TEST(ConfigSet, InvalidValuesAreRefusedAndLeaveTheFieldUnchanged) {
  WidgetConfig config;
  ConfigSchema schema = config.schema();
  ConfigError e = refused_set(schema, "gain", "3");
  EXPECT_EQ(e.key(), "gain");
  EXPECT_EQ(e.source(), "set gain");
  EXPECT_THAT(e.what(), HasSubstr("0.05 .. 2.5"));
  e = refused_set(schema, "gain", "fast");
  EXPECT_THAT(e.what(), HasSubstr("not a number"));
  e = refused_set(schema, "gain", "");
  EXPECT_EQ(e.key(), "gain");
  e = refused_set(schema, "level", "verbose");
  EXPECT_THAT(e.what(), HasSubstr("one of: trace, info, error"));
  EXPECT_EQ(config, kDefaults);
}

TEST(ConfigSet, NonRuntimeKeysAreRefusedUnlessAllowed) {
  WidgetConfig config;
  ConfigSchema schema = config.schema();
  const ConfigError e = refused_set(schema, "count", "4");
  EXPECT_EQ(e.key(), "count");
  EXPECT_THAT(e.what(), HasSubstr("cannot be changed while running"));
  EXPECT_EQ(config.count, kDefaults.count);

  schema.set("count", "4", /*allow_non_runtime=*/true);
  EXPECT_EQ(config.count, 4);
  schema.set("limits.inner.depth_m", "77", true);
  EXPECT_EQ(config.limits.inner.depth_m, 77);
  schema.set("enabled", "true", true);
  EXPECT_TRUE(config.enabled);
  schema.set("tags", "[p, q]", true);
  EXPECT_EQ(config.tags, (std::vector<std::string>{"p", "q"}));
}

TEST(ConfigSet, AllowingNonRuntimeKeysDoesNotSkipValidation) {
  WidgetConfig config;
  ConfigSchema schema = config.schema();
  EXPECT_THAT(refused_set(schema, "count", "11", true).what(), HasSubstr("0 .. 10"));
  EXPECT_THAT(refused_set(schema, "enabled", "yes", true).what(), HasSubstr("true or false"));
  EXPECT_THAT(refused_set(schema, "code", "ABC", true).what(), HasSubstr("1..4 lower-case letters"));
  EXPECT_EQ(config, kDefaults);
}

TEST(ConfigSet, UnknownKeyIsRefusedListingTheRuntimeKeys) {
  WidgetConfig config;
  ConfigSchema schema = config.schema();
  const ConfigError e = refused_set(schema, "gian", "1.0");
  EXPECT_EQ(e.key(), "gian");
  EXPECT_THAT(e.what(), HasSubstr("unknown key"));
  EXPECT_THAT(e.what(), HasSubstr("keys settable at run time: gain, level)"));
  // A group is not a key.
  EXPECT_THAT(refused_set(schema, "limits", "{}", true).what(), HasSubstr("unknown key"));
}

TEST(ConfigSet, StringValuesAreTakenVerbatim) {
  // No YAML interpretation of the text: it is the value as typed (quotes, colons, leading '#', numbers).
  WidgetConfig config;
  ConfigSchema schema = config.schema();
  for (const std::string text : {"123", "true", "a: b", "# not a comment", "\"quoted\"", "[x, y]", ""}) {
    schema.set("name", text, true);
    EXPECT_EQ(config.name, text);
  }
}

TEST(ConfigSet, AssignmentsSetAnyKeyAndTryTheDefaultGroupForUndottedKeys) {
  WidgetConfig config;
  ConfigSchema schema = config.schema();
  schema.set_assignment("count=7");  // not a runtime key: a command-line override may set it
  schema.set_assignment("limits.speed_m_s=2.5");
  schema.set_assignment("speed_m_s=3", "--set", "limits");
  schema.set_assignment("gain=1.5", "--set", "limits");  // no limits.gain: the key at the top
  WidgetConfig expected = kDefaults;
  expected.count = 7;
  expected.limits.speed_m_s = 3.0;
  expected.gain = 1.5;
  EXPECT_EQ(config, expected);
}

TEST(ConfigSet, AssignmentsWithoutKeyOrEqualsSignAreRefusedNamingTheOption) {
  WidgetConfig config;
  ConfigSchema schema = config.schema();
  for (const char* bad : {"count", "=4", ""}) {
    try {
      schema.set_assignment(bad, "--override");
      ADD_FAILURE() << "'" << bad << "' was accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.source(), std::string("--override ") + bad);
      EXPECT_THAT(e.what(), HasSubstr("expected KEY=VALUE"));
    }
  }
  try {
    schema.set_assignment("speed_m_s=2");  // in a group: the message names the key it may have meant
    ADD_FAILURE() << "speed_m_s=2 was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "speed_m_s");
    EXPECT_THAT(e.what(), HasSubstr("did you mean limits.speed_m_s?"));
  }
  try {
    schema.set_assignment("no_such_key=2");
    ADD_FAILURE() << "no_such_key=2 was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--print-config-reference"));
  }
  try {
    schema.set_assignment("count=11");
    ADD_FAILURE() << "count=11 was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "count");
    EXPECT_THAT(e.what(), HasSubstr("0 .. 10"));
  }
  EXPECT_EQ(config, kDefaults);
}

}  // namespace
}  // namespace thermolio::config
