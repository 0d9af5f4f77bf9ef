// Loading YAML through ConfigSchema: defaults, nesting, and every way a value can be refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "TestSchema.hpp"
#include "common/config/ConfigSchema.hpp"

namespace thermolio::config {
namespace {

using ::testing::HasSubstr;
using testing::load;
using testing::LoadOutcome;
using testing::WidgetConfig;

using testing::kDefaults;

// The outcome of a load that must fail: asserts it did, and that the error names the source and key.
LoadOutcome expect_refused(const std::string& yaml, const std::string& key) {
  LoadOutcome out = load(yaml);
  if (!out.failed) {
    ADD_FAILURE() << "accepted: " << yaml;
    return out;
  }
  EXPECT_EQ(out.source, "test.yaml");
  EXPECT_EQ(out.key, key);
  if (!key.empty()) {
    EXPECT_THAT(out.message, HasSubstr("'" + key + "'"));
  }
  EXPECT_THAT(out.message, ::testing::StartsWith("test.yaml: "));
  return out;
}

TEST(ConfigLoad, AbsentKeysKeepTheirDefaults) {
  const LoadOutcome out = load("count: 7\n");
  ASSERT_FALSE(out.failed) << out.message;
  WidgetConfig expected = kDefaults;
  expected.count = 7;
  EXPECT_EQ(out.config, expected);
}

TEST(ConfigLoad, EveryKindOfValueIsAssigned) {
  const LoadOutcome out = load(
      "name: widget-9\n"
      "count: 10\n"
      "offset: -5\n"
      "gain: 2.5\n"
      "enabled: true\n"
      "tags: [x, 'y z', \"w\"]\n"
      "level: error\n"
      "code: abcd\n"
      "limits:\n"
      "  inner:\n"
      "    depth_m: 100\n"
      "  speed_m_s: 0\n");
  ASSERT_FALSE(out.failed) << out.message;
  EXPECT_EQ(out.config.name, "widget-9");
  EXPECT_EQ(out.config.count, 10);
  EXPECT_EQ(out.config.offset, -5);
  EXPECT_EQ(out.config.gain, 2.5);
  EXPECT_TRUE(out.config.enabled);
  EXPECT_EQ(out.config.tags, (std::vector<std::string>{"x", "y z", "w"}));
  EXPECT_EQ(out.config.level, "error");
  EXPECT_EQ(out.config.code, "abcd");
  EXPECT_EQ(out.config.limits.inner.depth_m, 100);
  EXPECT_EQ(out.config.limits.speed_m_s, 0.0);
}

TEST(ConfigLoad, NestedKeysInFlowStyleToo) {
  const LoadOutcome out = load("limits: {inner: {depth_m: 42}}\n");
  ASSERT_FALSE(out.failed) << out.message;
  WidgetConfig expected = kDefaults;
  expected.limits.inner.depth_m = 42;
  EXPECT_EQ(out.config, expected);
}

TEST(ConfigLoad, AnIntegerLiteralIsAcceptedForANumber) {
  const LoadOutcome out = load("gain: 2\n");
  ASSERT_FALSE(out.failed) << out.message;
  EXPECT_EQ(out.config.gain, 2.0);
}

TEST(ConfigLoad, UnknownTopLevelKeyIsRefusedByName) {
  const LoadOutcome out = expect_refused("count: 1\ncuont: 2\n", "cuont");
  EXPECT_THAT(out.message, HasSubstr("unknown key"));
  // The known keys are listed so that the typo is easy to spot.
  EXPECT_THAT(out.message, HasSubstr("count"));
}

TEST(ConfigLoad, UnknownNestedKeyIsRefusedWithItsFullDottedName) {
  const LoadOutcome out = expect_refused("limits:\n  inner:\n    dpeth_m: 3\n", "limits.inner.dpeth_m");
  EXPECT_THAT(out.message, HasSubstr("unknown key"));
  EXPECT_THAT(out.message, HasSubstr("limits.inner.depth_m"));
}

TEST(ConfigLoad, AScalarWhereAGroupBelongsIsRefused) {
  const LoadOutcome out = expect_refused("limits: 5\n", "limits");
  EXPECT_THAT(out.message, HasSubstr("mapping"));
}

TEST(ConfigLoad, StringForIntegerIsRefused) {
  const LoadOutcome out = expect_refused("count: many\n", "count");
  EXPECT_THAT(out.message, HasSubstr("not an integer"));
  EXPECT_THAT(out.message, HasSubstr("0 .. 10"));
}

TEST(ConfigLoad, NonIntegralNumbersAreRefusedForIntegers) {
  for (const char* text : {"1.5", "1e2", "0x5", "3 apples", "+", "99999999999999999999"}) {
    SCOPED_TRACE(text);
    expect_refused(std::string("count: ") + text + "\n", "count");
  }
}

TEST(ConfigLoad, StringForNumberIsRefused) {
  const LoadOutcome out = expect_refused("gain: loud\n", "gain");
  EXPECT_THAT(out.message, HasSubstr("not a number"));
}

TEST(ConfigLoad, NonFiniteNumbersAreRefused) {
  for (const char* text : {"nan", ".nan", "inf", "-inf", ".inf"}) {
    SCOPED_TRACE(text);
    expect_refused(std::string("gain: ") + text + "\n", "gain");
  }
}

TEST(ConfigLoad, MappingForScalarIsRefused) {
  const LoadOutcome out = expect_refused("count: {value: 3}\n", "count");
  EXPECT_THAT(out.message, HasSubstr("got a mapping"));
}

TEST(ConfigLoad, ListForScalarIsRefused) {
  const LoadOutcome out = expect_refused("name: [a, b]\n", "name");
  EXPECT_THAT(out.message, HasSubstr("got a list"));
}

TEST(ConfigLoad, NullForScalarIsRefused) {
  const LoadOutcome out = expect_refused("count:\n", "count");
  EXPECT_THAT(out.message, HasSubstr("null"));
}

TEST(ConfigLoad, MappingBelowALeafKeyIsRefused) {
  expect_refused("limits:\n  inner:\n    depth_m:\n      value: 3\n", "limits.inner.depth_m");
}

TEST(ConfigLoad, IntegerOutOfRangeIsRefusedWithTheRange) {
  LoadOutcome out = expect_refused("count: 11\n", "count");
  EXPECT_THAT(out.message, HasSubstr("out of range"));
  EXPECT_THAT(out.message, HasSubstr("0 .. 10"));
  out = expect_refused("offset: -6\n", "offset");
  EXPECT_THAT(out.message, HasSubstr("-5 .. 5"));
  out = expect_refused("limits: {inner: {depth_m: 0}}\n", "limits.inner.depth_m");
  EXPECT_THAT(out.message, HasSubstr("1 .. 100"));
}

TEST(ConfigLoad, IntegerRangeBoundsAreInclusive) {
  for (const char* text : {"offset: -5\n", "offset: 5\n", "count: 0\n", "count: 10\n"}) {
    SCOPED_TRACE(text);
    const LoadOutcome out = load(text);
    EXPECT_FALSE(out.failed) << out.message;
  }
}

TEST(ConfigLoad, NumberOutOfRangeIsRefusedWithTheRange) {
  LoadOutcome out = expect_refused("gain: 2.6\n", "gain");
  EXPECT_THAT(out.message, HasSubstr("out of range"));
  EXPECT_THAT(out.message, HasSubstr("0.05 .. 2.5"));
  out = expect_refused("gain: 0.04\n", "gain");
  EXPECT_THAT(out.message, HasSubstr("0.05 .. 2.5"));
  out = expect_refused("limits: {speed_m_s: -0.5}\n", "limits.speed_m_s");
  EXPECT_THAT(out.message, HasSubstr("0.0 .. 10.0"));
}

TEST(ConfigLoad, AllowedValuesAreEnforcedAndListed) {
  const LoadOutcome ok = load("level: trace\n");
  ASSERT_FALSE(ok.failed) << ok.message;
  EXPECT_EQ(ok.config.level, "trace");

  const LoadOutcome out = expect_refused("level: verbose\n", "level");
  EXPECT_THAT(out.message, HasSubstr("'verbose'"));
  EXPECT_THAT(out.message, HasSubstr("one of: trace, info, error"));
  // Matching is exact: no case folding.
  expect_refused("level: INFO\n", "level");
}

TEST(ConfigLoad, CheckedStringsAreValidatedAndTheRuleQuoted) {
  const LoadOutcome ok = load("code: xyz\n");
  ASSERT_FALSE(ok.failed) << ok.message;
  EXPECT_EQ(ok.config.code, "xyz");
  for (const char* text : {"ABC", "abcde", "a1", "''"}) {
    SCOPED_TRACE(text);
    const LoadOutcome out = expect_refused(std::string("code: ") + text + "\n", "code");
    EXPECT_THAT(out.message, HasSubstr("1..4 lower-case letters"));
  }
}

TEST(ConfigLoad, NumbersAndBooleansAreAcceptedAsStrings) {
  // A string key takes the scalar's text as written; YAML's typing does not leak into it.
  for (const char* text : {"0123", "true", "1.5e3", "~x", "''"}) {
    const LoadOutcome out = load(std::string("name: ") + text + "\n");
    ASSERT_FALSE(out.failed) << out.message;
    EXPECT_EQ(out.config.name, std::string(text) == "''" ? "" : text);
  }
}

TEST(ConfigLoad, BooleansAreOnlyTrueOrFalse) {
  EXPECT_TRUE(load("enabled: true\n").config.enabled);
  const LoadOutcome off = load("enabled: false\n");
  ASSERT_FALSE(off.failed);
  EXPECT_FALSE(off.config.enabled);
  for (const char* text : {"yes", "no", "on", "off", "1", "0", "True", "FALSE", "y"}) {
    SCOPED_TRACE(text);
    const LoadOutcome out = expect_refused(std::string("enabled: ") + text + "\n", "enabled");
    EXPECT_THAT(out.message, HasSubstr("true or false"));
  }
}

TEST(ConfigLoad, ListsReplaceTheDefaultList) {
  LoadOutcome out = load("tags:\n  - one\n  - two\n  - three\n");
  ASSERT_FALSE(out.failed) << out.message;
  EXPECT_EQ(out.config.tags, (std::vector<std::string>{"one", "two", "three"}));
  out = load("tags: []\n");
  ASSERT_FALSE(out.failed) << out.message;
  EXPECT_TRUE(out.config.tags.empty());
}

TEST(ConfigLoad, ListShapeIsChecked) {
  LoadOutcome out = expect_refused("tags: one\n", "tags");
  EXPECT_THAT(out.message, HasSubstr("list"));
  out = expect_refused("tags: [a, [b, c]]\n", "tags");
  EXPECT_THAT(out.message, HasSubstr("every list item must be a string"));
  expect_refused("tags: [a, {b: c}]\n", "tags");
  expect_refused("tags: {a: b}\n", "tags");
}

TEST(ConfigLoad, InvalidYamlGivesTheLineNumber) {
  // Line 3 is indented under a scalar value: the parser stops there.
  const LoadOutcome out = expect_refused("name: rig\ncount: 3\n  gain: 0.5\nenabled: true\n", "");
  EXPECT_THAT(out.message, HasSubstr("not valid YAML"));
  EXPECT_THAT(out.message, HasSubstr("line 3"));

  const LoadOutcome value = expect_refused("name: rig\n\n\n\ncount: 3: 4\n", "");
  EXPECT_THAT(value.message, HasSubstr("line 5"));
}

TEST(ConfigLoad, ADuplicateKeyIsRefused) {
  // YAML requires the keys of a mapping to be unique; silently taking one of the two values would run
  // with a setting the operator did not mean.
  expect_refused("count: 1\nname: x\ncount: 2\n", "count");
  expect_refused("limits:\n  speed_m_s: 1\nlimits:\n  speed_m_s: 2\n", "limits");
}

TEST(ConfigLoad, TopLevelMustBeAMapping) {
  LoadOutcome out = expect_refused("- count\n- 3\n", "");
  EXPECT_THAT(out.message, HasSubstr("mapping"));
  out = expect_refused("just words\n", "");
  EXPECT_THAT(out.message, HasSubstr("mapping"));
}

TEST(ConfigLoad, EmptyOrCommentOnlyTextMeansDefaults) {
  for (const char* text : {"", "\n\n", "# nothing configured\n", "---\n"}) {
    SCOPED_TRACE(text);
    const LoadOutcome out = load(text);
    ASSERT_FALSE(out.failed) << out.message;
    EXPECT_EQ(out.config, kDefaults);
  }
}

class ConfigFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("thermolio-config-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::filesystem::path dir_;
};

TEST_F(ConfigFile, EmptyFileMeansDefaults) {
  const std::string path = write("empty.yaml", "");
  WidgetConfig config;
  config.schema().load_file(path);
  EXPECT_EQ(config, kDefaults);
}

TEST_F(ConfigFile, ValuesAreReadFromTheFile) {
  const std::string path = write("widget.yaml", "count: 9\nlimits:\n  speed_m_s: 3.5\n");
  WidgetConfig config;
  config.schema().load_file(path);
  WidgetConfig expected = kDefaults;
  expected.count = 9;
  expected.limits.speed_m_s = 3.5;
  EXPECT_EQ(config, expected);
}

TEST_F(ConfigFile, ErrorsNameTheFileAsTheSource) {
  const std::string path = write("bad.yaml", "count: 12\n");
  WidgetConfig config;
  try {
    config.schema().load_file(path);
    FAIL() << "accepted count 12";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_EQ(e.key(), "count");
    EXPECT_THAT(e.what(), ::testing::StartsWith(path + ": key 'count': "));
  }
}

TEST_F(ConfigFile, MissingFileIsAnErrorNamingThePath) {
  const std::string path = (dir_ / "absent.yaml").string();
  WidgetConfig config;
  try {
    config.schema().load_file(path);
    FAIL() << "loaded a file that does not exist";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_THAT(e.what(), HasSubstr("cannot be read"));
  }
}

}  // namespace
}  // namespace thermolio::config
